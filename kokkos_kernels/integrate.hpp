#pragma once
// Law of motion (seed 4.2): central differences, velocities at half steps, for translation and
// rotation of spheres, with PFC local non-viscous damping F_d = -alpha |F| sign(v) per component
// (alpha 0.7 for quasi-static runs, 0 for dynamic ones). Gravity acts on the true mass; the
// inertial mass differs from it only under density scaling. A deposition stage may put gravity on
// the inertial mass instead (weight_scaling 1): every ball then falls as if its density were
// scaled too, so fines do not drift down at g / scale (host/dem/pack_run.cpp); values between 0
// and 1 unload the bed gradually back to the true weights.
// Displacements since the last neighbour build are returned so the cycle knows when to rebuild;
// kFaultFlag marks a ball whose position is not finite or which left the domain along a
// non-periodic axis.
#include "kokkos_kernels/ball_state.hpp"

namespace mixdem::dem {

constexpr double kFaultFlag = 1e300;

struct MotionParams {
  math::Vec3 gravity;
  double local_damping = 0.0;
  double weight_scaling = 0.0; // weight mass = m + weight_scaling (m_inertial - m)
  double dt = 0.0;
  double lower[3] = {0, 0, 0}, upper[3] = {0, 0, 0};
  int periodic[3] = {0, 0, 0};
};

// The mass gravity acts on: the true mass, or under a deposition stage's weight scaling a blend
// towards the inertial one.
MIXDEM_HOST_DEVICE double weight_mass(double mass, double inertial_mass, const MotionParams& p) {
  return mass + p.weight_scaling * (inertial_mass - mass);
}

MIXDEM_HOST_DEVICE double damped(double force, double velocity, double alpha) {
  const double sign = velocity > 0.0 ? 1.0 : (velocity < 0.0 ? -1.0 : 0.0);
  return force - alpha * std::fabs(force) * sign;
}

// True when the ball's state is not finite or it is outside the domain on a bounded axis.
MIXDEM_HOST_DEVICE bool ball_fault(const math::Vec3& x, const MotionParams& p) {
  for (int k = 0; k < 3; ++k) {
    if (!(x[k] == x[k]) || std::fabs(x[k]) > 1e300) return true; // NaN or infinite
    if (!p.periodic[k] && (x[k] < p.lower[k] || x[k] > p.upper[k])) return true;
  }
  return false;
}

// Advances one ball by one step from its contact force f and moment m. Returns the squared
// displacement since the last build, or kFaultFlag.
struct BallMotion {
  math::Vec3 x, v, w;
};
MIXDEM_HOST_DEVICE double advance_ball(BallMotion& s, const math::Vec3& f_contact,
                                       const math::Vec3& moment, double mass, double inertial_mass,
                                       double inertia, int fixity, const math::Vec3& x_build,
                                       const MotionParams& p) {
  if (!(fixity & FixedTranslation)) {
    const math::Vec3 f = f_contact + weight_mass(mass, inertial_mass, p) * p.gravity;
    const double inv_m = 1.0 / inertial_mass;
    for (int k = 0; k < 3; ++k)
      s.v[k] += damped(f[k], s.v[k], p.local_damping) * inv_m * p.dt;
  }
  s.x += p.dt * s.v;
  if (!(fixity & FixedRotation)) {
    const double inv_i = 1.0 / inertia;
    for (int k = 0; k < 3; ++k)
      s.w[k] += damped(moment[k], s.w[k], p.local_damping) * inv_i * p.dt;
  }
  const double d2 = math::norm2(s.x - x_build);
  return ball_fault(s.x, p) || !(d2 == d2) ? kFaultFlag : d2;
}

} // namespace mixdem::dem

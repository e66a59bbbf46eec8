// The incremental shear force turns with its contact (PFC3D, seed 4.4.1): a contact pair moving
// as one rigid body keeps the magnitude of its shear force and carries its direction along.
#include "kokkos_kernels/contact/linear_law.hpp"
#include "math/quaternion.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mixdem::dem {
namespace {

struct RotatedPair {
  math::Vec3 shear;       // after the rigid rotation
  math::Vec3 expected;    // the initial shear force rotated with the pair
  double magnitude = 0.0; // initial |F^s|
};

// Two balls of radius r pressed by `overlap` spin and orbit together with angular velocity
// omega (a rigid rotation about their midpoint) for `steps` steps of dt; the kinematics are
// formed as the force pass forms them, so the shear velocity is zero up to rounding.
RotatedPair rotate_pair(const math::Vec3& omega, double total_angle, int steps) {
  MaterialParams m;
  m.young_modulus = 30e9;
  m.poisson_ratio = 0.25;
  m.friction = 0.5;
  const LinearLaw::Pair pair = LinearLaw::pair(m, m, false);
  const double r = 0.005, overlap = 1e-5;
  const double rate = math::norm(omega);
  const double dt = total_angle / rate / steps;
  const math::Vec3 axis = omega / rate;
  const math::Vec3 n0 = math::normalized(math::Vec3{1.0, 0.2, -0.3});
  const double fn = LinearLaw::normal_stiffness(pair, r, r) * overlap;
  const math::Vec3 shear0 = 0.3 * m.friction * fn * math::normalized(math::cross(n0, {0, 0, 1}));
  LinearLaw::State st{shear0};
  for (int s = 1; s <= steps; ++s) {
    const math::Quat q = math::from_axis_angle(axis, rate * dt * s);
    const double dist = 2.0 * r - overlap;
    const math::Vec3 xa = math::rotate(q, -0.5 * dist * n0), xb = math::rotate(q, 0.5 * dist * n0);
    const math::Vec3 va = math::cross(omega, xa), vb = math::cross(omega, xb);
    ContactKinematics k;
    k.overlap = overlap;
    k.normal = (xb - xa) / dist;
    const double lever = r - 0.5 * overlap;
    k.velocity =
        (vb + math::cross(omega, -lever * k.normal)) - (va + math::cross(omega, lever * k.normal));
    k.radius_a = k.radius_b = r;
    k.mass = 1.0;
    k.dt = dt;
    k.spin = omega;
    LinearLaw::update(st, k, pair);
  }
  const math::Quat q = math::from_axis_angle(axis, total_angle);
  return {st.shear, math::rotate(q, shear0), math::norm(shear0)};
}

// Spin about the normal and tilt of the normal at once (omega has both components, 0.68 of it
// along the initial normal). The magnitude is kept to rounding; the direction to first order in
// the step (tilt by projection, then turn about the new normal): 1.6e-4 of |F^s| at 500 steps,
// 4.0e-5 at 2000, 1.0e-5 at 8000, so 1e-4 at 2000 steps. Without the turn about the normal the
// miss is 0.67 |F^s|, with it reversed 1.26 |F^s|.
TEST(ShearRotation, RigidRotationKeepsMagnitudeAndTurnsWithThePair) {
  const math::Vec3 omega{1.0, 0.5, 0.6};
  const RotatedPair p = rotate_pair(omega, 1.0, 2000);
  EXPECT_NEAR(math::norm(p.shear) / p.magnitude, 1.0, 1e-12);
  EXPECT_LT(math::norm(p.shear - p.expected), 1e-4 * p.magnitude);
}

// Pure spin about the contact normal: the plane does not tilt, so only the spin term can turn the
// force; without it the force would stay put and miss by 2 sin(0.5) = 0.96 |F^s|.
TEST(ShearRotation, SpinAboutTheNormalTurnsTheShearForce) {
  const math::Vec3 n0 = math::normalized(math::Vec3{1.0, 0.2, -0.3});
  const RotatedPair p = rotate_pair(2.0 * n0, 1.0, 500);
  EXPECT_NEAR(math::norm(p.shear) / p.magnitude, 1.0, 1e-12);
  // Each step turns by 2 atan(theta / 2) (contact_kinematics.hpp): theta^3 / 12 short per step,
  // 500 x (2e-3)^3 / 12 = 3.3e-7 rad in all; 1e-6 of |F^s| is the tolerance.
  EXPECT_LT(math::norm(p.shear - p.expected), 1e-6 * p.magnitude);
}

} // namespace
} // namespace mixdem::dem

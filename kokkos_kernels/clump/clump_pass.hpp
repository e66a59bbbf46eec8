#pragma once
// Law of motion of rigid clumps, run after the fused force pass (force_pass.hpp) of the same
// cycle. The force pass has summed each pebble's contact force and moment (about the pebble's
// centre) and, since pebbles carry fixity bits, moved them only by their old velocity; this pass
// replaces that motion by the rigid one. One thread per clump visits its pebbles in the fixed
// CSR order, so the reduction needs no atomics and is bit-identical on any thread count.
//
// Per clump, with F = sum f_p, T = sum (r_p x f_p + m_p), r_p = q b_p the pebble's lever:
// - translation exactly as a ball (integrate.hpp): central differences, PFC local damping per
//   component by the sign of the velocity, gravity on the true mass;
// - rotation by the leapfrog of rigid_body.hpp: kick the angular momentum by the damped torque
//   over dt, then the exact torque-free DLM rotation over dt. Local damping acts on each world
//   component of the torque, T_k - alpha |T_k| sign(w_k), with w the world angular velocity at
//   the half step (the one the kick updates), the rotational analogue of the balls' moment
//   damping;
// - pebbles: x_p = X + q b_p, v_p = V + w x (q b_p), w_p = w, written into the balls' Views.
// Returns the largest squared pebble displacement since the last build (minimum image, so
// periodic wrapping of pebbles at rebuild does not count) or kFaultFlag.
#include "kokkos_kernels/clump/clump_state.hpp"
#include "kokkos_kernels/clump/rigid_body.hpp"
#include "kokkos_kernels/integrate.hpp"

namespace mixdem::dem {

inline double advance_clumps(const ClumpViews& c, const BallViews& b, const IndexView& index_of_tag,
                             const PeriodicBox& box, const MotionParams& p) {
  double worst = 0.0;
  Kokkos::parallel_reduce(
      "mixdem::advance_clumps", StaticRange(0, c.size()),
      KOKKOS_LAMBDA(int k, double& max_d2) {
        math::Vec3 x = load3(c.position, k), v = load3(c.velocity, k);
        math::Quat q = load_quat(c.orientation, k);
        math::Vec3 l = load3(c.angular_momentum, k);
        const math::Vec3 inertia = load3(c.inertia, k);
        math::Vec3 f{}, t{};
        for (int e = c.pebble_offsets(k); e < c.pebble_offsets(k + 1); ++e) {
          const int i = index_of_tag(c.pebble_tag(e));
          const math::Vec3 fp = load3(b.force, i);
          f += fp;
          t += math::cross(math::rotate(q, load3(c.pebble_body, e)), fp) + load3(b.moment, i);
        }
        store3(c.force, k, f);
        store3(c.torque, k, t);
        const math::Vec3 f_total = f + c.mass(k) * p.gravity;
        const double inv_m = 1.0 / c.inertial_mass(k);
        for (int a = 0; a < 3; ++a)
          v[a] += damped(f_total[a], v[a], p.local_damping) * inv_m * p.dt;
        x += p.dt * v;
        const math::Vec3 w_half = world_angular_velocity(q, l, inertia);
        math::Vec3 t_damped;
        for (int a = 0; a < 3; ++a)
          t_damped[a] = damped(t[a], w_half[a], p.local_damping);
        kick_angular_momentum(q, t_damped, p.dt, l);
        free_rotation(p.dt, inertia, q, l);
        store3(c.position, k, x);
        store3(c.velocity, k, v);
        store_quat(c.orientation, k, q);
        store3(c.angular_momentum, k, l);
        const math::Vec3 w = world_angular_velocity(q, l, inertia);
        bool fault = ball_fault(x, p);
        for (int e = c.pebble_offsets(k); e < c.pebble_offsets(k + 1); ++e) {
          const int i = index_of_tag(c.pebble_tag(e));
          const math::Vec3 r = math::rotate(q, load3(c.pebble_body, e));
          const math::Vec3 xp = x + r;
          store3(b.position, i, xp);
          store3(b.velocity, i, v + math::cross(w, r));
          store3(b.angular_velocity, i, w);
          const double d2 = math::norm2(box.minimum_image(xp - load3(b.position_at_build, i)));
          fault = fault || ball_fault(xp, p) || !(d2 == d2);
          max_d2 = d2 > max_d2 ? d2 : max_d2;
        }
        if (fault) max_d2 = kFaultFlag;
      },
      Kokkos::Max<double>(worst));
  return worst;
}

// index_of_tag(tag(i)) = i after every reorder.
inline void index_balls_by_tag(const IndexView& tag, const IndexView& index_of_tag) {
  Kokkos::parallel_for(
      "mixdem::index_balls_by_tag", StaticRange(0, static_cast<int>(tag.extent(0))),
      KOKKOS_LAMBDA(int i) { index_of_tag(tag(i)) = i; });
}

// Periodic axes: centres of mass back into the box at a rebuild, as the balls are (the pebbles'
// levers are body offsets, so a wrapped centre and a wrapped pebble stay one minimum image apart).
inline void wrap_clump_centres(const ClumpViews& c, const MotionParams& p) {
  const auto position = c.position;
  Kokkos::parallel_for(
      "mixdem::wrap_clump_centres", StaticRange(0, c.size()), KOKKOS_LAMBDA(int k) {
        for (int a = 0; a < 3; ++a)
          if (p.periodic[a]) {
            const double length = p.upper[a] - p.lower[a];
            position(k, a) -= length * std::floor((position(k, a) - p.lower[a]) / length);
          }
      });
}

} // namespace mixdem::dem

#pragma once
// One cycle of seed 4.2 in two passes, run in stages along the spatial order so that pair results
// are read back from cache (neighbor/pair_slots.hpp, schedule_stages). The pair pass evaluates each
// ball-ball contact once, by the ball owning it (the lower tag, entity a; neighbor/pair_slots.hpp):
// fills ContactKinematics, lets the Law update that contact's history and leaves force and torque
// arm in the pair's slot. The ball pass then has each ball gather its contacts from the slots in
// the fixed order of its list segment, add its walls, sum its own force and moment (no atomics, the
// same order on any thread count) and apply the law of motion to itself. Positions and
// velocities are read from the current buffers and written to `next`, so every ball sees its
// neighbours at the same time level (a Jacobi sweep). The loops know nothing of the law's
// algebra; a law is any type with Pair, State, state_size, load/store and update (see
// linear_law.hpp).
//
// Measured against the single fused pass that evaluated every contact twice (once per ball):
// bench/README.md, "DEM cycle".
#include "kokkos_kernels/ball_state.hpp"
#include "kokkos_kernels/contact/contact_kinematics.hpp"
#include "kokkos_kernels/contact/wall_contact.hpp"
#include "kokkos_kernels/integrate.hpp"
#include "kokkos_kernels/neighbor/pair_slots.hpp"

namespace mixdem::dem {

// Ball-wall contact history: one row per ball, walls side by side.
struct WallContacts {
  StateView state;                                              // (N, walls * state_size)
  Kokkos::View<double**, Kokkos::LayoutRight, ExecSpace> force; // (N, walls * 3), force on ball
  Kokkos::View<char**, Kokkos::LayoutRight, ExecSpace> active;  // (N, walls)
};

using WallView = Kokkos::View<WallGeometry*, ExecSpace>;

template <class Law> struct ForcePass {
  using PairTable = Kokkos::View<typename Law::Pair**, ExecSpace>;
  PairTable ball_pairs; // (materials, materials)
  PairTable wall_pairs; // (walls, materials): the wall is entity a

  // Returns the largest squared displacement since the last build (or kFaultFlag).
  double run(const BallViews& b, const BallMotionViews& next, const NeighborList& list,
             const WallContacts& wc, const WallView& walls, const PeriodicBox& box,
             const MotionParams& motion) const {
    const double dt = motion.dt;
    double worst = 0.0;
    const int wall_count = static_cast<int>(walls.extent(0));
    const auto ball_table = ball_pairs;
    const auto wall_table = wall_pairs;
    const PairResultView result = list.pair_result;
    const int mask = list.ring_mask;
    const auto pairs = KOKKOS_LAMBDA(int i) {
      const int last = list.offsets(i + 1);
      // Owned entries (neighbour tag above ours) end the segment: walk back to the first one.
      int e = last;
      while (e > list.offsets(i) && list.slot(e - 1) >= 0)
        --e;
      if (e == last) return;
      const BallSample a = sample_ball(b, i);
      for (; e < last; ++e) {
        const int j = list.neighbors(e);
        const int slot = list.slot(e) & mask;
        const math::Vec3 d = box.minimum_image(load3(b.position, j) - a.x);
        const double rb = b.radius(j);
        const double dist2 = math::norm2(d);
        if (dist2 >= (a.radius + rb) * (a.radius + rb)) {
          if (list.active(e)) {
            for (int s = 0; s < Law::state_size; ++s)
              list.state(e, s) = 0.0;
            list.active(e) = 0;
            list.normal_force(e) = 0.0;
          }
          list.pair_touching(slot) = 0;
          continue;
        }
        const math::Vec3 vb = load3(b.velocity, j);
        const math::Vec3 wb = load3(b.angular_velocity, j);
        const double mb = b.inertial_mass(j);
        const double dist = std::sqrt(dist2);
        ContactKinematics k;
        k.overlap = a.radius + rb - dist; // eq. (4.1)
        k.normal = d / dist;
        const double lever_a = a.radius - 0.5 * k.overlap; // eq. (4.4)
        const double lever_b = rb - 0.5 * k.overlap;
        k.velocity = (vb + math::cross(wb, -lever_b * k.normal)) -
                     (a.v + math::cross(a.w, lever_a * k.normal));
        k.radius_a = a.radius;
        k.radius_b = rb;
        k.mass = a.inertial_mass * mb / (a.inertial_mass + mb);
        k.dt = dt;
        k.spin = 0.5 * (a.w + wb);
        typename Law::State st = Law::load(&list.state(e, 0));
        const ContactForce out = Law::update(st, k, ball_table(a.material, b.material(j)));
        Law::store(st, &list.state(e, 0));
        list.active(e) = 1;
        list.normal_force(e) = out.normal;
        const math::Vec3 torque = math::cross(k.normal, out.force);
        for (int c = 0; c < 3; ++c) {
          result(slot, kForceX + c) = out.force[c];
          result(slot, kTorqueX + c) = torque[c];
        }
        result(slot, kHalfOverlap) = 0.5 * k.overlap;
        result(slot, kStiffness) = out.stiffness;
        list.pair_touching(slot) = 1;
      }
    };
    const auto gather = KOKKOS_LAMBDA(int i, double& max_d2) {
      const BallSample self = sample_ball(b, i);
      math::Vec3 f{}, m{};
      double force_sum = 0.0, force_max = 0.0, stiffness = 0.0;
      int contacts = 0;
      // Gather in segment (tag) order; the owner (a) receives -F, its partner (b) +F, and
      // each the moment -(r - U^n / 2) n x F of its own lever, eq. (4.4).
      for (int e = list.offsets(i); e < list.offsets(i + 1); ++e) {
        const int slot = list.slot(e);
        const bool owner = slot >= 0;
        const int r = (owner ? slot : -1 - slot) & mask;
        if (!list.pair_touching(r)) continue;
        const math::Vec3 force{result(r, kForceX), result(r, kForceX + 1), result(r, kForceX + 2)};
        const double magnitude = math::norm(force);
        stiffness += result(r, kStiffness);
        const math::Vec3 torque{result(r, kTorqueX), result(r, kTorqueX + 1),
                                result(r, kTorqueX + 2)};
        f += (owner ? -1.0 : 1.0) * force; // exact, and no branch on the random owner/partner order
        m -= (self.radius - result(r, kHalfOverlap)) * torque;
        force_sum += magnitude;
        force_max = magnitude > force_max ? magnitude : force_max;
        ++contacts;
      }
      for (int w = 0; w < wall_count; ++w) {
        const WallGeometry& g = walls(w);
        const WallTouch touch = wall_touch(g, self.x, self.radius);
        double* st_row = &wc.state(i, w * Law::state_size);
        if (!touch.touching) {
          if (wc.active(i, w)) {
            for (int s = 0; s < Law::state_size; ++s)
              st_row[s] = 0.0;
            for (int s = 0; s < 3; ++s)
              wc.force(i, 3 * w + s) = 0.0;
            wc.active(i, w) = 0;
          }
          continue;
        }
        ContactKinematics k;
        k.overlap = touch.overlap; // eq. (4.1), ball-wall
        k.normal = touch.normal;
        const double lever = self.radius - 0.5 * k.overlap;
        k.velocity = (self.v + math::cross(self.w, -lever * k.normal)) - g.velocity;
        k.radius_a = self.radius;
        k.radius_b = self.radius;
        k.mass = self.inertial_mass;
        k.dt = dt;
        k.spin = 0.5 * self.w; // the wall does not spin
        typename Law::State st = Law::load(st_row);
        const ContactForce out = Law::update(st, k, wall_table(w, self.material));
        Law::store(st, st_row);
        wc.active(i, w) = 1;
        for (int s = 0; s < 3; ++s)
          wc.force(i, 3 * w + s) = out.force[s];
        f += out.force;
        m += math::cross(-lever * k.normal, out.force);
        const double magnitude = math::norm(out.force);
        stiffness += out.stiffness;
        force_sum += magnitude;
        force_max = magnitude > force_max ? magnitude : force_max;
        ++contacts;
      }
      store3(b.force, i, f);
      store3(b.moment, i, m);
      b.contact_force_sum(i) = force_sum;
      b.contact_force_max(i) = force_max;
      b.contact_count(i) = contacts;
      BallMotion s{self.x, self.v, self.w};
      const BallInertia inertia{b.mass(i), self.inertial_mass, b.inertia(i), self.radius,
                                stiffness};
      const double d2 =
          advance_ball(s, f, m, inertia, b.fixity(i), load3(b.position_at_build, i), motion);
      store3(next.position, i, s.x);
      store3(next.velocity, i, s.v);
      store3(next.angular_velocity, i, s.w);
      max_d2 = d2 > max_d2 ? d2 : max_d2;
    };
    // The stages of pair_slots.hpp (schedule_stages): each pair is evaluated before either of its
    // balls is gathered, and its ring slot is not reused until both have been.
    int paired = 0, gathered = 0;
    for (std::size_t s = 0; s < list.stages.extent(0); ++s) {
      if (list.stages(s, 0) > paired)
        Kokkos::parallel_for(
            "mixdem::ForcePass::pairs",
            DynamicRange(paired, list.stages(s, 0), Kokkos::ChunkSize(kDynamicChunk)), pairs);
      paired = list.stages(s, 0);
      if (list.stages(s, 1) > gathered) {
        double stage_worst = 0.0;
        Kokkos::parallel_reduce(
            "mixdem::ForcePass::run",
            DynamicRange(gathered, list.stages(s, 1), Kokkos::ChunkSize(kDynamicChunk)), gather,
            Kokkos::Max<double>(stage_worst));
        worst = stage_worst > worst ? stage_worst : worst;
      }
      gathered = list.stages(s, 1);
    }
    return worst;
  }
};

} // namespace mixdem::dem

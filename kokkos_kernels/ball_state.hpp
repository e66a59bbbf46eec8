#pragma once
// Device state of one DEM run as structure-of-arrays Views, in the engine's internal (spatially
// sorted) order. `tag` is each ball's construction index: it never changes, so contact history
// and results can follow a ball through any reordering.
#include "math/vec3.hpp"

#include <Kokkos_Core.hpp>

#include <cmath>
#include <cstdint>

namespace mixdem::dem {

using ExecSpace = Kokkos::DefaultExecutionSpace;
using StaticRange = Kokkos::RangePolicy<ExecSpace, Kokkos::Schedule<Kokkos::Static>>;
// For the cycle's passes, whose work per ball varies along the spatial order (a settling bed has
// its contacts at the bottom, free-falling balls above): chunks handed out as threads free up.
// Each ball's result is independent of who computes it, so the schedule cannot change results.
using DynamicRange = Kokkos::RangePolicy<ExecSpace, Kokkos::Schedule<Kokkos::Dynamic>>;
constexpr int kDynamicChunk = 512;
using Vec3View = Kokkos::View<double* [3], ExecSpace>;
using ScalarView = Kokkos::View<double*, ExecSpace>;
using IndexView = Kokkos::View<int*, ExecSpace>;
using StateView = Kokkos::View<double**, Kokkos::LayoutRight, ExecSpace>; // rows: contacts

// A clump's pebble carries all three bits: the force pass leaves its motion alone and the clump
// pass (clump/clump_pass.hpp) moves it with its body.
enum Fixity : int { FreeMotion = 0, FixedTranslation = 1, FixedRotation = 2, ClumpPebble = 4 };

struct BallViews {
  Vec3View position, velocity, angular_velocity, force, moment, position_at_build;
  ScalarView radius, mass, inertial_mass,
      inertia; // inertial_* differ from true under density scaling
  IndexView material, fixity, tag, level;
  IndexView clump; // clump index of a pebble, -1 for a free ball (empty: no clumps)
  Kokkos::View<std::int64_t*, ExecSpace> user_id;
  // Contact statistics written by the force pass: sum and max of |F_c| over the ball-ball
  // contacts the ball owns (each contact once, by its lower tag) and its wall contacts; count of
  // all its contacts (its coordination, walls included).
  ScalarView contact_force_sum, contact_force_max;
  IndexView contact_count;

  int size() const { return static_cast<int>(radius.extent(0)); }
};

// Allocates ball Views for n balls, zeroed, no pebble a clump member (labels mixdem::Engine::*).
inline BallViews allocate_balls(int n) {
  BallViews b;
  b.position = Vec3View("mixdem::Engine::position", n);
  b.velocity = Vec3View("mixdem::Engine::velocity", n);
  b.angular_velocity = Vec3View("mixdem::Engine::angular_velocity", n);
  b.force = Vec3View("mixdem::Engine::force", n);
  b.moment = Vec3View("mixdem::Engine::moment", n);
  b.position_at_build = Vec3View("mixdem::Engine::position_at_build", n);
  b.radius = ScalarView("mixdem::Engine::radius", n);
  b.mass = ScalarView("mixdem::Engine::mass", n);
  b.inertial_mass = ScalarView("mixdem::Engine::inertial_mass", n);
  b.inertia = ScalarView("mixdem::Engine::inertia", n);
  b.material = IndexView("mixdem::Engine::material", n);
  b.fixity = IndexView("mixdem::Engine::fixity", n);
  b.tag = IndexView("mixdem::Engine::tag", n);
  b.level = IndexView("mixdem::Engine::level", n);
  b.clump = IndexView("mixdem::Engine::clump", n);
  Kokkos::deep_copy(b.clump, -1);
  b.user_id = Kokkos::View<std::int64_t*, ExecSpace>("mixdem::Engine::user_id", n);
  b.contact_force_sum = ScalarView("mixdem::Engine::contact_force_sum", n);
  b.contact_force_max = ScalarView("mixdem::Engine::contact_force_max", n);
  b.contact_count = IndexView("mixdem::Engine::contact_count", n);
  return b;
}

// A wall as the kernels see it: a plane through `point` with unit `normal` into the particles;
// finite when `finite` is set, then bounded by |(x-point).u| <= half_u and |(x-point).v| <= half_v
// (contact with its edges and corners: contact/wall_contact.hpp).
struct WallGeometry {
  math::Vec3 point, normal, u, v, velocity;
  double half_u = 0.0, half_v = 0.0;
  int finite = 0;
  int material = 0;
};

KOKKOS_FORCEINLINE_FUNCTION math::Vec3 load3(const Vec3View& v, int i) {
  return {v(i, 0), v(i, 1), v(i, 2)};
}
KOKKOS_FORCEINLINE_FUNCTION void store3(const Vec3View& v, int i, const math::Vec3& a) {
  v(i, 0) = a.x;
  v(i, 1) = a.y;
  v(i, 2) = a.z;
}

// What both passes of a cycle read of the ball they work for (contact/force_pass.hpp).
struct BallSample {
  math::Vec3 x, v, w; // position, velocity, angular velocity
  double radius, inertial_mass;
  int material;
};

MIXDEM_HOST_DEVICE BallSample sample_ball(const BallViews& b, int i) {
  return {load3(b.position, i), load3(b.velocity, i), load3(b.angular_velocity, i),
          b.radius(i),          b.inertial_mass(i),   b.material(i)};
}

// Periodic box for minimum-image distances: length 0 in a direction means not periodic.
struct PeriodicBox {
  double length[3] = {0.0, 0.0, 0.0};
  MIXDEM_HOST_DEVICE math::Vec3 minimum_image(math::Vec3 d) const {
    for (int k = 0; k < 3; ++k)
      if (length[k] > 0.0) d[k] -= length[k] * std::floor(d[k] / length[k] + 0.5);
    return d;
  }
};

} // namespace mixdem::dem

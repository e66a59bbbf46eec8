#pragma once
// Device state of rigid clumps (seed 9.2.2). Each clump's pebbles are ordinary balls of BallViews
// (BallViews::clump holds the clump index, -1 for a free ball), so contact detection and the
// contact laws see them like any ball. The clump owns their motion: its pebbles are listed in a
// CSR table (offsets per clump, then the pebbles' tags in a fixed order with their body-frame
// offsets from the centre of mass), so the clump pass finds them through any spatial reorder.
#include "kokkos_kernels/ball_state.hpp"

namespace mixdem::dem {

using QuatView = Kokkos::View<double* [4], ExecSpace>; // w, x, y, z

struct ClumpViews {
  Vec3View position;         // centre of mass, m
  Vec3View velocity;         // at the half step, like balls (central differences)
  QuatView orientation;      // body principal frame -> world
  Vec3View angular_momentum; // body frame, from inertial moments (rigid_body.hpp)
  Vec3View inertia;          // principal moments used for motion (scaled under density scaling)
  ScalarView mass;           // true mass: gravity
  ScalarView inertial_mass;  // mass used for motion
  Vec3View force, torque;    // resultant contact force and torque about the centre, last cycle
  IndexView pebble_offsets;  // size clumps + 1
  IndexView pebble_tag;      // tag of each pebble, clump by clump
  Vec3View pebble_body;      // body-frame offset of each pebble from the centre of mass, m
  IndexView shape;           // Model::clump_shapes index
  ScalarView scale;
  IndexView material;
  Kokkos::View<std::int64_t*, ExecSpace> user_id;

  int size() const { return static_cast<int>(mass.extent(0)); }
};

MIXDEM_HOST_DEVICE math::Quat load_quat(const QuatView& v, int c) {
  return {v(c, 0), v(c, 1), v(c, 2), v(c, 3)};
}
MIXDEM_HOST_DEVICE void store_quat(const QuatView& v, int c, const math::Quat& q) {
  v(c, 0) = q.w;
  v(c, 1) = q.x;
  v(c, 2) = q.y;
  v(c, 3) = q.z;
}

} // namespace mixdem::dem

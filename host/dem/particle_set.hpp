#pragma once
// Host-side particle data: what generation and particle files produce, what the Simulation
// loads into device Views and hands back in snapshots, and what measurements read. User ids stay
// with the particles through any internal reordering.
#include "math/quaternion.hpp"
#include "math/vec3.hpp"

#include <cstdint>
#include <vector>

namespace mixdem::dem {

// One rigid clump: a ClumpShape of the model placed at a pose. Its pebbles become balls of the
// engine, moving with the body.
struct ClumpBody {
  std::int64_t id = 0;         // user id of the clump
  int shape = 0;               // index into Model::clump_shapes
  math::Vec3 position;         // centre of mass, m
  math::Quat orientation;      // body principal frame -> world
  math::Vec3 velocity;         // m/s
  math::Vec3 angular_velocity; // world frame, rad/s
  double scale = 1.0;          // multiplies the shape's lengths
  int material = 0;            // of every pebble
};

struct ParticleSet {
  std::vector<std::int64_t> id;             // user id, stable across reordering
  std::vector<math::Vec3> position;         // m
  std::vector<math::Vec3> velocity;         // m/s
  std::vector<math::Vec3> angular_velocity; // rad/s
  std::vector<double> radius;               // m
  std::vector<int> material;                // index into the model's materials
  // Index into `clumps` of each ball that is a clump's pebble, -1 for a free ball (may be left
  // empty: all free). A Simulation places pebbles from their clump's pose and ignores input
  // balls with clump >= 0, so a set handed back by Simulation::particles() can start a new run.
  std::vector<int> clump;
  std::vector<ClumpBody> clumps;

  std::size_t size() const { return radius.size(); }
  // n balls at rest, every array sized alike (readers fill them in place).
  void resize(std::size_t n) {
    id.resize(n);
    position.resize(n);
    velocity.resize(n);
    angular_velocity.resize(n);
    radius.resize(n);
    material.resize(n);
    clump.resize(n, -1);
  }
  // Appends one ball at rest.
  void add(std::int64_t user_id, const math::Vec3& x, double r, int material_id = 0) {
    id.push_back(user_id);
    position.push_back(x);
    velocity.push_back({});
    angular_velocity.push_back({});
    radius.push_back(r);
    material.push_back(material_id);
    clump.push_back(-1);
  }
};

// Whether ball i is a clump's pebble (not a free ball).
inline bool is_pebble(const ParticleSet& p, std::size_t i) {
  return !p.clump.empty() && p.clump[i] >= 0;
}

} // namespace mixdem::dem

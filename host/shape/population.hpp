#pragma once
// A population of clumps from a gradation (sizes and counts) and an AI distribution (proportion
// of clumps per AI group, e.g. the seed's Figure 9-6 histogram as a user table), placed at random
// positions and orientations without overlap between pebbles of different clumps, seeded and
// reproducible (seed 9.2.2: particle sizes from the gradation, shapes from the AI distribution).
//
// Placement: largest sizes first; each clump's centre of mass is drawn uniformly in the box
// shrunk by the clump's bounding radius (so every pebble lies inside) and its orientation
// uniformly over SO(3) (Shoemake, "Uniform random rotations", Graphics Gems III, 1992); a draw is
// kept when no pebble overlaps a pebble of an earlier clump (cell-list check), else redrawn.
// Group counts are the proportions apportioned by largest remainder, assigned in a shuffled order.
#include "host/io/deck.hpp"
#include "host/shape/library.hpp"
#include "math/quaternion.hpp"

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace mixdem::shape {

struct SizeClass {
  double size = 0.0; // sieve size, m
  int count = 0;
};

// Bound on the clumps of one population (all size classes), checked while reading the deck.
constexpr std::int64_t max_population_clumps = 1'000'000;

struct PopulationSpec {
  std::vector<SizeClass> sizes;
  std::array<double, ai_groups.size()> group_proportions{};
  math::Vec3 box_lo, box_hi; // m
  std::uint64_t seed = 1;
  int max_attempts = 20000; // draws per clump before giving up
};

struct ClumpInstance {
  std::size_t template_index = 0; // into the library vector
  int group = 0;
  math::Vec3 position;    // centre of mass, world frame, m
  math::Quat orientation; // body (principal) frame -> world
  double scale = 1.0;     // multiplies the template's lengths
};

struct Population {
  std::vector<ClumpInstance> clumps;
  std::vector<Pebble> pebbles;    // world frame
  std::vector<std::size_t> owner; // clump index of each pebble
};

// [population.angularity] style table: one key per group name ("375-450", ..., ">675"), each a
// proportion in [0, 1]; absent groups are 0. InputError naming the key for an unknown group, a
// negative proportion or proportions not summing to 1 (within 1e-6).
std::array<double, ai_groups.size()> read_group_proportions(const io::DeckTable& table);
// A deck table's `angularity` table (read_group_proportions) or `group = "..."`: every clump
// from one group (a sweep's choice axis over AI groups); exactly one of the two.
std::array<double, ai_groups.size()> read_group_choice(const io::DeckTable& t);

// The [population] table of a deck: seed, box = [x, y, z] lengths from the origin,
// [[population.size]] with size and count, [population.angularity] or group = "450-525" (every
// clump from one AI group).
PopulationSpec read_population_spec(const io::DeckTable& population);

Population generate_population(const PopulationSpec& spec,
                               const std::vector<LibraryTemplate>& library);

// CSV for the engine: clumps (id, template, group, x, y, z, qw, qx, qy, qz, scale) and pebbles
// (clump, x, y, z, radius), SI units.
std::string clumps_csv(const Population& p, const std::vector<LibraryTemplate>& library);
std::string pebbles_csv(const Population& p);

} // namespace mixdem::shape

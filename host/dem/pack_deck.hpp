#pragma once
// Gravity packing decks (seed 5.3.2-5.3.4): the model (materials, box walls, contact law,
// damping, time step), the particles (generated from a gradation or read from a particle CSV),
// the run limits (equilibrium ratio, cycle and wall-clock limits), the measurements and the
// outputs. Every key is checked: unknown keys, bad values and particles outside the box are
// InputErrors naming the key (and line), raised before anything is written.
#include "host/dem/clump_deck.hpp"
#include "host/dem/generation.hpp"
#include "host/dem/measurement.hpp"
#include "host/dem/model.hpp"
#include "host/dem/simulation.hpp"

#include <optional>
#include <string>
#include <vector>

namespace mixdem::dem {

struct BoxSpec {
  math::Vec3 size;  // m; floor at z = 0, sides at x = 0, size.x and y = 0, size.y
  bool lid = false; // a top wall at z = size.z
};

struct ParticleSource {
  std::optional<std::string> file;     // particle CSV (relative paths: to the deck's folder)
  std::vector<SizeFraction> fractions; // when generated
  PlacementRegion region;
  GenerationOptions generation;
};

struct MeasureSpec {
  std::vector<MeasurementSphere> spheres;
  int random_count = 0;
  double random_radius = 0.0;
  std::uint64_t random_seed = 1;
  // Random spheres keep this far from the side walls, the floor and the bed's top (interior
  // spheres, clear of the wall layer), m.
  double random_margin = 0.0;
  std::vector<double> hide_below; // ball-hiding radii: statistics of balls >= each (seed 5.3.6)
};

// Optional first stage of the run (seed 5.3.2 drops the balls, then compacts them to
// equilibrium): for `cycles` cycles the balls fall with their own local damping and, under
// density scaling, with gravity on the scaled inertial mass (each ball falls as a ball of its
// scaled density would, instead of fines drifting down at g / scale). Over its last
// `unload_cycles` the weights return linearly to the true ones, so the bed unloads quasi-statically
// instead of springing back. The equilibrium check starts after it, with the true weights and the
// model's damping.
struct DepositionSpec {
  long cycles = 0;
  bool scaled_weight = true;
  long unload_cycles = 0;
  double local_damping = 0.7;
  // Weight scaling (Simulation::set_weight_scaling) for the chunk starting at `cycle`.
  double weight_scaling(long cycle) const;
};

struct OutputSpec {
  std::string directory;        // "" = the deck's name without extension, in the working folder
  long snapshot_interval = 0;   // cycles between HDF5 snapshots, 0 = final snapshot only
  long checkpoint_interval = 0; // cycles between checkpoints, 0 = final checkpoint only
};

struct PackDeck {
  std::string file; // as given
  std::string text; // the whole deck, stored in every output file
  std::string title;
  Model model;
  BoxSpec box;
  int ball_material = 0;
  ParticleSource particles; // may be empty when the deck has clumps
  std::optional<ClumpSource> clumps;
  std::optional<DepositionSpec> deposition;
  RunLimits limits;
  MeasureSpec measure;
  OutputSpec output;
};

PackDeck load_pack_deck(const std::string& path);

// What every engine deck shares (specimen decks too): the [[material]] tables, [model] (law,
// gravity, damping, time step, density scaling) and the [[contact_law]] tables.
void read_model_tables(const io::DeckTable& root, Model& model);
// Index of the [[material]] named by t[key]; InputError naming the key otherwise.
int material_index(const io::DeckTable& t, const char* key, const std::vector<Material>& ms);
PackDeck parse_pack_deck(const std::string& text, const std::string& name);

struct PackParticles {
  ParticleSet particles;
  std::optional<GeneratedBalls> generated; // with the Table 5-9 style summary when generated
};

// Generates or reads the particles and checks that the box walls enclose every ball
// (InputError naming the ball).
PackParticles make_pack_particles(const PackDeck& deck);

// Index of the floor wall in Model::walls (its force is the bed's weight at equilibrium).
constexpr std::size_t floor_wall = 0;

} // namespace mixdem::dem

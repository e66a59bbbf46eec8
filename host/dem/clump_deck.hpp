#pragma once
// Clump populations in packing decks (seed 9.2.2): a [clumps] table names a template library
// (host/shape/library.hpp, e.g. inputs/clumps/library.toml), the clumps' material, and the
// population as host/shape/population.hpp reads it (seed, box = placement region from the
// origin, [[clumps.size]] size + count, [clumps.angularity] proportions per AI group).
// `each_group = true` runs the deck once per AI group of the library instead (the same
// gradation, every clump from that group), for the angularity packing study; `study_seeds =
// [11, 12, 13]` repeats each group's packing with each placement seed (default: `seed` alone).
#include "host/dem/model.hpp"
#include "host/dem/particle_set.hpp"
#include "host/dem/simulation.hpp"
#include "host/io/deck.hpp"
#include "host/shape/population.hpp"

#include <optional>
#include <string>
#include <vector>

namespace mixdem::dem {

struct ClumpSource {
  std::string library; // index file
  std::vector<shape::LibraryTemplate> templates;
  shape::PopulationSpec population;
  int material = 0;
  bool each_group = false;
  std::vector<std::uint64_t> study_seeds; // each_group only; empty: the population's seed
};

// Reads [clumps] if present and puts one ClumpShape per library template into model (shape index
// = template index). InputError naming the key, or the library file, otherwise.
std::optional<ClumpSource> read_clump_source(const io::DeckTable& root,
                                             const std::string& deck_file, Model& model);

// Reads a template library (index file) and appends one ClumpShape per template to model, in the
// library's order; InputError when the file is unreadable or lists no templates.
std::vector<shape::LibraryTemplate> load_clump_shapes(const std::string& library, Model& model);
// Appends the population's clumps (ids after the balls' largest id) to `particles`.
void add_clump_population(const ClumpSource& source, ParticleSet& particles);

// Solid volume of free balls plus clumps (union volumes), m^3.
double solid_volume(const Model& model, const ParticleSet& particles);
// Mass of free balls plus clumps, kg.
double total_mass(const Model& model, const ParticleSet& particles);

// Porosity of the box [lo, hi] from the union of all balls (pebbles overlap, so sphere volumes
// cannot be summed): the fraction of an n x n x n lattice of cell-centre points that no ball
// covers. Lattice error ~ (surface / volume) x cell size; n = 100 gives about 0.3 % absolute on
// 10 mm grains in a 50 mm box.
double lattice_porosity(const ParticleSet& particles, const math::Vec3& lo, const math::Vec3& hi,
                        int n = 100);

// Coordination number of bodies (free balls and clumps): distinct touching neighbour bodies per
// body, so a clump touching another at two pebble pairs counts once.
double body_coordination_number(const ParticleSet& particles,
                                const std::vector<ContactRecord>& contacts);

} // namespace mixdem::dem

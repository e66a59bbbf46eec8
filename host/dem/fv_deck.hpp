#pragma once
// `mixdem fv-dem` decks: a packing deck (model, materials, box, the gradation under [particles]
// down to the finest simulated sieve, deposition, run limits, measurement spheres, outputs) plus
// an [fv] table that cuts the gradation into the stages of seed Figure 5-8 and says how a stage is
// measured and how f_v below the finest simulated sieve is set. Every key is checked, and so is
// whether each stage can be generated in the box, before anything runs.
#include "host/dem/fv_protocol_spec.hpp"
#include "host/dem/pack_deck_reader.hpp"
#include "mixdesign/fv_table.hpp"

#include <optional>
#include <string>
#include <vector>

namespace mixdem::dem {

// Which porosity enters eq. (5.12): the mean of the random measurement spheres (Table 5-10) or
// the bulk porosity 1 - V_s / V of the bed's total volume.
enum class FvPorosity { Spheres, Bulk };
// Bed height for the total volume: the mean over floor columns of the highest ball top in each
// column (the bed's mean top surface), or the single highest ball top.
enum class BedHeightRule { MeanTop, Highest };

// One stage of Figure 5-8: the fractions it adds (the basic model holds several) and the sieves
// the f_v table lists its f_v at (each fraction's upper sieve: the f_v listed for sieve d applies
// to the material passing d and retained on the next smaller sieve).
struct FvStageSpec {
  std::vector<SizeFraction> fractions;
  std::vector<double> sieves_mm;
  std::string label; // "12.5-19, 9.5-12.5" or "1.18-2.36"
};

// [fv.densify]: a pass before each stage's compaction, with the aggregate's friction replaced
// (PFC's "compact frictionless, then switch friction on") and optionally a heavier gravity, for
// up to max_cycles (or the [run] criterion); the stage then compacts from that bed with the
// deck's own friction and gravity.
struct DensifySpec {
  double friction = 0.0;
  std::optional<double> gravity; // m/s2, magnitude
  long max_cycles = 0;
};

struct FvDeck {
  PackDeck pack;
  std::vector<double> sieves_mm; // the whole gradation, largest first
  std::vector<double> passing;
  double nmps_mm = 0.0;
  double basic_sieve_mm = 0.0;  // the smallest sieve of the basic model's fractions
  double finest_sieve_mm = 0.0; // particles.smallest_sieve
  FvPorosity porosity = FvPorosity::Spheres;
  BedHeightRule bed_height = BedHeightRule::MeanTop;
  // m: the measurement spheres keep this far from the side walls, the floor and the bed top, so
  // that they sample the interior and not the looser layer a wall orders (Table 5-10's points).
  double sphere_clearance = 0.0;
  // Below the finest simulated sieve: eq. (5.10) f_v = -1 (fill), or a table's values.
  std::optional<mix::FvTable> fines_table; // none: fill
  std::string table_name;
  mix::GradationType gradation_type = mix::GradationType::Coarse;
  std::vector<FvStageSpec> stages;
  std::optional<DensifySpec> densify;
  std::optional<ExpandSpec> expand; // the basic model only
  std::optional<ServoSpec> servo;   // every stage
};

FvDeck load_fv_deck(const std::string& path);
FvDeck parse_fv_deck(const std::string& text, const std::string& name);

// Densest bed the feasibility checks assume (random close packing of spheres): a stage's bed is
// at least its solid volume over this fraction of the box floor high.
constexpr double densest_solid_fraction = 0.64;

} // namespace mixdem::dem

#pragma once
// The sequential packing pipeline of seed Figure 5-8 (`mixdem fv-dem`): the basic model of the
// coarsest fractions is generated and compacted to the deck's criterion; each later stage
// generates the next finer fraction above the previous stage's compacted bed (that bed, not a
// fresh one), lets it fall in and compacts again. Every stage is a packing run of its own folder
// (host/dem/pack_run.cpp: results.json, particles.csv, checkpoint.h5), so a stopped pipeline
// continues from its last complete stage, and a stage stopped by its wall-clock limit from its
// checkpoint. After each stage: bed height (FvDeck::bed_height), total volume, porosity in random
// measurement spheres and in bulk, coordination, mean contact force, ball hiding; then f_v by
// eq. (5.12) and f_s by eq. (5.19) (mixdesign/fv_from_packing.hpp).
// With [clumps] the basic model is the clump population alone (fv_deck.cpp refuses later stages),
// measured by the clumps' union volumes and touching clumps per clump.
#include "host/dem/fv_deck.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace mixdem::dem {

struct FvRunOptions {
  std::string output_directory; // overrides the deck's [output] directory when set
  int repeat = 1;               // seeds: run r (0-based) uses particles.seed + r, measure.seed + r
  bool progress = true;
  bool plots = true; // f_v and f_s against sieve size, porosity per stage (gnuplot SVG + PNG)
};

struct FvResult {
  nlohmann::json results; // also <output>/fv_dem.json when complete
  std::string report;
  bool complete = false; // false: a stage stopped at its wall-clock limit; run again to continue
};

FvResult run_fv_pipeline(const FvDeck& deck, const FvRunOptions& options);

// Upper bound on --repeat (each repeat is a whole pipeline).
constexpr int max_fv_repeats = 100;

} // namespace mixdem::dem

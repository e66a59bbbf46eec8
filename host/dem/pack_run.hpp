#pragma once
// Runs a packing deck: particles -> Simulation -> gravity deposition to the deck's limits, with
// a progress line, periodic snapshots and checkpoints, restart from a checkpoint, and the
// measurements of seed 5.3.4-5.3.7 on the final bed. Every output file records the MixDEM
// version and the full deck; nothing is written before the deck and particles are validated.
#include "host/dem/pack_deck.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>

namespace mixdem::dem {

struct PackRunOptions {
  std::string output_directory;       // overrides the deck's [output] directory when set
  std::optional<std::string> restart; // checkpoint to continue from (bit-identically)
  bool progress = true;               // progress line on stderr
};

struct PackResult {
  nlohmann::json results; // also written to <output>/results.json
  std::string report;     // the text summary
};

// InputError for bad input (exit 2); a SimulationFault becomes a NumericalError naming the
// cycle, the ball and the last good checkpoint (exit 3).
PackResult run_pack(const PackDeck& deck, const PackRunOptions& options);

// [clumps] each_group = true: the deck once per AI group that has templates in the library
// (every clump from that group, same gradation and seed), outputs in <output>/<group>/, and a
// table of bulk porosity and coordination numbers per group (results.json: "groups").
PackResult run_angularity_study(const PackDeck& deck, const PackRunOptions& options);

// Where a run writes: the option's folder, else the deck's [output] directory, else the deck's
// name without extension.
std::filesystem::path pack_output_directory(const PackDeck& deck, const PackRunOptions& options);

// Measurements of a configuration in the deck's box (used on the final bed).
nlohmann::json measure_bed(const PackDeck& deck, const ParticleSet& particles,
                           const std::vector<ContactRecord>& contacts);

} // namespace mixdem::dem

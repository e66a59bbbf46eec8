#pragma once
// The passes [fv.expand] and [fv.servo] run before a stage's own compaction (host/dem/
// fv_protocol_spec.hpp says what each does). A pass runs in its own folder of the stage and
// leaves the bed it ends with (particles.csv) and what it measured (pass.json); a folder with
// both is a finished pass, which a continued pipeline reads instead of running it again. Passes
// are short and deterministic, so one stopped part-way simply runs again.
#include "host/dem/fv_deck.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <string>

namespace mixdem::dem {

struct PassResult {
  std::string particles_csv; // the bed the stage's compaction starts from
  nlohmann::json summary;    // pass.json
};

// [fv.expand]: the ratio of the start radii to the full ones, cbrt(start_fraction / (1 - n)),
// and the lid height at which the basic model's balls at full size fill the box to porosity n.
double expansion_radius_ratio(const ExpandSpec& e);
double expansion_lid_height(const FvDeck& d);
// The basic model's balls at the start radii, placed at random below the lid.
ParticleSet expansion_start(const FvDeck& d, std::uint64_t seed);
PassResult run_expand_pass(const FvDeck& d, const std::string& input_csv,
                           const std::filesystem::path& dir, bool progress);

PassResult run_servo_pass(const FvDeck& d, const std::string& input_csv,
                          const std::filesystem::path& dir, bool progress);

} // namespace mixdem::dem

#pragma once
// What the fv-dem passes share: their folder's files and the lid they close the box with.
#include "host/dem/fv_passes.hpp"
#include "host/dem/simulation.hpp"

#include <optional>

namespace mixdem::dem {

// The finished pass in `dir` (particles.csv and pass.json), if there is one; InputError naming
// `field` when it ran with settings other than `settings` (its pass.json "settings").
std::optional<PassResult> finished_pass(const std::filesystem::path& dir, const char* field,
                                        const nlohmann::json& settings);
// Writes the bed and the summary (with the MixDEM version and the deck) atomically, the
// summary last, so a folder with pass.json holds a whole pass.
PassResult write_pass(const std::filesystem::path& dir, const FvDeck& d, const Simulation& sim,
                      const nlohmann::json& settings, nlohmann::json summary);
// The deck's model with a lid (a wall of the box's material facing down) at height z; its
// index is the last of Model::walls.
Model with_lid(const Model& model, double z);
// Vertical stress on the lid: the particles' upward force on it over the floor area, Pa.
double lid_stress(const Simulation& sim, const FvDeck& d);

struct LidServo {
  double stress = 0.0;   // Pa, the target (0: until the lid carries nothing)
  double max_step = 0.0; // m per cycle
  double tolerance = 0.05;
  long max_cycles = 0; // cycles of this servo
};
// Moves the lid (the last wall) toward the target stress for at most s.max_cycles cycles: every
// 10 cycles it steps down while the stress is below the tolerance band, up while above, and
// holds inside it; its step grows by a fifth while the stress stays on one side, up to
// max_step, and halves when it crosses the band, so it neither crawls over a soft, rearranging
// bed nor rings against the stiff contacts of a settled one. True when it ends inside the band
// with the bed at [run]'s criterion (checked every run.check_interval cycles).
bool servo_lid(Simulation& sim, const FvDeck& d, const LidServo& s);

} // namespace mixdem::dem

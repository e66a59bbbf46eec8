#pragma once
// What the loading tests on a virtual specimen (`mixdem emod`, `mixdem strength`) share: the
// specimen read back from <output>/specimen (made there first, refused when another deck made it),
// the engine model of a test on it, and the platen gap.
#include "host/dem/simulation.hpp"
#include "host/lab/specimen_deck.hpp"

#include <filesystem>
#include <optional>
#include <vector>

namespace mixdem::lab {

// The model of a test: the specimen's walls held still (the side walls of `side_material` when
// set: a soft membrane for a very small confinement); no gravity (the unstressed mastic would
// creep under the specimen's weight), no local damping, true masses; aggregate-wall contacts are
// PFC linear springs of `aggregate_modulus` and the wall's unless `wall_laws` gives the pair's
// law; `mastic` replaces the aggregate pair's law, `wall_laws` (aggregate against a wall's
// material) the specimen's law of the same pair.
dem::Model loading_model(const dem::Model& specimen, int aggregate, const dem::PairLaw& mastic,
                         const std::vector<dem::Wall>& walls, std::optional<int> side_material,
                         double aggregate_modulus, const std::vector<dem::PairLaw>& wall_laws = {});

double platen_gap(const std::vector<dem::Wall>& walls);

// The specimen of `deck` from <dir>/specimen/checkpoint.h5, made there when <dir>/specimen has no
// results.json (written last); InputError naming output.directory when the saved one was made
// from other specimen keys (specimen_fingerprint.hpp): the results kept beside it were measured
// on that specimen, so it is refused, not rebuilt.
struct TestSpecimen {
  std::filesystem::path checkpoint;
  dem::Simulation simulation;
};
TestSpecimen test_specimen(const SpecimenDeck& deck, const std::filesystem::path& dir);

} // namespace mixdem::lab

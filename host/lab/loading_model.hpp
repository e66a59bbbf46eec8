#pragma once
// What the loading tests on a virtual specimen (`mixdem emod`, `mixdem strength`) share: the
// specimen read back from <output>/specimen (made there first), the engine model of a test on it,
// and the platen gap.
#include "host/dem/simulation.hpp"
#include "host/lab/specimen_deck.hpp"

#include <filesystem>
#include <optional>
#include <vector>

namespace mixdem::lab {

// The model of a test: the specimen's walls held still (the side walls of `side_material` when
// set: a soft membrane for a very small confinement); no gravity (the unstressed mastic would
// creep under the specimen's weight), no local damping, true masses; aggregate-wall contacts are
// PFC linear springs of `aggregate_modulus` and the wall's; `mastic` replaces the aggregate
// pair's law.
dem::Model loading_model(const dem::Model& specimen, int aggregate, const dem::PairLaw& mastic,
                         const std::vector<dem::Wall>& walls, std::optional<int> side_material,
                         double aggregate_modulus);

double platen_gap(const std::vector<dem::Wall>& walls);

// The specimen of `deck` from <dir>/specimen/checkpoint.h5, made there on the first run.
struct TestSpecimen {
  std::filesystem::path checkpoint;
  dem::Simulation simulation;
};
TestSpecimen test_specimen(const SpecimenDeck& deck, const std::filesystem::path& dir);

} // namespace mixdem::lab

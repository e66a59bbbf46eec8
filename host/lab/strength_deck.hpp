#pragma once
// Strength decks (`mixdem strength`, seed 9.7): a specimen deck (specimen_deck.hpp) plus
// [strength]: the platen speeds (mm/min), the load fraction of the peak at which a test stops,
// the quasi-static control (a fixed time scale or a target inertial number), and one
// [[strength.temperature]] table per temperature with the mastic bond's parameters
// (law = "burgers_softening", host/contact/law_registry.cpp keys, and its bonding_gap).
#include "host/dem/model.hpp"
#include "host/lab/specimen_deck.hpp"

#include <optional>
#include <string>
#include <vector>

namespace mixdem::lab {

// Seed 9.7.1 and 9.7.5: 10, 50 and 100 mm/min at 100 F and 130 F.
inline const std::vector<double> seed_rates_mm_min{10.0, 50.0, 100.0};

struct MasticBond {
  double temperature_k = 0.0;
  dem::BurgersSofteningLaw::Pair bond; // SI, per contact
  double bonding_gap = 0.0;            // m: pebbles of different clumps closer than this bond
};

struct StrengthSpec {
  std::vector<double> rates_mm_min = seed_rates_mm_min;
  std::vector<MasticBond> temperatures;
  double stop_fraction = 0.5;   // the test ends when the load falls to this share of the peak
  double max_strain = 0.2;      // ... or at this strain
  double sample_strain = 2e-4;  // strain between two samples of the curve
  double seating_stress = 10e3; // Pa: the platens back off to it before the loading
  // The time scale s (docs/virtual-lab.md, "Strength"): fixed, or chosen so that the inertial
  // number at `reference_stress` is `inertial_number`.
  std::optional<double> time_scale;
  double inertial_number = 1e-4;
  double reference_stress = 0.3e6; // Pa
  std::optional<int> side_material;
  double aggregate_modulus = 30e9; // Pa, aggregate-wall springs (as in [emod])
};

struct StrengthDeck {
  SpecimenDeck specimen;
  StrengthSpec strength;
};

// A deck may carry [emod] too (emod_deck.hpp): it is checked, not run.
StrengthDeck load_strength_deck(const std::string& path);
// The deck's [strength] table, its materials those of `specimen`.
StrengthSpec read_strength_spec(const io::DeckTable& root, const SpecimenDeck& specimen);

// The condition's mastic bond, or InputError naming `key` when the deck has none there.
const MasticBond& bond_at(const StrengthSpec& s, double temperature_k, const std::string& key);

// InputError naming `key` unless 0 < rate <= 10000 mm/min.
void check_rate(double rate_mm_min, const std::string& key);

} // namespace mixdem::lab

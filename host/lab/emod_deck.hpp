#pragma once
// Dynamic modulus decks (`mixdem emod`, seed 9.5): a specimen deck (specimen_deck.hpp) plus
// [emod]: the frequencies, the strain amplitude (linear range 50-150 microstrain), cycles and
// analysed cycles, the seating stress, the quasi-static margin of the time scaling, and one
// [[emod.temperature]] table per calibrated temperature holding the mastic's Burger's contact
// parameters (law = "burgers", host/contact/law_registry.cpp keys) for the aggregate pair.
#include "host/dem/model.hpp"
#include "host/lab/specimen_deck.hpp"

#include <optional>
#include <string>
#include <vector>

namespace mixdem::lab {

// The AMPT grid (seed 9.4): 40, 70, 100, 130 F x 25, 10, 5, 1, 0.5, 0.1 Hz.
inline const std::vector<double> ampt_frequencies_hz{25.0, 10.0, 5.0, 1.0, 0.5, 0.1};

struct MasticAtTemperature {
  double temperature_k = 0.0;
  dem::BurgersLaw::Pair burgers; // SI, per contact (eqs. 9.7a-d)
};

struct EmodSpec {
  std::vector<double> frequencies_hz = ampt_frequencies_hz;
  std::vector<MasticAtTemperature> temperatures;
  double strain_amplitude = 100e-6;
  int cycles = 20, analysed_cycles = 10;
  bool aashto_cycles = false; // cycle_counts = "aashto_t342": per-frequency counts instead
  int samples_per_cycle = 100;
  double seating_stress = 10e3; // Pa
  // s f stays below the specimen's first axial natural frequency over this margin.
  double quasi_static_margin = 50.0;
  std::optional<double> time_scale; // fixed s instead of the automatic one
  // The test's time step over the critical one (the [model]'s, which the compaction uses, when
  // absent): the undamped test holds at 0.4 (docs/virtual-lab.md, "Cost").
  std::optional<double> time_step_safety;
  std::optional<int> side_material; // replaces the mould's side walls in the test (confinement)
  // Aggregate-wall contacts in the test are PFC linear springs of the aggregate's and the wall's
  // moduli (seed 4.4.2: aggregate 30 GPa), stiff beside the mastic so the platens add no
  // compliance; the compaction's softer grains only set the packing.
  double aggregate_modulus = 30e9;
  std::string output_directory; // [output] directory; "" = the deck's stem
  // `mixdem emod calibrate`'s measurements (temperature_f, frequency_hz, e_star_mpa,
  // phase_angle_deg), relative to the deck's folder; "" when the deck names none.
  std::string calibration_data;
  // [emod] parameters, relative to the deck's folder; "" when the deck names none.
  std::string parameters_file;
};

struct EmodDeck {
  SpecimenDeck specimen;
  EmodSpec emod;
};

// A deck may carry [strength] too (a study running both tests on one specimen, `mixdem sweep`'s
// command = ["emod", "strength"]): each loader checks the other's table.
EmodDeck load_emod_deck(const std::string& path);
// The deck's [emod] table; `path` resolves its files, `specimen` names the materials.
EmodSpec read_emod_spec(const io::DeckTable& root, const std::string& path,
                        const SpecimenDeck& specimen);

// The specimen of a specimen deck, an emod deck or a strength deck (whose [emod] or [strength]
// is checked too).
SpecimenDeck load_any_specimen_deck(const std::string& path);

struct CycleCount {
  int cycles = 0, analysed = 0;
};

// Loading and analysed cycles at `frequency_hz`: the deck's cycles / analysed_cycles (seed 9.5:
// 20 and the last 10), or with cycle_counts = "aashto_t342" the counts of AASHTO T 342 (25 and
// 10 Hz: 200, 5 Hz: 100, 1 Hz: 20, 0.5 and 0.1 Hz: 15), the last 5 analysed. InputError naming
// emod.cycle_counts for a frequency that standard has no count for.
CycleCount cycles_at(const EmodSpec& e, double frequency_hz);

// The condition's mastic, or InputError naming `key` when the deck has no parameters there.
const MasticAtTemperature& mastic_at(const EmodSpec& e, double temperature_k,
                                     const std::string& key);

} // namespace mixdem::lab

#pragma once
// The dynamic modulus test on a virtual specimen (seed 9.5): the specimen (made by
// specimen_run.hpp, or read back from its checkpoint) with the mastic's Burger's contacts of the
// condition's temperature, seated, then loaded by sinusoidal platen displacements from both
// ends; |E*| and phase angle from the last cycles (emod_analysis.hpp).
//
// Time scaling (docs/virtual-lab.md, "Time scaling"): with linear viscoelastic contacts the
// response depends on time only through omega C, so dividing every dashpot by s and loading at
// s f gives the same |E*| and phase angle as long as inertia stays negligible, i.e. s f well below
// the specimen's first axial natural frequency f_n (it is the exact transformation t -> t / s with
// masses kept instead of divided by s^2). s = f_n / (margin f) unless the deck fixes it; the
// kinetic-to-strain energy ratio of each test shows how quasi-static it stayed.
#include "host/dem/simulation.hpp"
#include "host/lab/emod_analysis.hpp"
#include "host/lab/emod_deck.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mixdem::lab {

struct EmodCondition {
  double temperature_k = 0.0;
  double frequency_hz = 0.0;
};

struct EmodRunOptions {
  std::string output_directory;          // overrides the deck's [output] directory when set
  std::vector<EmodCondition> conditions; // empty: every temperature x frequency of the deck
  bool progress = false;                 // a line per test and every 30 s on stderr
};

struct ConditionResult {
  EmodCondition condition;
  EmodAnalysis analysis;
  double time_scale = 1.0;
  double natural_frequency_hz = 0.0; // estimate that sets the time scale
  double kinetic_to_strain_energy = 0.0;
  double seating_stress = 0.0; // Pa, reached before the sinusoid
  long steps = 0;
  double time_step = 0.0; // s, of the scaled model
  double particle_steps_per_s = 0.0;
  LoadHistory history; // real (unscaled) time
};

// One condition on the specimen held by `specimen` (left unchanged); with `progress`, the test's
// time scale and step count, then its cycle every 30 s, on stderr.
ConditionResult run_condition(const dem::Simulation& specimen, const EmodDeck& deck,
                              const EmodCondition& condition, bool progress = false);

struct EmodResult {
  nlohmann::json results; // also <output>/results.json; "results" lists the conditions
  std::string report;
};

// Every requested condition; completed ones found in <output>/results.json are kept and skipped
// (a stopped run resumes); the results table is rewritten after each condition.
EmodResult run_emod(const EmodDeck& deck, const EmodRunOptions& options);

} // namespace mixdem::lab

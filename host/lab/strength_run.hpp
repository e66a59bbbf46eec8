#pragma once
// The strength test on a virtual specimen (seed 9.7): uniaxial compression between the platens
// at a constant speed until the load falls to a share of its peak (50 %), with the mastic as
// Burger's-softening bonds (kokkos_kernels/contact/burgers_softening_law.hpp) so that the rate
// effect comes from the binder's viscosity.
//
// Time scaling (docs/virtual-lab.md, "Strength"): t -> t / s maps the test at speed v onto one at
// s v with every dashpot divided by s and every mass divided by s^2, exactly (the softening slider
// is rate-independent). Keeping the masses is the real test with masses times s^2 (the mass
// scaling); it only adds inertia, negligible while the inertial number I = (s eps_dot) d
// sqrt(rho / sigma) stays well below 1e-3. s is chosen from a target I (or fixed by the deck),
// and the I at the peak is printed with every result.
#include "host/dem/simulation.hpp"
#include "host/lab/emod_analysis.hpp"
#include "host/lab/strength_deck.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace mixdem::lab {

struct StrengthCondition {
  double temperature_k = 0.0;
  double rate_mm_min = 0.0;
};

struct StrengthRunOptions {
  std::string output_directory;              // overrides the deck's [output] directory when set
  std::vector<StrengthCondition> conditions; // empty: every temperature x rate of the deck
};

struct StrengthResult {
  StrengthCondition condition;
  double peak_force = 0.0;  // N, the platens' mean
  double peak_stress = 0.0; // Pa
  double strain_at_peak = 0.0;
  bool reached_stop = false;    // the load fell to stop_fraction of the peak before max_strain
  double platen_mismatch = 0.0; // |top - bottom| / mean at the peak
  double time_scale = 1.0;
  double inertial_number = 0.0; // at the peak, scaled strain rate
  double seating_stress = 0.0;  // Pa, at the start of the loading
  long bonds_made = 0, bonds_broken = 0;
  long steps = 0;
  double time_step = 0.0; // s, of the scaled model
  double particle_steps_per_s = 0.0;
  LoadHistory curve; // real (unscaled) time, strain from the seated gap, platen stresses
};

// One condition on the specimen held by `specimen` (left unchanged).
StrengthResult run_strength_condition(const dem::Simulation& specimen, const StrengthDeck& deck,
                                      const StrengthCondition& condition);

struct StrengthRun {
  nlohmann::json results; // also <output>/results.json; "results" lists the conditions
  std::string report;
};

// Every requested condition; completed ones found in <output>/results.json are kept and skipped;
// the results table is rewritten after each condition.
StrengthRun run_strength(const StrengthDeck& deck, const StrengthRunOptions& options);

} // namespace mixdem::lab

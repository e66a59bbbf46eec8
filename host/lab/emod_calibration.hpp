#pragma once
// `mixdem emod calibrate` (seed 9.3, 9.5, done by hand in the seed): the mastic's micro
// parameters at each temperature adjusted until the virtual specimen reproduces the measured |E*|
// and phase angle at one calibration frequency (seed: 1 Hz). The start is the seed's own: the
// macro Burger's body of eq. (9.9) + (9.5)-(9.6) fitted to the measurements (`mixdem burgers
// fit`), through eq. (9.7) with L = twice the specimen's mean pebble radius.
//
// Two unknowns, both exact symmetries of a network of linear viscoelastic contacts: multiplying
// every stiffness and viscosity by `a` multiplies |E*| by a and leaves the phase angle; multiplying
// every viscosity by `b` (the dashpots' ratio to the springs, i.e. every relaxation time) gives the
// response at b f. Newton's method on (ln |E*|, phase) against (ln a, ln b) starts from the macro
// body's derivatives at the calibration frequency and updates them from each virtual test
// (Broyden's secant update) until |E*| is within `modulus_tolerance` and the phase within
// `phase_tolerance_deg`, or `max_tests` tests have run.
#include "host/contact/burgers_fit.hpp"
#include "host/dem/simulation.hpp"
#include "host/lab/emod_deck.hpp"

#include <nlohmann/json.hpp>

#include <vector>

namespace mixdem::lab {

struct CalibrationOptions {
  double frequency_hz = 1.0;
  int max_tests = 6;
  double modulus_tolerance = 0.03; // issue bar: 3 %
  double phase_tolerance_deg = 1.0;
  bool progress = false; // run_condition's lines on stderr
};

struct CalibrationTest {
  double stiffness_factor = 1.0, relaxation_factor = 1.0; // a and b of the header
  double e_star = 0.0, phase_deg = 0.0;                   // Pa, deg
};

struct TemperatureCalibration {
  double temperature_k = 0.0;
  contact::DynamicModulus target;                // measured at the calibration frequency
  std::vector<contact::DynamicModulus> measured; // every frequency at this temperature
  contact::MacroBurgers macro;                   // seed method, eq. (9.9) + (9.5)-(9.6)
  dem::BurgersLaw::Pair start, calibrated;       // micro parameters
  std::vector<CalibrationTest> tests;
  std::size_t best = 0; // the test whose parameters are `calibrated`
  bool converged = false;
};

// The micro parameters with every stiffness and viscosity times a, the viscosities also times b.
dem::BurgersLaw::Pair scaled_burgers(const dem::BurgersLaw::Pair& p, double a, double b);

// Calibrates the mastic at one temperature on `specimen` (the deck's saved specimen); `measured`
// holds that temperature's points (at least the highest and lowest frequency and the calibration
// one).
TemperatureCalibration calibrate_temperature(const dem::Simulation& specimen, const EmodDeck& deck,
                                             double temperature_k,
                                             const std::vector<contact::DynamicModulus>& measured,
                                             const CalibrationOptions& options);

// The calibrated [[emod.temperature]] tables as the emod decks read them ([emod] parameters).
std::string calibrated_toml(const std::vector<TemperatureCalibration>& c, double calibration_hz);

// A temperature's row of calibration.json: the tests, the macro body's predictions and the
// calibrated parameters (`calibrated_parameters`, SI), from which calibration_from_json gives back
// what calibrated_toml needs (a later run keeps the temperatures it does not calibrate again).
nlohmann::json calibration_json(const TemperatureCalibration& c);
TemperatureCalibration calibration_from_json(const nlohmann::json& row);

} // namespace mixdem::lab

#include "host/lab/emod_calibration.hpp"
#include "host/lab/emod_run.hpp"
#include "host/lab/loading_model.hpp"
#include "math/error.hpp"
#include "tests/lab/lab_fixture.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

using namespace mixdem;

namespace {

constexpr double kelvin_70f = (70.0 - 32.0) / 1.8 + 273.15;

} // namespace

TEST(EmodCalibration, FactorsScaleStiffnessesAndRelaxationTimes) {
  dem::BurgersLaw::Pair p;
  p.normal = {10.0, 20.0, 30.0, 40.0};
  p.shear = {1.0, 2.0, 3.0, 4.0};
  const dem::BurgersLaw::Pair q = lab::scaled_burgers(p, 3.0, 0.5);
  // a = 3 on every constant, b = 0.5 more on the viscosities: relaxation times C/K halve.
  EXPECT_DOUBLE_EQ(q.normal.maxwell_stiffness, 30.0);
  EXPECT_DOUBLE_EQ(q.normal.maxwell_viscosity, 30.0);
  EXPECT_DOUBLE_EQ(q.normal.kelvin_stiffness, 90.0);
  EXPECT_DOUBLE_EQ(q.normal.kelvin_viscosity, 60.0);
  EXPECT_DOUBLE_EQ(q.shear.maxwell_viscosity / q.shear.maxwell_stiffness,
                   0.5 * p.shear.maxwell_viscosity / p.shear.maxwell_stiffness);
}

// The whole loop on the tiny specimen at 70 F against Table 9-3's 1 Hz point (1465 MPa, 36.3
// deg), with the product's bars (the 3 % and 1 degree, 6 tests at most) and the deck's own
// test settings (4 cycles, automatic s): about 15 s of CPU.
TEST(EmodCalibration, ReachesTheOneHertzPointOnTheTinySpecimenSlow) {
  test::TempDir dir("emod_calibration");
  const lab::EmodDeck deck = lab::load_emod_deck(test::write_deck(dir, test::tiny_deck_text()));
  const lab::TestSpecimen made = lab::test_specimen(deck.specimen, dir.path() + "/out");
  const dem::Simulation& specimen = made.simulation;
  // Table 9-3 at 70 F (the rows the seed publishes).
  const std::vector<contact::DynamicModulus> measured{
      {25.0, 5036e6, 28.9}, {1.0, 1465e6, 36.3}, {0.1, 472e6, 36.0}};
  const lab::CalibrationOptions o; // 1 Hz, 3 %, 1 degree, 6 tests
  const lab::TemperatureCalibration c =
      lab::calibrate_temperature(specimen, deck, kelvin_70f, measured, o);
  ASSERT_TRUE(c.converged) << c.tests.size() << " tests, last " << c.tests.back().e_star * 1e-6
                           << " MPa " << c.tests.back().phase_deg << " deg";
  const lab::CalibrationTest& best = c.tests[c.best];
  EXPECT_NEAR(best.e_star / 1465e6, 1.0, 0.03);
  EXPECT_NEAR(best.phase_deg, 36.3, 1.0);
  // The first test is the seed's start: eq. (9.7) on the macro fit, factors 1.
  EXPECT_DOUBLE_EQ(c.tests.front().stiffness_factor, 1.0);
  EXPECT_DOUBLE_EQ(c.tests.front().relaxation_factor, 1.0);
  // The table reads back through [emod] parameters with the calibrated numbers.
  const std::string table = dir.path() + "/calibration.toml";
  std::ofstream(table) << lab::calibrated_toml({c}, 1.0);
  const lab::EmodDeck again = lab::load_emod_deck(test::write_deck(
      dir, test::regex_replaced(test::tiny_deck_text(), "side_material = \"membrane\"",
                                "side_material = \"membrane\"\nparameters = \"" + table + "\"")));
  const dem::BurgersLaw::Pair& read = lab::mastic_at(again.emod, kelvin_70f, "t").burgers;
  EXPECT_NEAR(read.normal.maxwell_stiffness / c.calibrated.normal.maxwell_stiffness, 1.0, 1e-8);
  EXPECT_NEAR(read.shear.kelvin_viscosity / c.calibrated.shear.kelvin_viscosity, 1.0, 1e-8);
}

// calibration.json's row gives back what calibration.toml is written from, so a later run keeps
// the temperatures it does not calibrate again.
TEST(EmodCalibration, AJsonRowGivesBackItsParameterTable) {
  lab::TemperatureCalibration c;
  c.temperature_k = kelvin_70f;
  c.target = {1.0, 1465e6, 36.3};
  c.measured = {c.target};
  c.macro = {100e6, 50e6, 20e6, 4e6};
  c.calibrated.normal = {1.5e7, 2.5e6, 6.5e6, 5.5e5};
  c.calibrated.shear = {1.0e7, 1.5e6, 4.5e6, 3.5e5};
  c.tests = {{1.0, 1.0, 500e6, 38.2}, {9.5, 0.27, 1489e6, 36.19}, {9.0, 0.3, 1400e6, 37.0}};
  c.best = 1;
  c.converged = true;
  const lab::TemperatureCalibration back = lab::calibration_from_json(lab::calibration_json(c));
  EXPECT_NEAR(back.temperature_k, kelvin_70f, 1e-9);
  EXPECT_EQ(back.best, 1u);
  EXPECT_EQ(back.tests.size(), 3u);
  EXPECT_EQ(lab::calibrated_toml({back}, 1.0), lab::calibrated_toml({c}, 1.0));
  nlohmann::json bad = lab::calibration_json(c);
  bad["best_test"] = 3;
  EXPECT_THROW(lab::calibration_from_json(bad), InputError);
}

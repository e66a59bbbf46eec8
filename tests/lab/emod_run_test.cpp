#include "host/lab/emod_run.hpp"
#include "host/lab/specimen_run.hpp"
#include "math/error.hpp"
#include "tests/lab/lab_fixture.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

using namespace mixdem;
namespace fs = std::filesystem;

namespace {

constexpr double kelvin_70f = (70.0 - 32.0) / 1.8 + 273.15;

// The tiny deck at time scale s, with `extra` [emod] keys.
lab::ConditionResult run_at(const test::TempDir& dir, const dem::Simulation& specimen, double s,
                            const std::string& extra = "") {
  const std::string text = test::regex_replaced(
      test::tiny_deck_text(), "side_material = \"membrane\"",
      "side_material = \"membrane\"\ntime_scale = " + std::to_string(s) + "\n" + extra);
  const lab::EmodDeck d = lab::load_emod_deck(test::write_deck(dir, text));
  return lab::run_condition(specimen, d, {kelvin_70f, 10.0});
}

} // namespace

TEST(EmodRun, HalvingTheTimeScaleChangesTheModulusByLessThanOnePercentSlow) {
  test::TempDir dir("emod_scale");
  lab::SpecimenDeck sd = lab::load_any_specimen_deck(test::write_deck(dir, test::tiny_deck_text()));
  const lab::SpecimenResult made = lab::run_specimen(sd, {dir.path() + "/specimen"});
  const dem::Simulation specimen = dem::Simulation::restart(made.checkpoint.string());
  const lab::ConditionResult a = run_at(dir, specimen, 20.0);
  const lab::ConditionResult b = run_at(dir, specimen, 10.0);
  // Issue bar: |E*| within 1 % when s halves (the reduction is exact while quasi-static).
  EXPECT_NEAR(a.analysis.fit.e_star / b.analysis.fit.e_star, 1.0, 0.01);
  EXPECT_NEAR(a.analysis.fit.phase_deg, b.analysis.fit.phase_deg, 1.0);
  // A viscoelastic specimen: stress leads strain, by less than a Maxwell fluid's 90 degrees.
  EXPECT_GT(b.analysis.fit.phase_deg, 1.0);
  EXPECT_LT(b.analysis.fit.phase_deg, 90.0);
  // The platens carry the same load (quasi-static) and the sinusoids fit.
  EXPECT_LT(b.analysis.platen_mismatch, 0.05);
  EXPECT_GT(b.analysis.stress_r_squared, 0.99);
  // The imposed amplitude comes back from the platen gap.
  EXPECT_NEAR(b.analysis.strain_amplitude, 100e-6, 2e-6);
  EXPECT_DOUBLE_EQ(b.time_scale, 10.0);
  // The undamped test at twice the step ([emod] time_step_safety 0.4 against the [model]'s 0.2):
  // the central-difference error is second order in dt, so the result moves by far less than
  // the 1 % the time scale is held to (measured 0.02 %).
  const lab::ConditionResult c = run_at(dir, specimen, 10.0, "time_step_safety = 0.4");
  EXPECT_DOUBLE_EQ(c.time_step / b.time_step, 2.0);
  EXPECT_NEAR(c.analysis.fit.e_star / b.analysis.fit.e_star, 1.0, 0.005);
  EXPECT_NEAR(c.analysis.fit.phase_deg, b.analysis.fit.phase_deg, 0.2);
  EXPECT_LT(c.kinetic_to_strain_energy, 1e-3);
  // The C-1 decks' automatic s at quasi_static_margin = 20 against twice the margin (half the
  // s): a bar loaded from both ends at f has the quasi-static stiffness times x cot x, x = pi f
  // / (2 f_n), i.e. 0.2 % softer at f_n / 20 and 0.05 % at f_n / 40 (measured 0.19 %).
  const auto at_margin = [&](int m) {
    const std::string text = test::regex_replaced(
        test::tiny_deck_text(), "side_material = \"membrane\"",
        "side_material = \"membrane\"\ntime_step_safety = 0.4\nquasi_static_margin = " +
            std::to_string(m));
    return lab::run_condition(specimen, lab::load_emod_deck(test::write_deck(dir, text)),
                              {kelvin_70f, 10.0});
  };
  const lab::ConditionResult m20 = at_margin(20), m40 = at_margin(40);
  EXPECT_NEAR(m20.time_scale / m40.time_scale, 2.0, 0.2);
  EXPECT_NEAR(m20.analysis.fit.e_star / m40.analysis.fit.e_star, 1.0, 0.01);
  EXPECT_NEAR(m20.analysis.fit.phase_deg, m40.analysis.fit.phase_deg, 0.5);
  EXPECT_LT(m20.kinetic_to_strain_energy, 0.02);
  // Seating: the test starts from the deck's seating stress (10 kPa, the servo's target; 10 %
  // for the servo's last chunk), not from a compaction prestress, so the mean stress over the
  // test stays within the seating stress plus a few stress amplitudes of the haversine.
  for (const lab::ConditionResult* r : {&a, &b}) {
    EXPECT_NEAR(r->seating_stress / 10e3, 1.0, 0.1);
    const std::vector<double> stress = r->history.stress();
    double mean = 0.0;
    for (double x : stress)
      mean += x / static_cast<double>(stress.size());
    EXPECT_GT(mean, 0.0);
    EXPECT_LT(mean, 10e3 + 3.0 * r->analysis.stress_amplitude) << mean;
  }
}

TEST(EmodRun, ResultsTableAndResumeSlow) {
  test::TempDir dir("emod_table");
  const std::string text =
      test::regex_replaced(test::tiny_deck_text(), "side_material = \"membrane\"",
                           "side_material = \"membrane\"\ntime_scale = 10");
  const lab::EmodDeck d = lab::load_emod_deck(test::write_deck(dir, text));
  lab::EmodRunOptions o;
  o.output_directory = dir.path() + "/out";
  const lab::EmodResult r = lab::run_emod(d, o);
  ASSERT_EQ(r.results["results"].size(), 1u);
  const auto& row = r.results["results"][0];
  EXPECT_NEAR(row["temperature_f"].get<double>(), 70.0, 1e-9);
  EXPECT_DOUBLE_EQ(row["frequency_hz"].get<double>(), 10.0);
  for (const char* k :
       {"e_star_mpa", "phase_angle_deg", "e_star_9_10_mpa", "phase_angle_9_10_deg", "stress_fit_r2",
        "platen_force_mismatch", "kinetic_to_strain_energy_ratio", "time_scale"})
    EXPECT_TRUE(row.contains(k)) << k;
  for (const char* f : {"results.csv", "results.json", "history_70F_10Hz.h5",
                        "hysteresis_70F_10Hz.svg", "specimen/checkpoint.h5"})
    EXPECT_TRUE(fs::exists(o.output_directory + "/" + f)) << f;
  // A second run keeps the completed condition instead of running it again.
  const lab::EmodResult again = lab::run_emod(d, o);
  EXPECT_NE(again.report.find("kept from an earlier run"), std::string::npos);
  EXPECT_EQ(again.results["results"], r.results["results"]);
}

TEST(EmodRun, TemperatureWithoutMasticParametersIsRefusedBeforeAnythingRuns) {
  test::TempDir dir("emod_temperature");
  const lab::EmodDeck d = lab::load_emod_deck(test::write_deck(dir, test::tiny_deck_text()));
  lab::EmodRunOptions o;
  o.output_directory = dir.path() + "/out";
  o.conditions = {{(40.0 - 32.0) / 1.8 + 273.15, 10.0}};
  try {
    lab::run_emod(d, o);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--temperature"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("40F"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(o.output_directory));
}

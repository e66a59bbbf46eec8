// The strength test on the tiny specimen (tests/lab/data/strength_tiny.toml, 21 clumps):
// quasi-static (inertial number well below 1e-3, a peak independent of the mass scaling) and the
// seed's findings (9.7.5): the strength rises with the loading rate, and by more at the higher
// temperature; and the stop at half the peak where the bonds break. At 10 mm/min no bond breaks
// and the load stays up, so the grid stops at max_strain (4 %).
#include "host/lab/specimen_run.hpp"
#include "host/lab/strength_run.hpp"
#include "tests/lab/lab_fixture.hpp"

#include <gtest/gtest.h>

#include <filesystem>

using namespace mixdem;
namespace fs = std::filesystem;

namespace {

constexpr double kelvin_100f = (100.0 - 32.0) / 1.8 + 273.15;
constexpr double kelvin_130f = (130.0 - 32.0) / 1.8 + 273.15;

lab::StrengthDeck deck_with(const test::TempDir& dir, const std::string& extra) {
  const std::string text =
      test::regex_replaced(test::tiny_deck_text("strength_tiny"), "side_material = \"membrane\"",
                           "side_material = \"membrane\"\n" + extra);
  return lab::load_strength_deck(test::write_deck(dir, text));
}

dem::Simulation tiny_specimen(const test::TempDir& dir, const lab::StrengthDeck& d) {
  const lab::SpecimenResult made = lab::run_specimen(d.specimen, {dir.path() + "/specimen"});
  return dem::Simulation::restart(made.checkpoint.string());
}

} // namespace

// The test at time scale s is the real one with every mass times s^2; doubling s quadruples the
// mass scaling (625 -> 2500 at 130 F, 10 mm/min, where the peak is the mastic's viscous flow).
// Bar: the peak within 3 % (inertia adds ~I ~ 1e-4 to the stress; the rest is the sampling of the
// curve). Dashpots left undivided by s are caught by the rate test below, not here: both runs
// are then in the Maxwell springs' elastic range and agree with each other.
TEST(StrengthRun, ThePeakDoesNotDependOnTheMassScalingSlow) {
  test::TempDir dir("strength_mass");
  const lab::StrengthDeck a = deck_with(dir, "time_scale = 25");
  const dem::Simulation specimen = tiny_specimen(dir, a);
  const lab::StrengthDeck b = deck_with(dir, "time_scale = 50");
  const lab::StrengthResult ra = lab::run_strength_condition(specimen, a, {kelvin_130f, 10.0});
  const lab::StrengthResult rb = lab::run_strength_condition(specimen, b, {kelvin_130f, 10.0});
  EXPECT_DOUBLE_EQ(ra.time_scale, 25.0);
  EXPECT_DOUBLE_EQ(rb.time_scale, 50.0);
  EXPECT_NEAR(rb.peak_stress / ra.peak_stress, 1.0, 0.03);
  EXPECT_NEAR(rb.strain_at_peak, ra.strain_at_peak, 0.2 * ra.strain_at_peak);
  // I doubles with s (the scaled strain rate), within the rounding of the peak stress.
  EXPECT_NEAR(rb.inertial_number / ra.inertial_number, 2.0, 0.05);
  for (const lab::StrengthResult* r : {&ra, &rb}) {
    EXPECT_LT(r->inertial_number, 2e-4);
    EXPECT_GT(r->bonds_made, 0);
    // Quasi-static: both platens carry the same load at the peak.
    EXPECT_LT(r->platen_mismatch, 0.05);
    EXPECT_GT(r->strain_at_peak, 0.0);
    EXPECT_LE(r->strain_at_peak, r->curve.strain.back());
    EXPECT_NEAR(r->peak_force, r->peak_stress * lab::specimen_prism(a.specimen.specimen).area(),
                1e-9 * r->peak_force);
  }
}

TEST(StrengthRun, StrengthRisesWithRateAndMoreAtTheHigherTemperatureSlow) {
  test::TempDir dir("strength_grid");
  const lab::StrengthDeck d = deck_with(dir, "");
  lab::StrengthRunOptions o;
  o.output_directory = dir.path() + "/out";
  const lab::StrengthRun run = lab::run_strength(d, o);
  const nlohmann::json& rows = run.results["results"];
  ASSERT_EQ(rows.size(), 4u);
  const auto peak = [&](double t_f, double rate) {
    for (const nlohmann::json& r : rows)
      if (std::fabs(r["temperature_f"].get<double>() - t_f) < 0.01 &&
          r["rate_mm_min"].get<double>() == rate)
        return r["peak_stress_kpa"].get<double>();
    ADD_FAILURE() << t_f << "F " << rate;
    return 0.0;
  };
  const double gain_100 = peak(100, 100) / peak(100, 10);
  const double gain_130 = peak(130, 100) / peak(130, 10);
  EXPECT_GT(gain_100, 1.05);
  EXPECT_GT(gain_130, gain_100);
  for (const nlohmann::json& r : rows) {
    for (const char* k : {"temperature_f", "rate_mm_min", "peak_force_n", "peak_stress_kpa",
                          "strain_at_peak", "inertial_number", "time_scale", "mass_scaling"})
      EXPECT_TRUE(r.contains(k)) << k;
    EXPECT_LT(r["inertial_number"].get<double>(), 1e-3);
    // Stopped at half the peak or at max_strain.
    EXPECT_TRUE(r["reached_stop_fraction"].get<bool>() || r["final_strain"].get<double>() >= 0.04);
  }
  for (const char* f : {"results.csv", "results.json", "curve_130F_10mm_min.csv",
                        "curve_130F_10mm_min.svg", "curve_100F_100mm_min.png"})
    EXPECT_TRUE(fs::exists(o.output_directory + "/" + f)) << f;
  // A second run keeps the completed conditions.
  const lab::StrengthRun again = lab::run_strength(d, o);
  EXPECT_NE(again.report.find("kept from an earlier run"), std::string::npos);
  EXPECT_EQ(again.results["results"], rows);
}

// Where the bonds break the load falls to half its peak (seed 9.7.1's stop): at 130 F and
// 100 mm/min the peak is at 3.6 % strain and the load is down to half by ~7 % (measured 6.9 %).
// Contacts the specimen gains are mastic films (burgers_softening_law.hpp); as elastic slip
// contacts they jammed the column, the load rising past 5 % strain, and the stop was never met.
TEST(StrengthRun, TheLoadFallsToHalfItsPeakWhereTheBondsBreakSlow) {
  test::TempDir dir("strength_stop");
  const std::string text = test::regex_replaced(test::tiny_deck_text("strength_tiny"),
                                                "max_strain = 0.04[^\n]*", "max_strain = 0.1");
  const lab::StrengthDeck d = lab::load_strength_deck(test::write_deck(dir, text));
  const dem::Simulation specimen = tiny_specimen(dir, d);
  const lab::StrengthResult r = lab::run_strength_condition(specimen, d, {kelvin_130f, 100.0});
  EXPECT_TRUE(r.reached_stop);
  EXPECT_LT(r.curve.strain.back(), 0.1);
  EXPECT_GT(r.bonds_broken, 0);
  const std::vector<double> stress = r.curve.stress();
  EXPECT_LE(stress.back(), 0.5 * r.peak_stress);
  EXPECT_GT(r.curve.strain.back(), r.strain_at_peak);
}

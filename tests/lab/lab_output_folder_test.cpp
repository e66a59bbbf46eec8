// Output-folder state of the lab commands (README, "Where results go"): a run in a folder that
// holds an earlier run's files leaves none of them beside its own when it faults or is stopped
// (they go to previous/), while what the same run may resume (the saved specimen, the conditions
// of the same test and fingerprint) is kept.
#include "host/lab/emod_deck.hpp"
#include "host/lab/specimen_run.hpp"
#include "math/error.hpp"
#include "tests/lab/lab_fixture.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

using namespace mixdem;
namespace fs = std::filesystem;

namespace {

// Files named as an earlier run's outputs, each holding "earlier".
void plant(const std::string& dir, std::initializer_list<const char*> names) {
  fs::create_directories(dir);
  for (const char* n : names)
    std::ofstream(dir + "/" + n) << "earlier";
}

void expect_set_aside(const std::string& dir, std::initializer_list<const char*> names) {
  for (const char* n : names) {
    EXPECT_TRUE(!fs::exists(dir + "/" + n) || test::slurp(dir + "/" + n) != "earlier") << n;
    EXPECT_EQ(test::slurp(dir + "/previous/" + n), "earlier") << n;
  }
}

const std::string emod_deck_text =
    test::regex_replaced(test::tiny_deck_text(), "side_material = \"membrane\"",
                         "side_material = \"membrane\"\ntime_scale = 10");

} // namespace

TEST(LabOutputFolder, AnUnreachedSpecimenLeavesNoEarlierSpecimenBesideIt) {
  test::TempDir dir("lab_folder_specimen");
  const std::string out = dir.file("out");
  plant(out, {"results.json", "checkpoint.h5", "final.h5", "final.xdmf"});
  std::ofstream(out + "/notes.txt") << "the user's";
  // 1 kPa of compaction stress cannot pack the clumps to 7 % air voids (refused after the run).
  const std::string text = test::regex_replaced(test::tiny_deck_text(), "seed = 3",
                                                "seed = 3\nmax_compaction_stress = \"1 kPa\"");
  const lab::SpecimenDeck d = lab::load_any_specimen_deck(test::write_deck(dir, text));
  EXPECT_THROW(lab::run_specimen(d, {out}), InputError);
  expect_set_aside(out, {"results.json", "checkpoint.h5", "final.h5", "final.xdmf"});
  for (const char* f : {"results.json", "checkpoint.h5", "final.h5", "final.xdmf"})
    EXPECT_FALSE(fs::exists(out + "/" + f)) << f;
  EXPECT_EQ(test::slurp(out + "/notes.txt"), "the user's");
}

TEST(LabOutputFolder, EmodKeepsItsOwnConditionsAndSetsAsideAnotherDecksSlow) {
  test::TempDir dir("lab_folder_emod");
  const std::string out = dir.file("out");
  const std::string run = " --output '" + out + "' --temperature 70F --frequency 10Hz --json";
  const test::RunResult first =
      test::run_mixdem("emod '" + test::write_deck(dir, emod_deck_text) + "'" + run);
  ASSERT_EQ(first.status, 0) << first.err;
  const nlohmann::json row = test::parse_json(first.out)["results"][0];
  // Title and output changes are the same test: the condition is kept, not run again.
  const test::RunResult retitled = test::run_mixdem(
      "emod '" +
      test::write_deck(
          dir, test::regex_replaced(emod_deck_text, "title = \"[^\"]*\"", "title = \"renamed\"")) +
      "'" + run);
  ASSERT_EQ(retitled.status, 0) << retitled.err;
  EXPECT_EQ(test::parse_json(retitled.out)["results"][0], row);
  EXPECT_FALSE(fs::exists(out + "/previous"));
  // Another strain amplitude is another test: the earlier rows and histories go to previous/.
  const std::string earlier_csv = test::slurp(out + "/results.csv");
  const test::RunResult other = test::run_mixdem(
      "emod '" +
      test::write_deck(dir, test::regex_replaced(emod_deck_text, "strain_amplitude = 100e-6",
                                                 "strain_amplitude = 80e-6")) +
      "'" + run);
  ASSERT_EQ(other.status, 0) << other.err;
  EXPECT_NE(other.err.find("moved to"), std::string::npos) << other.err;
  const nlohmann::json now = test::parse_json(other.out);
  ASSERT_EQ(now["results"].size(), 1u);
  EXPECT_NE(now["results"][0]["e_star_mpa"], row["e_star_mpa"]); // measured again
  // results.json, results.csv, the history and the hysteresis loop's SVG and PNG.
  EXPECT_EQ(now["earlier_run_files_set_aside"], 5);
  EXPECT_EQ(test::slurp(out + "/previous/results.csv"), earlier_csv);
  EXPECT_TRUE(fs::exists(out + "/previous/history_70F_10Hz.h5"));
  EXPECT_TRUE(fs::exists(out + "/specimen/checkpoint.h5")); // the same specimen, reused
}

TEST(LabOutputFolder, StrengthSetsAsideAnotherTestsTableSlow) {
  test::TempDir dir("lab_folder_strength");
  const std::string out = dir.file("out");
  // An emod run's table in the folder (its rows have no rate_mm_min) and a stale curve.
  plant(out, {"results.csv", "curve_old.csv"});
  std::ofstream(out + "/results.json")
      << R"({"test": "emod", "results": [{"temperature_f": 130.0, "frequency_hz": 10.0}]})";
  const test::RunResult r =
      test::run_mixdem("strength '" + test::write_deck(dir, test::tiny_deck_text("strength_tiny")) +
                       "' --output '" + out + "' --temperature 130F --rate 100 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = test::parse_json(r.out);
  ASSERT_EQ(j["results"].size(), 1u);
  EXPECT_DOUBLE_EQ(j["results"][0]["rate_mm_min"].get<double>(), 100.0);
  EXPECT_EQ(j["earlier_run_files_set_aside"], 3);
  expect_set_aside(out, {"results.csv", "curve_old.csv"});
  EXPECT_NE(test::slurp(out + "/previous/results.json").find("\"emod\""), std::string::npos);
  // The row is this run's: its peak is the largest stress of the curve it wrote, at the strain
  // of that sample (the CSV's 9 significant digits bound the comparison).
  std::istringstream curve(test::slurp(out + "/curve_130F_100mm_min.csv"));
  std::string line;
  std::getline(curve, line);
  double peak = -1e300, strain_at_peak = 0.0;
  while (std::getline(curve, line)) {
    double t, strain, stress;
    ASSERT_EQ(std::sscanf(line.c_str(), "%lf,%lf,%lf", &t, &strain, &stress), 3) << line;
    if (stress > peak) peak = stress, strain_at_peak = strain;
  }
  EXPECT_NEAR(j["results"][0]["peak_stress_kpa"].get<double>(), peak, 1e-8 * std::fabs(peak));
  EXPECT_NEAR(j["results"][0]["strain_at_peak"].get<double>(), strain_at_peak,
              1e-8 * strain_at_peak);
}

TEST(LabOutputFolder, CalibrateRefusesToWriteOverItsParametersFile) {
  test::TempDir dir("lab_folder_calibrate_input");
  const std::string out = dir.file("out");
  fs::create_directories(out);
  const std::string parameters = out + "/calibration.toml";
  std::ofstream(parameters) << "[[emod.temperature]]\ntemperature = \"70 F\"\nlaw = \"burgers\"\n"
                               "maxwell_normal_stiffness = 15108000\n"
                               "maxwell_normal_viscosity = 2253633.99\n"
                               "kelvin_normal_stiffness = 6569226.16\n"
                               "kelvin_normal_viscosity = 571728.2\n"
                               "maxwell_shear_stiffness = 10072000\n"
                               "maxwell_shear_viscosity = 1502422.66\n"
                               "kelvin_shear_stiffness = 4379484.11\n"
                               "kelvin_shear_viscosity = 381152.134\n";
  const std::string before = test::slurp(parameters);
  const std::string deck =
      test::write_deck(dir, test::regex_replaced(emod_deck_text, "\\[emod\\]\n",
                                                 "[emod]\nparameters = \"" + parameters + "\"\n"));
  const test::RunResult r =
      test::run_mixdem("emod calibrate '" + deck + "' --output '" + out + "' --temperature 70F");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("emod.parameters"), std::string::npos) << r.err;
  EXPECT_EQ(test::slurp(parameters), before);
  EXPECT_FALSE(fs::exists(out + "/specimen"));
}

TEST(LabOutputFolder, CalibrateSetsAsideAnEarlierCalibrationSlow) {
  test::TempDir dir("lab_folder_calibrate");
  const std::string out = dir.file("out");
  plant(out, {"calibration.toml", "calibration.json"});
  // One virtual test at the 1 Hz point (Table 9-3 has 25, 1 and 0.1 Hz; 25 Hz fits no Burger's
  // body), time-scaled by 100 so that it takes 1e5 steps: what is checked is the folder.
  const std::string fast =
      test::regex_replaced(emod_deck_text, "time_scale = 10", "time_scale = 100");
  const test::RunResult r =
      test::run_mixdem("emod calibrate '" + test::write_deck(dir, fast) + "' --output '" + out +
                       "' --temperature 70F --max-tests 1");
  ASSERT_EQ(r.status, 0) << r.err;
  // The planted calibration.json is no calibration: none of it is kept, and the user is told.
  EXPECT_NE(r.err.find("cannot read the earlier calibration"), std::string::npos) << r.err;
  expect_set_aside(out, {"calibration.toml", "calibration.json"});
  EXPECT_NE(test::slurp(out + "/calibration.toml").find("[[emod.temperature]]"), std::string::npos);
  // The new calibration reads back as a deck's [emod] parameters, at the calibrated temperature.
  const lab::EmodDeck back = lab::load_emod_deck(test::write_deck(
      dir, test::regex_replaced(emod_deck_text, "\\[emod\\]\n",
                                "[emod]\nparameters = \"" + out + "/calibration.toml\"\n")));
  const lab::MasticAtTemperature& m = lab::mastic_at(back.emod, 294.26111, "--temperature");
  EXPECT_NE(m.burgers.normal.maxwell_stiffness, 15108000.0); // the file's, not the deck's table
  EXPECT_EQ(back.emod.parameters_file, out + "/calibration.toml");
}

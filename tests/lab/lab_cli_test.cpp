// The lab commands as a user runs them: bad input is exit 2 naming the key, with nothing written.
#include "host/lab/emod_deck.hpp"
#include "tests/lab/lab_fixture.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>

using namespace mixdem;
namespace fs = std::filesystem;

using test::expect_refused;

TEST(LabCli, EmodRefusesBadConditionsBeforeAnythingRuns) {
  test::TempDir dir("lab_cli");
  const std::string deck = test::write_deck(dir, test::tiny_deck_text());
  const std::string out = dir.path() + "/out";
  const std::string base = "emod '" + deck + "' --output '" + out + "'";
  expect_refused(base + " --frequency 0Hz", "--frequency", out);
  expect_refused(base + " --frequency -5Hz", "--frequency", out);
  expect_refused(base + " --temperature 55F", "--temperature", out);
  expect_refused(base + " --temperature 70F,130F", "130F", out);
  expect_refused(base + " --temperature 70", "--temperature", out); // a unit is required
}

TEST(LabCli, SpecimenRefusesAMissingLibraryAndAnUnknownKey) {
  test::TempDir dir("lab_cli_specimen");
  const std::string out = dir.path() + "/out";
  const std::string missing = test::write_deck(
      dir, test::regex_replaced(test::tiny_deck_text(), "library = \"[^\"]*\"",
                                "library = \"" + dir.path() + "/none/library.toml\""));
  expect_refused("specimen '" + missing + "' --output '" + out + "'", "library.toml", out);
  const std::string unknown = test::write_deck(
      dir, test::regex_replaced(test::tiny_deck_text(), "seed = 3", "seed = 3\nsead = 4"));
  expect_refused("specimen '" + unknown + "' --output '" + out + "'", "sead", out);
}

TEST(LabCli, EmodStoppedBySignalKeepsItsCompletedConditionsSlow) {
  test::TempDir dir("lab_cli_signal");
  const std::string deck = test::write_deck(
      dir, test::regex_replaced(test::tiny_deck_text(), "side_material = \"membrane\"",
                                "side_material = \"membrane\"\ntime_scale = 10"));
  const std::string out = dir.file("out");
  const std::string emod = "'" + std::string(MIXDEM_BINARY) + "' emod '" + deck + "' --output '" +
                           out + "' --temperature 70F --frequency 10Hz,5Hz";
  // SIGTERM once the first condition is in the results table, while the second one runs.
  const std::string script = emod + " > /dev/null 2>&1 & pid=$!; n=0; while [ ! -e '" + out +
                             "/results.json' ] && [ $n -lt 60000 ]; do sleep 0.02; n=$((n+1)); "
                             "done; kill -TERM $pid; wait $pid; echo $? > '" +
                             dir.file("status") + "'";
  ASSERT_EQ(std::system(script.c_str()), 0);
  ASSERT_TRUE(fs::exists(out + "/results.json")) << "no condition finished before the signal";
  EXPECT_EQ(test::slurp(dir.file("status")), "143\n"); // 128 + SIGTERM: stopped mid-condition
  const nlohmann::json kept = test::parse_json(test::slurp(out + "/results.json"));
  ASSERT_EQ(kept["results"].size(), 1u);
  EXPECT_DOUBLE_EQ(kept["results"][0]["frequency_hz"].get<double>(), 10.0);
  EXPECT_EQ(test::occurrences(test::slurp(out + "/results.csv"), "\n"), 2u); // header + 10 Hz
  EXPECT_TRUE(fs::exists(out + "/specimen/checkpoint.h5"));
  // Started again, it keeps the 10 Hz result and runs the 5 Hz one on the same specimen.
  const test::RunResult again = test::run_mixdem("emod '" + deck + "' --output '" + out +
                                                 "' --temperature 70F --frequency 10Hz,5Hz --json");
  ASSERT_EQ(again.status, 0) << again.err;
  const nlohmann::json all = test::parse_json(again.out);
  ASSERT_EQ(all["results"].size(), 2u);
  EXPECT_EQ(all["results"][0], kept["results"][0]);
  EXPECT_DOUBLE_EQ(all["results"][1]["frequency_hz"].get<double>(), 5.0);
}

TEST(LabCli, EmodRefusesASavedSpecimenOfAnotherDeckSlow) {
  test::TempDir dir("lab_cli_reuse");
  const std::string text = test::tiny_deck_text();
  const std::string out = dir.file("out");
  ASSERT_EQ(test::run_mixdem("specimen '" + test::write_deck(dir, text) + "' --output '" + out +
                             "/specimen'")
                .status,
            0);
  const std::string reseeded =
      test::write_deck(dir, test::regex_replaced(text, "seed = 3", "seed = 4"));
  const test::RunResult r =
      test::run_mixdem("emod '" + reseeded + "' --output '" + out + "' --frequency 10Hz");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("output.directory"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("not made from this deck"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(out + "/results.json"));
}

// One temperature at a time: a second run keeps the first one's temperature (same data, same
// calibration frequency) in calibration.json and calibration.toml, in temperature order.
TEST(LabCli, EmodCalibrateKeepsTheTemperaturesOfAnEarlierRunSlow) {
  test::TempDir dir("lab_cli_calibrate_resume");
  const std::string deck = test::write_deck(dir, test::tiny_deck_text());
  const std::string out = dir.file("out");
  const auto calibrate = [&](const std::string& t) {
    return test::run_mixdem("emod calibrate '" + deck + "' --output '" + out + "' --temperature " +
                            t + " --max-tests 1 --quiet --json");
  };
  const test::RunResult first = calibrate("70F");
  ASSERT_EQ(first.status, 0) << first.err;
  const test::RunResult second = calibrate("40F");
  ASSERT_EQ(second.status, 0) << second.err;
  const nlohmann::json a = test::parse_json(first.out), b = test::parse_json(second.out);
  ASSERT_EQ(b["temperatures"].size(), 2u);
  EXPECT_NEAR(b["temperatures"][0]["temperature_f"].get<double>(), 40.0, 1e-9);
  EXPECT_EQ(b["temperatures"][1], a["temperatures"][0]); // 70 F kept as the first run wrote it
  // Both tables read back through [emod] parameters.
  test::TempDir other_dir("lab_cli_calibrate_resume_read");
  const std::string again = test::write_deck(
      other_dir, test::regex_replaced(test::tiny_deck_text(), "side_material = \"membrane\"",
                                      "side_material = \"membrane\"\nparameters = \"" + out +
                                          "/calibration.toml\""));
  const lab::EmodDeck read = lab::load_emod_deck(again);
  EXPECT_EQ(read.emod.temperatures.size(), 2u);
  // Against other measurements nothing is kept.
  const std::string data = dir.file("table.csv");
  fs::copy_file(std::string(MIXDEM_SOURCE_DIR) + "/inputs/mastercurve/table_9_3_estar.csv", data);
  const test::RunResult other =
      test::run_mixdem("emod calibrate '" + deck + "' --output '" + out +
                       "' --temperature 40F --max-tests 1 --quiet --data '" + data + "' --json");
  ASSERT_EQ(other.status, 0) << other.err;
  EXPECT_EQ(test::parse_json(other.out)["temperatures"].size(), 1u);
}

// The lab commands as a user runs them: bad input is exit 2 naming the key, with nothing written.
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

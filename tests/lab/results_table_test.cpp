// The lab tests' results table in a folder holding an earlier run: the rows of the same test and
// fingerprint are kept (a resume), any other earlier run's outputs go to previous/ first.
#include "host/lab/results_table.hpp"

#include "tests/support/run_mixdem.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace mixdem;
namespace fs = std::filesystem;

namespace {

bool is_emod_like(const std::string& f) {
  return f == "results.json" || f == "results.csv" || f.rfind("history_", 0) == 0;
}
const lab::LabTest emod{"emod", is_emod_like};

std::string no_csv(const nlohmann::json&) {
  return "header\n";
}

lab::SpecimenDeck deck() {
  lab::SpecimenDeck d;
  d.file = "deck.toml";
  d.text = "title = \"t\"\n";
  return d;
}

// An earlier run's results.json of `test` and `fingerprint` with one 70 F, 10 Hz row, its CSV
// and one history file.
void earlier_run(const test::TempDir& dir, const std::string& test, const std::string& fp) {
  nlohmann::json j;
  j["test"] = test;
  j["test_fingerprint"] = fp;
  j["results"] = {{{"temperature_f", 70.0}, {"frequency_hz", 10.0}}};
  dir.write("results.json", j.dump());
  dir.write("results.csv", "earlier\n");
  dir.write("history_70F_10Hz.h5", "earlier");
  dir.write("notes.txt", "the user's");
}

} // namespace

TEST(ResultsTable, KeepsTheRowsOfTheSameTestAndFingerprint) {
  test::TempDir dir("results_table_same");
  earlier_run(dir, "emod", "A");
  const lab::ResultsTable t(dir.path(), deck(), "specimen/checkpoint.h5", no_csv, emod, "A");
  EXPECT_TRUE(t.has(70.0, "frequency_hz", 10.0));
  EXPECT_FALSE(t.has(70.0, "frequency_hz", 5.0));
  EXPECT_EQ(t.json()["earlier_run_files_set_aside"], 0);
  EXPECT_FALSE(fs::exists(dir.file("previous")));
  EXPECT_EQ(test::slurp(dir.file("history_70F_10Hz.h5")), "earlier"); // its own, resumed
}

TEST(ResultsTable, SetsAsideAnotherRunsOutputsBeforeWriting) {
  // Another fingerprint (a changed test key), another test in the folder, an unreadable table.
  for (const auto& [test, fp, text] :
       {std::tuple<std::string, std::string, std::string>{"emod", "B", ""},
        {"strength", "A", ""},
        {"emod", "A", "{ not json"}}) {
    test::TempDir dir("results_table_other");
    earlier_run(dir, test, fp);
    if (!text.empty()) dir.write("results.json", text);
    lab::ResultsTable t(dir.path(), deck(), "specimen/checkpoint.h5", no_csv, emod, "A");
    EXPECT_FALSE(t.has(70.0, "frequency_hz", 10.0)) << test << fp;
    EXPECT_EQ(t.json()["earlier_run_files_set_aside"], 3) << test << fp;
    for (const char* f : {"results.json", "results.csv", "history_70F_10Hz.h5"}) {
      EXPECT_FALSE(fs::exists(dir.file(f))) << f;
      EXPECT_TRUE(fs::exists(dir.file(std::string("previous/") + f))) << f;
    }
    EXPECT_EQ(test::slurp(dir.file("notes.txt")), "the user's"); // not an output of the test
    t.write();
    const nlohmann::json back = nlohmann::json::parse(test::slurp(dir.file("results.json")));
    EXPECT_EQ(back["test"], "emod");
    EXPECT_EQ(back["test_fingerprint"], "A");
    EXPECT_TRUE(back["results"].empty());
  }
}

TEST(ResultsTable, AnEmptyFolderIsAFreshRun) {
  test::TempDir dir("results_table_empty");
  const lab::ResultsTable t(dir.path(), deck(), "c.h5", no_csv, emod, "A");
  EXPECT_TRUE(t.json()["results"].empty());
  EXPECT_EQ(t.json()["earlier_run_files_set_aside"], 0);
  EXPECT_FALSE(fs::exists(dir.file("previous")));
}

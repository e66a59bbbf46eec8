// `mixdem sweep` on the shipped design sweep: the gathered table against the library, a failing
// case recorded, a restart that skips completed cases.
#include "host/io/hdf5_file.hpp"
#include "mixdesign/fv_table.hpp"
#include "mixdesign/gradation.hpp"
#include "mixdesign/power_line.hpp"
#include "mixdesign/vma_predictor.hpp"
#include "tests/sweep/sweep_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace mixdem;
using namespace mixdem::test;

namespace {
// The final blend of inputs/design/appendix_c.toml (Table C-5 combined column).
const std::vector<double> sieves{19, 12.5, 9.5, 4.75, 2.36, 1.18, 0.6, 0.3, 0.15, 0.075};
const std::vector<double> final_passing{100, 96, 81, 53, 31, 20, 14, 11, 8, 6.3};

double vma_of(double d475, double d236) {
  std::vector<mix::SievePassing> pts;
  for (std::size_t i = 0; i < sieves.size(); ++i)
    pts.push_back({sieves[i], i == 3 ? d475 : i == 4 ? d236 : final_passing[i]});
  const mix::Gradation g(pts);
  const mix::PdcClassification c = mix::classify_by_pdc(g, 12.5);
  return mix::predict_vma_percent(g, mix::builtin_fv_table_for(c.type));
}
} // namespace

TEST(SweepCli, DesignGradationSweepGathersTheFiguresOfEachCase) {
  TempDir dir("sweep_design");
  const std::string deck = dir.write("sweep.toml", example_sweep("design_gradation.toml"));
  const RunResult r =
      run_mixdem("sweep '" + deck + "' --output '" + dir.file("out") + "' --jobs 2");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("sweep: 12/12 done, 0 failed, 0 running"), std::string::npos) << r.err;
  const auto rows = read_results(dir.file("out/results.csv"));
  ASSERT_EQ(rows.size(), 12u);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const auto& row = rows[i];
    EXPECT_EQ(row.at("case"), std::to_string(i));
    EXPECT_EQ(row.at("status"), "ok") << row.at("message");
    // Axes: 4.75 mm 53 + {-10, 0, 10}, 2.36 mm 31 + {-5, 5}, air voids {3.5, 4}; last fastest.
    const double d475 = 53 + 10.0 * static_cast<double>(static_cast<int>(i / 4) - 1);
    const double d236 = 31 + ((i / 2) % 2 == 0 ? -5.0 : 5.0);
    EXPECT_EQ(std::stod(row.at("passing_4.75")), d475);
    EXPECT_EQ(std::stod(row.at("passing_2.36")), d236);
    EXPECT_EQ(std::stod(row.at("volumetrics.air_voids")), i % 2 == 0 ? 3.5 : 4.0);
    // VMA of the case's gradation by eq. (5.12) through the library, to the last bit the JSON
    // and CSV round trips keep (both print shortest round-trip decimals).
    EXPECT_EQ(std::stod(row.at("vma_percent")), vma_of(d475, d236)) << i;
    EXPECT_GT(std::stod(row.at("e_star_mpa_21c_10hz")), 0.0);
  }
  // The HDF5 table holds the same doubles as the CSV, and the sweep deck as provenance.
  const io::H5Reader h5(dir.file("out/results.h5"));
  const std::vector<double> vma = h5.read_double("metrics/vma_percent");
  ASSERT_EQ(vma.size(), 12u);
  for (std::size_t i = 0; i < vma.size(); ++i)
    EXPECT_EQ(vma[i], std::stod(rows[i].at("vma_percent")));
  EXPECT_EQ(h5.read_int("status"), std::vector<std::int64_t>(12, 0));
  EXPECT_EQ(h5.attribute_string("/", "input_deck"), slurp(deck));
  EXPECT_TRUE(std::filesystem::exists(dir.file("out/cases/case-0011/deck.toml")));
}

TEST(SweepCli, FailingCaseIsRecordedAndARestartRunsOnlyWhatIsMissing) {
  TempDir dir("sweep_fail");
  // Air voids of 30 % exceed every case's VMA: `mixdem design` refuses those decks (exit 2).
  std::string text = example_sweep("design_gradation.toml");
  text.replace(text.find("values = [3.5, 4.0]"), 19, "values = [4.0, 30.0]");
  const std::string deck = dir.write("sweep.toml", text);
  const std::string args = "sweep '" + deck + "' --output '" + dir.file("out") + "' --json";
  const RunResult first = run_mixdem(args);
  ASSERT_EQ(first.status, 0) << first.err;
  EXPECT_NE(first.out.find("\"failed\": 6"), std::string::npos) << first.out;
  EXPECT_NE(first.err.find("mixdem: warning: sweep: 6 of 12 cases failed"), std::string::npos)
      << first.err;
  const auto rows = read_results(dir.file("out/results.csv"));
  ASSERT_EQ(rows.size(), 12u);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    const bool fails = i % 2 == 1;
    EXPECT_EQ(rows[i].at("status"), fails ? "failed" : "ok");
    EXPECT_EQ(rows[i].at("exit_status"), fails ? "2" : "0");
    if (fails) {
      EXPECT_NE(rows[i].at("message").find("volumetrics.air_voids"), std::string::npos);
      EXPECT_EQ(rows[i].at("vma_percent"), "");
    }
  }
  // Lose one completed case and the table: the restart runs that case alone.
  std::filesystem::remove(dir.file("out/cases/case-0004/result.json"));
  std::filesystem::remove(dir.file("out/results.csv"));
  const RunResult second = run_mixdem(args);
  ASSERT_EQ(second.status, 0) << second.err;
  EXPECT_NE(second.out.find("\"run\": 1"), std::string::npos) << second.out;
  EXPECT_NE(second.out.find("\"skipped\": 11"), std::string::npos) << second.out;
  const auto again = read_results(dir.file("out/results.csv"));
  ASSERT_EQ(again.size(), 12u);
  for (std::size_t i = 0; i < rows.size(); ++i)
    for (const char* col : {"vma_percent", "pb_percent", "status", "message"})
      EXPECT_EQ(again[i].at(col), rows[i].at(col)) << i << " " << col;
  // --retry-failed runs the six failed cases again (and they fail again).
  const RunResult third = run_mixdem(args + " --retry-failed");
  EXPECT_NE(third.out.find("\"run\": 6"), std::string::npos) << third.out;
}

// No case gives results: the sweep fails as its cases did, the same with and without --json.
TEST(SweepCli, ASweepWhoseEveryCaseFailsIsNotASuccess) {
  TempDir dir("sweep_all_fail");
  std::string text = example_sweep("design_gradation.toml");
  text.replace(text.find("values = [3.5, 4.0]"), 19, "values = [30.0, 35.0]");
  const std::string deck = dir.write("sweep.toml", text);
  for (const std::string json : {"", " --json"}) {
    const RunResult r = run_mixdem("sweep '" + deck + "' --output '" + dir.file("out") +
                                   "' --quiet --retry-failed" + json);
    EXPECT_EQ(r.status, 2) << json << r.err; // every case refused its deck (exit 2)
    EXPECT_NE(r.err.find("12 of 12 cases failed"), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("volumetrics.air_voids"), std::string::npos) << r.err;
    EXPECT_EQ(read_results(dir.file("out/results.csv")).size(), 12u); // the table is written
  }
}

TEST(SweepCli, ChangedAxisValuesRerunTheirCases) {
  TempDir dir("sweep_changed");
  const std::string deck = dir.write("sweep.toml", example_sweep("design_gradation.toml"));
  const std::string args = "sweep '" + deck + "' --output '" + dir.file("out") + "' --json --quiet";
  ASSERT_EQ(run_mixdem(args).status, 0);
  std::string text = example_sweep("design_gradation.toml");
  text.replace(text.find("values = [3.5, 4.0]"), 19, "values = [3.5, 4.5]");
  dir.write("sweep.toml", text);
  const RunResult r = run_mixdem(args);
  EXPECT_NE(r.out.find("\"run\": 6"), std::string::npos) << r.out; // the 4.5 % cases only
}

TEST(SweepCli, InterruptStopsCleanlyAndTheRestartFinishes) {
  TempDir dir("sweep_interrupt");
  // 24 cases, one at a time: the sweep is still running when its first case has been recorded.
  const std::string deck = dir.write(
      "sweep.toml", example_sweep("design_gradation.toml",
                                  "\n[[axis]]\nkey = \"volumetrics.gb\"\nvalues = [1.01, 1.03]\n"));
  const std::string out = dir.file("out");
  const std::string sweep = "'" + std::string(MIXDEM_BINARY) + "' sweep '" + deck + "' --output '" +
                            out + "' --quiet --json";
  // SIGINT to the sweep alone (Ctrl-C would also reach its running case) once case 0 is recorded.
  const std::string script =
      sweep + " > '" + dir.file("first.json") + "' & pid=$!; " + "n=0; while [ ! -e '" + out +
      "/cases/case-0000/result.json' ] && " +
      "[ $n -lt 3000 ]; do sleep 0.02; n=$((n+1)); done; kill -INT $pid; wait $pid; echo $? > '" +
      dir.file("status") + "'";
  ASSERT_EQ(std::system(script.c_str()), 0);
  EXPECT_EQ(slurp(dir.file("status")), "130\n");
  const std::string first = slurp(dir.file("first.json"));
  EXPECT_NE(first.find("\"interrupted\": true"), std::string::npos) << first;
  const auto partial = read_results(dir.file("out/results.csv"));
  ASSERT_GE(partial.size(), 1u);
  ASSERT_LT(partial.size(), 24u);
  for (const auto& row : partial)
    EXPECT_EQ(row.at("status"), "ok"); // the stopped case is not recorded as failed
  const RunResult second = run_mixdem("sweep '" + deck + "' --output '" + out + "' --quiet --json");
  ASSERT_EQ(second.status, 0) << second.err;
  EXPECT_NE(second.out.find("\"skipped\": " + std::to_string(partial.size())), std::string::npos)
      << second.out;
  EXPECT_EQ(read_results(dir.file("out/results.csv")).size(), 24u);
}

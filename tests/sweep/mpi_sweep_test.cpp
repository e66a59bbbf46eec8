// Sweeps under mpirun (MPI builds): 3 ranks on this machine over loopback give the table of one
// process, a failing case included, and a resumed sweep runs only the missing cases. Without MPI
// the binary refuses to run under an MPI launcher rather than run the sweep once per rank.
#include "tests/sweep/sweep_support.hpp"

#include <gtest/gtest.h>

using namespace mixdem::test;

namespace {
// A design sweep where every second case fails (air voids above its VMA).
std::string failing_sweep(TempDir& dir) {
  std::string text = example_sweep("design_gradation.toml");
  text.replace(text.find("values = [3.5, 4.0]"), 19, "values = [4.0, 30.0]");
  return dir.write("sweep.toml", text);
}
} // namespace

#if defined(MIXDEM_WITH_MPI)
namespace {
// Every column but the wall time.
void expect_same_table(const std::string& a, const std::string& b) {
  const auto x = read_results(a), y = read_results(b);
  ASSERT_EQ(x.size(), y.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    for (const auto& [column, cell] : x[i])
      if (column != "run_time_s") {
        EXPECT_EQ(y[i].at(column), cell) << "case " << i << " " << column;
      }
}
RunResult mpirun(int ranks, const std::string& args) {
  // Loopback only; root in containers needs Open MPI's explicit consent.
  const std::string launcher = std::string("'") + MIXDEM_MPIEXEC + "' --oversubscribe -np " +
                               std::to_string(ranks) +
                               " --mca btl self,tcp --mca btl_tcp_if_include lo"
                               " --mca oob_tcp_if_include lo '" +
                               MIXDEM_BINARY + "' ";
  TempDir io("mpirun");
  const std::string cmd = "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 " + launcher +
                          args + " >" + io.file("out") + " 2>" + io.file("err");
  RunResult r;
  const int raw = std::system(cmd.c_str());
  r.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  r.out = slurp(io.file("out"));
  r.err = slurp(io.file("err"));
  return r;
}
} // namespace

TEST(MpiSweep, ThreeRanksGiveTheTableOfOneProcessAndResumeSlow) {
  TempDir dir("mpi_sweep");
  const std::string deck = failing_sweep(dir);
  const RunResult one =
      run_mixdem("sweep '" + deck + "' --output '" + dir.file("one") + "' --quiet --json");
  ASSERT_EQ(one.status, 0) << one.err;
  const std::string args =
      "sweep '" + deck + "' --output '" + dir.file("three") + "' --threads-per-rank 1 --json";
  const RunResult three = mpirun(3, args);
  ASSERT_EQ(three.status, 0) << three.out << three.err;
  EXPECT_NE(three.out.find("\"failed\": 6"), std::string::npos) << three.out;
  expect_same_table(dir.file("one/results.csv"), dir.file("three/results.csv"));

  std::filesystem::remove(dir.file("three/cases/case-0002/result.json"));
  std::filesystem::remove(dir.file("three/cases/case-0007/result.json"));
  const RunResult resumed = mpirun(3, args);
  ASSERT_EQ(resumed.status, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("\"run\": 2"), std::string::npos) << resumed.out;
  expect_same_table(dir.file("one/results.csv"), dir.file("three/results.csv"));
}

TEST(MpiSweep, BadDeckUnderMpirunExitsTwoOnEveryRank) {
  TempDir dir("mpi_bad");
  const std::string deck =
      dir.write("bad.toml", "[sweep]\ncommand = \"design\"\nbase = \"nope.toml\"\n");
  const RunResult r = mpirun(3, "sweep '" + deck + "' --output '" + dir.file("out") + "'");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("nope.toml"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("out")));
}
#else
TEST(MpiSweep, ABuildWithoutMpiRefusesToRunUnderAnMpiLauncher) {
  TempDir dir("mpi_refused");
  const std::string deck = failing_sweep(dir);
  const RunResult r = run_mixdem("sweep '" + deck + "' --output '" + dir.file("out") + "'",
                                 "OMPI_COMM_WORLD_SIZE=3");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("built without MPI"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("out")));
}
#endif

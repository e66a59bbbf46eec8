// The shipped angularity sweep (DEM builds): one small clump bed per AI group (the choice axis
// clumps.group), porosity per case, and the response plots against the beds' clump AI.
#include "host/shape/library.hpp"
#include "tests/sweep/sweep_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>

#if defined(MIXDEM_WITH_DEM)
using namespace mixdem::test;

TEST(AngularitySweep, EachGroupPacksItsOwnClumpsAndPlotsAgainstAiSlow) {
  TempDir dir("sweep_angularity");
  const std::string deck = dir.write("sweep.toml", example_sweep("angularity_small.toml"));
  const RunResult r = run_mixdem("sweep '" + deck + "' --output '" + dir.file("out") +
                                 "' --jobs 2 --threads-per-rank 1 --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = read_results(dir.file("out/results.csv"));
  ASSERT_EQ(rows.size(), mixdem::shape::ai_groups.size());
  const auto library =
      mixdem::shape::read_library(std::string(MIXDEM_SOURCE_DIR) + "/inputs/clumps/library.toml");
  for (std::size_t g = 0; g < rows.size(); ++g) {
    const auto& row = rows[g];
    ASSERT_EQ(row.at("status"), "ok") << row.at("message");
    EXPECT_EQ(row.at("clumps.group"), mixdem::shape::ai_groups[g].name);
    // Every clump from the case's group: the bed's mean clump AI lies within the AI of that
    // group's templates (from the library, independently of the run).
    double lo = 1e9, hi = 0.0;
    for (const auto& t : library)
      if (t.group == static_cast<int>(g)) {
        lo = std::min(lo, t.clump.angularity_index);
        hi = std::max(hi, t.clump.angularity_index);
      }
    const double ai = std::stod(row.at("clump_angularity_index"));
    EXPECT_GE(ai, lo - 1e-9);
    EXPECT_LE(ai, hi + 1e-9);
    // A loose bed of clumps still settling: porosities of a loose granular bed.
    for (const char* n : {"core_porosity", "sphere_porosity", "bulk_porosity"}) {
      EXPECT_GT(std::stod(row.at(n)), 0.2) << n;
      EXPECT_LT(std::stod(row.at(n)), 0.9) << n;
    }
    EXPECT_GT(std::stod(row.at("body_coordination_number")), 0.0);
  }
  for (const char* plot : {"core_porosity_vs_clump_angularity_index.svg",
                           "sphere_porosity_vs_clump_angularity_index.svg"})
    EXPECT_TRUE(std::filesystem::exists(dir.file("out/plots/") + plot)) << plot;
}
#endif

// `mixdem pack` in a folder that holds an earlier run's files: the earlier run is set aside in
// previous/ before anything is written, so a run that faults leaves nothing that passes for its
// results; a restart in the folder keeps the checkpoint and snapshots it continues.
#if defined(MIXDEM_WITH_DEM)
#include "tests/support/run_mixdem.hpp"

#include "tests/support/text_edit.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <filesystem>

namespace fs = std::filesystem;
using mixdem::test::parse_json;
using mixdem::test::regex_replaced;
using mixdem::test::slurp;
using mixdem::test::TempDir;

namespace {

mixdem::test::RunResult pack(const std::string& deck, const std::string& extra) {
  return mixdem::test::run_mixdem("pack " + deck + " --quiet " + extra,
                                  "OMP_PROC_BIND=false OMP_NUM_THREADS=1");
}

// packing_tiny.toml for 400 cycles with a snapshot and a checkpoint every 200.
std::string short_deck() {
  std::string d = slurp(std::string(MIXDEM_SOURCE_DIR) + "/inputs/dem/packing_tiny.toml");
  for (const auto& [from, to] :
       {std::pair{"max_cycles = 200000", "max_cycles = 400"},
        std::pair{"snapshot_interval = 0", "snapshot_interval = 200"},
        std::pair{"checkpoint_interval = 0", "checkpoint_interval = 200"}}) {
    const std::string next = regex_replaced(d, from, to);
    EXPECT_NE(next, d) << from;
    d = next;
  }
  return d;
}

} // namespace

TEST(PackOutputFolder, AFaultingRunLeavesNoStaleResultsOfTheEarlierOne) {
  TempDir dir("pack_folder_fault");
  const std::string out = dir.file("out");
  ASSERT_EQ(pack(dir.write("a.toml", short_deck()), "--output " + out).status, 0);
  for (const char* f : {"results.json", "particles.csv", "final.h5", "checkpoint.h5",
                        "snapshot_000000200.h5", "snapshots.xdmf"})
    ASSERT_TRUE(fs::exists(out + "/" + f)) << f;
  // Two balls overlapping by most of a radius: ball 2 leaves the domain within a few dozen
  // cycles, before any checkpoint.
  dir.write("overlap.csv", "x,y,z,d\n0.03,0.03,0.02,0.012\n0.0302,0.03,0.021,0.012\n");
  std::string bad =
      regex_replaced(short_deck(), "sieves = [^]*?seed = 7\n", "file = \"overlap.csv\"\n");
  bad = regex_replaced(bad, "unbalanced_ratio = \"0.01 %\"\n", "");
  const auto r = pack(dir.write("f.toml", bad), "--output " + out);
  ASSERT_EQ(r.status, 3) << r.err;
  EXPECT_NE(r.err.find("no checkpoint was written"), std::string::npos) << r.err;
  for (const char* f : {"results.json", "particles.csv", "final.h5", "final.xdmf", "checkpoint.h5",
                        "snapshot_000000200.h5", "snapshots.xdmf"}) {
    EXPECT_FALSE(fs::exists(out + "/" + f)) << f;
    EXPECT_TRUE(fs::exists(out + "/previous/" + f)) << f;
  }
  EXPECT_EQ(parse_json(slurp(out + "/previous/results.json"))["cycles"], 400);
}

TEST(PackOutputFolder, ARestartInTheFolderKeepsItsCheckpointAndSeries) {
  TempDir dir("pack_folder_restart");
  const std::string out = dir.file("out");
  const std::string deck = dir.write("a.toml", short_deck());
  ASSERT_EQ(pack(deck, "--output " + out).status, 0);
  const std::string longer =
      dir.write("b.toml", regex_replaced(slurp(deck), "max_cycles = 400", "max_cycles = 600"));
  const auto r = pack(longer, "--output " + out + " --restart " + out + "/checkpoint.h5 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = parse_json(r.out);
  EXPECT_EQ(j["restarted_from_cycle"], 400);
  EXPECT_EQ(j["cycles"], 600);
  // results.json, particles.csv, final.h5 and final.xdmf of the first leg went to previous/.
  EXPECT_EQ(j["earlier_run_files_set_aside"], 4);
  EXPECT_EQ(parse_json(slurp(out + "/previous/results.json"))["cycles"], 400);
  EXPECT_TRUE(fs::exists(out + "/snapshot_000000200.h5"));
  EXPECT_TRUE(fs::exists(out + "/snapshot_000000600.h5"));
  EXPECT_FALSE(fs::exists(out + "/previous/checkpoint.h5"));
  // A fresh run of the first deck again: the whole earlier run is set aside, its own is whole.
  const auto again = pack(deck, "--output " + out + " --json");
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_FALSE(fs::exists(out + "/snapshot_000000600.h5"));
  EXPECT_TRUE(fs::exists(out + "/previous/snapshot_000000600.h5"));
  EXPECT_EQ(parse_json(slurp(out + "/results.json"))["cycles"], 400);
}
#endif

// The earlier run's outputs set aside in previous/ (host/io/earlier_run.hpp).
#include "host/io/earlier_run.hpp"
#include "math/error.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <fstream>
#include <string>

namespace fs = std::filesystem;
using mixdem::io::set_aside_earlier_run;

namespace {

struct Folder {
  fs::path dir = fs::temp_directory_path() / ("mixdem_earlier_run_" + std::to_string(::getpid()));
  Folder() {
    fs::remove_all(dir);
    fs::create_directories(dir);
  }
  ~Folder() { fs::remove_all(dir); }
  void write(const fs::path& name, const std::string& text) const {
    fs::create_directories((dir / name).parent_path());
    std::ofstream(dir / name) << text;
  }
  std::string read(const fs::path& name) const {
    std::ifstream in(dir / name);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
};

bool is_result(const std::string& name) {
  return name == "results.json" || name == "checkpoint.h5";
}

} // namespace

TEST(EarlierRun, NothingToSetAsideTouchesNothing) {
  Folder f;
  f.write("deck.toml", "d");
  EXPECT_EQ(set_aside_earlier_run(f.dir, is_result, {}, "k"), 0u);
  EXPECT_FALSE(fs::exists(f.dir / "previous"));
  EXPECT_EQ(f.read("deck.toml"), "d");
}

TEST(EarlierRun, MovesOnlyOutputsAndReplacesTheOlderGeneration) {
  Folder f;
  f.write("results.json", "new");
  f.write("deck.toml", "d");
  f.write("previous/results.json", "old");
  f.write("previous/checkpoint.h5", "old");
  f.write("previous/notes.txt", "mine");
  EXPECT_EQ(set_aside_earlier_run(f.dir, is_result, {}, "k"), 1u);
  EXPECT_FALSE(fs::exists(f.dir / "results.json"));
  EXPECT_EQ(f.read("deck.toml"), "d");
  EXPECT_EQ(f.read("previous/results.json"), "new");
  // The older generation's outputs go (the checkpoint too: it belonged to the older run), a
  // file of the user's stays.
  EXPECT_FALSE(fs::exists(f.dir / "previous/checkpoint.h5"));
  EXPECT_EQ(f.read("previous/notes.txt"), "mine");
}

TEST(EarlierRun, TheFileThisRunReadsStays) {
  Folder f;
  f.write("results.json", "r");
  f.write("checkpoint.h5", "c");
  EXPECT_EQ(set_aside_earlier_run(f.dir, is_result, f.dir / "checkpoint.h5", "k"), 1u);
  EXPECT_EQ(f.read("checkpoint.h5"), "c");
  EXPECT_EQ(f.read("previous/results.json"), "r");
}

TEST(EarlierRun, ACheckpointReadFromPreviousIsRefusedBeforeAnythingMoves) {
  Folder f;
  f.write("results.json", "r");
  f.write("previous/checkpoint.h5", "c");
  try {
    set_aside_earlier_run(f.dir, is_result, f.dir / "previous/checkpoint.h5", "--restart");
    FAIL();
  } catch (const mixdem::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--restart"), std::string::npos) << e.what();
  }
  EXPECT_EQ(f.read("results.json"), "r");
  EXPECT_EQ(f.read("previous/checkpoint.h5"), "c");
}

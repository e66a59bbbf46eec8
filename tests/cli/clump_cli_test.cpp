// `mixdem clump make` and `mixdem clump library` run as a user runs them: the real binary,
// files in a temporary folder, JSON on stdout, one-line errors with exit status 2.
#include "host/shape/library.hpp"
#include "host/shape/synthetic.hpp"
#include "host/shape/template_file.hpp"

#include "tests/support/text_edit.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <utility>
#include <vector>

namespace fs = std::filesystem;
using namespace mixdem::shape;
using mixdem::test::parse_json;

namespace {

struct CliRun {
  int status;
  std::string out, err;
};

std::string slurp(const std::string& f) {
  std::ifstream in(f);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

CliRun run_mixdem(const std::string& args) {
  // Per test and process: ctest runs the tests of this program in parallel processes.
  const std::string stem = ::testing::TempDir() + "clump_cli_" +
                           ::testing::UnitTest::GetInstance()->current_test_info()->name() + "_" +
                           std::to_string(getpid());
  const std::string out = stem + ".out", err = stem + ".err";
  const int raw =
      std::system((std::string(MIXDEM_BINARY) + " " + args + " >" + out + " 2>" + err).c_str());
  return {WIFEXITED(raw) ? WEXITSTATUS(raw) : -1, slurp(out), slurp(err)};
}

// Views of one synthetic particle written as PGM (front, side, top).
std::string write_views(const std::string& dir) {
  fs::create_directories(dir);
  std::mt19937_64 rng(7);
  SyntheticSpec spec;
  spec.parts = 2;
  const ThreeViews v = render_views(random_particle(spec, rng), 80, "p");
  write_silhouette(v.front, dir + "/front.pgm");
  write_silhouette(v.side, dir + "/side.pgm");
  write_silhouette(v.top, dir + "/top.pgm");
  return dir + "/front.pgm " + dir + "/side.pgm " + dir + "/top.pgm";
}

} // namespace

TEST(ClumpCli, MakeWritesTemplateAndJsonContract) {
  const std::string dir = ::testing::TempDir() + "clump_make";
  const std::string views = write_views(dir);
  const std::string out = dir + "/x.toml";
  const CliRun r = run_mixdem("clump make --views " + views + " --spheres 14 --size 9.5mm -o " +
                              out + " --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = parse_json(r.out);
  ASSERT_TRUE(j.at("angularity_index").is_number());
  ASSERT_TRUE(j.at("volume_error").is_number());
  ASSERT_TRUE(j.at("spheres").is_number_integer());
  EXPECT_EQ(j.at("spheres").get<int>(), 14);
  EXPECT_GT(j.at("volume_error").get<double>(), 0.0);
  EXPECT_LT(j.at("volume_error").get<double>(), 0.5);
  EXPECT_GT(j.at("particle_angularity_index").get<double>(), 0.0);
  // The symmetric error counts the uncovered hull (inscribed pebbles stick out nowhere), so it
  // is at least the one-sided one less the lattice-versus-exact volume difference (1 %).
  EXPECT_GT(j.at("symmetric_volume_error").get<double>(),
            j.at("volume_error").get<double>() - 0.01);
  EXPECT_LT(j.at("symmetric_volume_error").get<double>(), 0.5);
  for (const char* view : {"front", "side", "top"}) {
    EXPECT_GT(j.at("view_iou").at(view).get<double>(), 0.8) << view;
    EXPECT_LE(j.at("view_iou").at(view).get<double>(), 1.0) << view;
  }
  EXPECT_TRUE(j.at("angularity_target_reached").is_boolean());
  EXPECT_TRUE(j.at("angularity_refined").is_boolean());
  EXPECT_GE(j.at("silhouette_weight").get<double>(), 0.0);
  const TemplateFile t = read_template(out);
  EXPECT_EQ(t.clump.pebbles.size(), 14u);
  EXPECT_NEAR(t.volume, j.at("volume_m3").get<double>(), 1e-6 * t.volume);
  EXPECT_NEAR(t.sieve_size, 0.0095, 1e-12);
  EXPECT_NEAR(t.angularity_index, j.at("angularity_index").get<double>(), 0.05);
  // Pebbles are metres in the principal frame: a 9.5 mm particle has pebbles of a few mm.
  for (const Pebble& p : t.clump.pebbles) {
    EXPECT_GT(p.radius, 1e-4);
    EXPECT_LT(p.radius, 9.5e-3);
  }
  // The text report names the same numbers.
  const CliRun text = run_mixdem("clump make --views " + views + " --size 9.5mm -o " + out);
  ASSERT_EQ(text.status, 0) << text.err;
  EXPECT_NE(text.out.find("volume error"), std::string::npos) << text.out;
}

// An AI target the pebble budget cannot reach: the template is written and a warning gives the
// best AI reached; a tolerance outside (0, 1) is the input's fault.
TEST(ClumpCli, UnreachableAiWarnsAndBadToleranceExitsTwo) {
  const std::string dir = ::testing::TempDir() + "clump_ai";
  const std::string views = write_views(dir);
  const CliRun r =
      run_mixdem("clump make --views " + views + " --spheres 1 --size 9.5mm -o " + dir + "/a.toml");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("is not within 15 % of the particle's AI"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(dir + "/a.toml"));
  const CliRun bad = run_mixdem("clump make --views " + views +
                                " --ai-tolerance 1.5 --size 9.5mm -o " + dir + "/b.toml");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--ai-tolerance"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir + "/b.toml"));
}

TEST(ClumpCli, BadInputExitsTwoNamingTheFile) {
  const std::string dir = ::testing::TempDir() + "clump_bad";
  const std::string views = write_views(dir);
  // Non-binary image.
  std::string grey = "P5\n8 8\n255\n" + std::string(64, static_cast<char>(128));
  std::ofstream(dir + "/grey.pgm", std::ios::binary) << grey;
  CliRun r = run_mixdem("clump make --views " + dir + "/grey.pgm " + dir + "/side.pgm " + dir +
                        "/top.pgm --size 9.5mm -o " + dir + "/y.toml");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(dir + "/grey.pgm: not a binary silhouette"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir + "/y.toml"));
  // Views of different scale: the front view reused as the top view of a 3-axis particle
  // whose extents differ.
  r = run_mixdem("clump make --views " + dir + "/front.pgm " + dir + "/side.pgm " + dir +
                 "/side.pgm --size 9.5mm -o " + dir + "/y.toml");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("views of inconsistent scale"), std::string::npos) << r.err;
  // Unreadable file, bad size, wrong number of views.
  r = run_mixdem("clump make --views " + dir + "/none.png " + dir + "/side.pgm " + dir +
                 "/top.pgm --size 9.5mm -o " + dir + "/y.toml");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find(dir + "/none.png: cannot open the file for reading: no such file"),
            std::string::npos)
      << r.err;
  r = run_mixdem("clump make --views " + views + " --size 9.5 parsecs -o " + dir + "/y.toml");
  EXPECT_EQ(r.status, 2);
  r = run_mixdem("clump make --views " + views + " --size -3mm -o " + dir + "/y.toml");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("size"), std::string::npos) << r.err;
  r = run_mixdem("clump make --views " + dir + "/front.pgm --size 9.5mm -o " + dir + "/y.toml");
  EXPECT_EQ(r.status, 2);
  EXPECT_FALSE(fs::exists(dir + "/y.toml"));
}

// Issue #27's bad-input list, each named and refused with exit 2 before anything is written: a
// view with no particle (all light, all dark), a particle touching the image border, views whose
// shared axis disagrees (a 50 px x extent in front against 20 px in top), fewer than one pebble
// (make and library). An AI the pebble budget cannot reach is not the input's fault: the
// template is written, exit 0, a warning and the JSON give the best AI reached.
TEST(ClumpCli, IssueBadInputListExitsTwo) {
  const std::string dir = ::testing::TempDir() + "clump_issue_bad";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto pgm = [&](const std::string& name, int w, int h, auto dark) {
    std::string data = "P5\n" + std::to_string(w) + " " + std::to_string(h) + "\n255\n";
    for (int r = 0; r < h; ++r)
      for (int c = 0; c < w; ++c)
        data += static_cast<char>(dark(c, r) ? 0 : 255);
    std::ofstream(dir + "/" + name, std::ios::binary) << data;
    return dir + "/" + name;
  };
  const std::string square =
      pgm("sq.pgm", 40, 40, [](int c, int r) { return c >= 10 && c < 30 && r >= 10 && r < 30; });
  const std::string sq3 = " " + square + " " + square + " " + square;
  const std::string out = dir + "/y.toml";
  for (const auto& [front, message] : std::vector<std::pair<std::string, std::string>>{
           {pgm("white.pgm", 40, 40, [](int, int) { return false; }),
            "white.pgm: empty image: every pixel is light, no particle"},
           {pgm("black.pgm", 40, 40, [](int, int) { return true; }),
            "black.pgm: empty image: every pixel is dark, no particle"},
           {pgm("border.pgm", 40, 40, [](int c, int r) { return c < 30 && r >= 10 && r < 30; }),
            "border.pgm: the particle touches the image border"},
           {pgm("wide.pgm", 60, 40,
                [](int c, int r) { return c >= 5 && c < 55 && r >= 10 && r < 30; }),
            "views of inconsistent scale: the particle's x extent is 50 px in the front view ("}}) {
    const CliRun r = run_mixdem("clump make --views " + front + " " + square + " " + square +
                                " --size 9.5mm -o " + out);
    EXPECT_EQ(r.status, 2) << front;
    EXPECT_NE(r.err.find(message), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
  for (const std::string& n : {"0", "-3"}) {
    const CliRun r =
        run_mixdem("clump make --views" + sq3 + " --spheres " + n + " --size 9.5mm -o " + out);
    EXPECT_EQ(r.status, 2);
    EXPECT_NE(r.err.find("--spheres: must be at least 1"), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(out));
  }
  const CliRun lib = run_mixdem("clump library --spheres 0 -o " + dir + "/lib");
  EXPECT_EQ(lib.status, 2);
  EXPECT_NE(lib.err.find("--spheres: must be at least 1"), std::string::npos) << lib.err;
  EXPECT_FALSE(fs::exists(dir + "/lib"));
  // A cube (AI 510) of one pebble: a disc's outline, far below, however it is placed.
  const CliRun one =
      run_mixdem("clump make --views" + sq3 + " --spheres 1 --size 9.5mm -o " + out + " --json");
  ASSERT_EQ(one.status, 0) << one.err;
  const nlohmann::json j = parse_json(one.out);
  EXPECT_FALSE(j.at("angularity_target_reached").get<bool>());
  const std::string best =
      std::to_string(static_cast<int>(std::lround(j.at("angularity_index").get<double>())));
  EXPECT_NE(
      one.err.find("warning: the clump's AI " + best +
                   " is not within 15 % of the particle's AI 510 with 1 pebbles (the best reached"),
      std::string::npos)
      << one.err;
  EXPECT_TRUE(fs::exists(out));
}

TEST(ClumpCli, HelpDocumentsTheViewConvention) {
  const CliRun r = run_mixdem("clump make --help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("front = x-y plane, side = y-z plane, top = z-x plane"), std::string::npos);
  EXPECT_NE(r.out.find("columns"), std::string::npos);
}

// The stored library under inputs/clumps/ lists five groups with several templates each, and
// every template's particle AI lies in its group.
TEST(ClumpLibrary, StoredLibraryCoversTheFiveGroups) {
  const auto lib = read_library(std::string(MIXDEM_SOURCE_DIR) + "/inputs/clumps/library.toml");
  std::array<int, 5> per_group{};
  for (const LibraryTemplate& t : lib) {
    ++per_group[t.group];
    EXPECT_EQ(ai_group_of(t.clump.particle_angularity_index), t.group) << t.id;
    EXPECT_GE(t.clump.clump.pebbles.size(), 11u) << t.id;
    EXPECT_GT(t.clump.volume, 0.0) << t.id;
  }
  for (int n : per_group)
    EXPECT_GE(n, 3);
}

// Regeneration is deterministic: the same seed gives byte-identical index and templates.
TEST(ClumpLibrary, RegenerationIsDeterministicSlow) {
  const std::string a = ::testing::TempDir() + "lib_a", b = ::testing::TempDir() + "lib_b";
  for (const std::string& d : {a, b}) {
    fs::remove_all(d);
    const CliRun r =
        run_mixdem("clump library --seed 3 --per-group 1 --pebble-range 13 14 -o " + d + " --json");
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json j = parse_json(r.out);
    EXPECT_EQ(j.at("templates").size(), 5u);
    // One row per group and pebble count; the 14-pebble rows are the library's own clumps.
    const nlohmann::json& rows = j.at("pebble_counts");
    ASSERT_EQ(rows.size(), 10u);
    for (const nlohmann::json& row : rows) {
      if (row.at("spheres").get<int>() != 14) continue;
      EXPECT_GT(row.at("view_iou").get<double>(), 0.8);
      for (const nlohmann::json& t : j.at("templates")) {
        if (t.at("group") == row.at("group")) {
          EXPECT_NEAR(row.at("angularity_index").get<double>(),
                      t.at("angularity_index").get<double>(), 1e-9);
        }
      }
    }
  }
  fs::remove_all(a + "_bad");
  const CliRun bad = run_mixdem("clump library --pebble-range 16 11 -o " + a + "_bad");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("--pebble-range"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(a + "_bad"));
  EXPECT_EQ(slurp(a + "/library.toml"), slurp(b + "/library.toml"));
  for (const auto& e : fs::directory_iterator(a)) {
    if (e.path().extension() != ".toml") continue;
    EXPECT_EQ(slurp(e.path().string()), slurp(b + "/" + e.path().filename().string()));
  }
}

TEST(ClumpCli, PopulateWritesPosesAndPebblesAndRejectsBadProportions) {
  const std::string dir = ::testing::TempDir() + "clump_pop";
  fs::create_directories(dir);
  const std::string library = std::string(MIXDEM_SOURCE_DIR) + "/inputs/clumps/library.toml";
  auto deck = [&](const std::string& angularity) {
    std::ofstream(dir + "/pop.toml")
        << "[population]\nseed = 3\nbox = [\"30 mm\", \"30 mm\", \"30 mm\"]\nlibrary = \""
        << library << "\"\n[[population.size]]\nsize = \"4.75 mm\"\ncount = 20\n"
        << "[population.angularity]\n"
        << angularity;
  };
  deck("\"450-525\" = 0.5\n\">675\" = 0.5\n");
  CliRun r = run_mixdem("clump populate " + dir + "/pop.toml -o " + dir + "/bed --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = parse_json(r.out);
  EXPECT_EQ(j.at("clumps").get<int>(), 20);
  EXPECT_EQ(j.at("groups").at(">675").get<int>(), 10);
  const std::string pebbles = slurp(dir + "/bed_pebbles.csv");
  EXPECT_EQ(std::count(pebbles.begin(), pebbles.end(), '\n'), 1 + j.at("pebbles").get<long>());

  deck("\"450-525\" = 0.5\n\">675\" = 0.4\n");
  r = run_mixdem("clump populate " + dir + "/pop.toml -o " + dir + "/bad");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("population.angularity: AI group proportions sum to 0.9"), std::string::npos)
      << r.err;
  EXPECT_FALSE(fs::exists(dir + "/bad_clumps.csv"));
}

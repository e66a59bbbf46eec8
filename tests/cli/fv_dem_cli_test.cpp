// `mixdem fv-dem` run as a program on the tiny deck: each stage's f_v checked against the bed's
// own measured porosities by eq. (5.12) computed here, f_s by eq. (5.19), the stage continuing
// from the previous compacted bed, resume, the table read back by `vma --fv dem:<file>`, and bad
// input refused with exit 2 before anything is written.
#if defined(MIXDEM_WITH_DEM)
#include "tests/cli/fv_dem_test_helpers.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <sstream>

using mixdem::test::parse_json;
using mixdem::test::replaced;
using mixdem::test::slurp;
using mixdem::test::source_path;
using mixdem::test::TempDir;

namespace fs = std::filesystem;

namespace {
mixdem::test::RunResult run_mixdem(const std::string& args) {
  return mixdem::test::run_fv_mixdem(args);
}

std::string tiny_deck() {
  return slurp(std::string(MIXDEM_SOURCE_DIR) + "/inputs/dem/fv_tiny.toml");
}

// The data lines (not comments, not the header) of a particle CSV.
std::vector<std::string> ball_lines(const std::string& path) {
  std::vector<std::string> out;
  std::istringstream in(slurp(path));
  for (std::string line; std::getline(in, line);)
    if (!line.empty() && line[0] != '#' && line[0] != 'x') out.push_back(line);
  return out;
}

// One pipeline run shared by the tests below (two stages, a few seconds of CPU).
struct TinyRun {
  TempDir dir{"fv_dem_tiny"};
  std::string out = dir.path() + "/out";
  mixdem::test::RunResult first = run_mixdem("fv-dem " + source_path("inputs/dem/fv_tiny.toml") +
                                             " --output " + out + " --quiet --json");
};
TinyRun& tiny_run() {
  static TinyRun r;
  return r;
}
} // namespace

TEST(FvDemCli, StageFvIsEquation512OnTheBedsOwnPorosities) {
  const TinyRun& t = tiny_run();
  ASSERT_EQ(t.first.status, 0) << t.first.err;
  const nlohmann::json j = parse_json(t.first.out);
  const auto& s = j["stages"];
  ASSERT_EQ(s.size(), 2u);
  for (const auto& stage : s)
    for (const char* key : {"sieve_mm", "porosity_spheres", "porosity_bulk", "bed_height_mm", "fv",
                            "fs", "mean_contact_force_n"})
      EXPECT_TRUE(stage.contains(key)) << key;
  EXPECT_DOUBLE_EQ(s[0]["sieve_mm"].get<double>(), 9.5);
  EXPECT_DOUBLE_EQ(s[1]["sieve_mm"].get<double>(), 4.75);

  const double p1 = s[0]["porosity_spheres"], p2 = s[1]["porosity_spheres"];
  const double va1 = s[0]["added_solid_volume_m3"], va2 = s[1]["added_solid_volume_m3"];
  const double fv1 = s[0]["fv"], fv2 = s[1]["fv"];
  // The basic model: eq. (5.9), the void ratio of the skeleton.
  EXPECT_NEAR(fv1, p1 / (1.0 - p1), 1e-12);
  // Eq. (5.12) over both stages returns the second bed's measured porosity (1e-12: rounding of
  // the JSON doubles only).
  EXPECT_NEAR((fv1 * va1 + fv2 * va2) / ((1.0 + fv1) * va1 + (1.0 + fv2) * va2), p2, 1e-12);
  // The measurement spheres' mean, and the bulk porosity from the bed's own volumes.
  double mean = 0.0;
  for (const auto& m : s[1]["measurement_spheres"])
    mean += m["porosity"].get<double>();
  EXPECT_NEAR(mean / 3.0, p2, 1e-12);
  const double area = 0.05 * 0.05;
  for (const auto& stage : s) {
    const double v = stage["total_volume_m3"];
    EXPECT_NEAR(v, area * stage["bed_height_mm"].get<double>() * 1e-3, 1e-15);
    EXPECT_NEAR(stage["porosity_bulk"].get<double>(),
                1.0 - stage["solid_volume_m3"].get<double>() / v, 1e-12);
    EXPECT_LE(stage["bed_height_mm"].get<double>(),
              stage["bed_height_highest_mm"].get<double>()); // mean top <= highest top
    EXPECT_GT(stage["mean_contact_force_n"].get<double>(), 0.0);
  }
  // The added solid volumes from the beds' own particle files (x,y,z,d in metres): the second
  // stage adds the difference of the two beds (1e-9: the files' decimal digits).
  const auto solid_of = [](const std::string& csv) {
    double v = 0.0;
    for (const std::string& line : ball_lines(csv)) {
      const double d = std::stod(line.substr(line.rfind(',') + 1));
      v += 3.141592653589793 / 6.0 * d * d * d;
    }
    return v;
  };
  const double bed1 = solid_of(t.out + "/stage_01/particles.csv");
  const double bed2 = solid_of(t.out + "/stage_02/particles.csv");
  EXPECT_NEAR(va1, bed1, 1e-9 * bed1);
  EXPECT_NEAR(va2, bed2 - bed1, 1e-9 * bed2);
  // Eq. (5.19): the basic model against V_0 = 0, the second stage against the first.
  const double v1 = s[0]["total_volume_m3"], v2 = s[1]["total_volume_m3"];
  EXPECT_NEAR(s[0]["fs"].get<double>(), v1 / va1, 1e-9);
  EXPECT_NEAR(s[1]["fs"].get<double>(), (v2 - v1) / va2, 1e-9);
  // The table: stage f_v at their sieves, eq. (5.10) below the finest simulated sieve.
  EXPECT_DOUBLE_EQ(j["fv"]["9.5"].get<double>(), fv1);
  EXPECT_DOUBLE_EQ(j["fv"]["4.75"].get<double>(), fv2);
  EXPECT_DOUBLE_EQ(j["fv"]["2.36"].get<double>(), -1.0);
  EXPECT_DOUBLE_EQ(j["fv"]["1.18"].get<double>(), -1.0);
  EXPECT_DOUBLE_EQ(j["fv"]["0.3"].get<double>(), -1.0);
  for (const char* f : {"fv_table.toml", "fv_table.csv", "fs.csv", "stages.csv", "stages.json",
                        "fv_dem.json", "fv_fs.svg", "porosity.png"})
    EXPECT_TRUE(fs::exists(t.out + "/" + f)) << f;
}

// fv.sphere_clearance keeps every measurement sphere that far inside the side walls, the floor
// and the bed height (the tiny deck: 2 mm, spheres of 6 mm in a 50 mm box).
TEST(FvDemCli, MeasurementSpheresKeepTheirClearanceFromWallsFloorAndTop) {
  const TinyRun& t = tiny_run();
  ASSERT_EQ(t.first.status, 0) << t.first.err;
  const nlohmann::json j = parse_json(t.first.out);
  EXPECT_DOUBLE_EQ(j["sphere_clearance_m"].get<double>(), 0.002);
  const double reach = 0.002 + 0.006; // clearance + sphere radius
  for (const auto& stage : j["stages"]) {
    const double top = stage["bed_height_mm"].get<double>() * 1e-3;
    ASSERT_EQ(stage["measurement_spheres"].size(), 3u);
    for (const auto& m : stage["measurement_spheres"]) {
      const auto& c = m["centre_m"];
      for (int a = 0; a < 2; ++a) {
        EXPECT_GE(c[a].get<double>(), reach);
        EXPECT_LE(c[a].get<double>(), 0.05 - reach);
      }
      EXPECT_GE(c[2].get<double>(), reach);
      EXPECT_LE(c[2].get<double>(), top - reach);
    }
  }
}

// The same beds (same seeds, one thread: bit-identical) measured without the clearance: each
// sphere sits at the same fraction u of its allowed range, centre = lo + r + u (hi - lo - 2 r),
// with [lo, hi] = [c, L - c] (x, y) and [c, H - c] (z) against [0, L] and [0, H].
TEST(FvDemCli, ClearanceNarrowsTheRangeOfTheSameRandomSpheres) {
  const TinyRun& t = tiny_run();
  ASSERT_EQ(t.first.status, 0) << t.first.err;
  TempDir dir("fv_dem_clearance");
  const std::string deck = dir.write(
      "d.toml", replaced(tiny_deck(), "sphere_clearance = \"2 mm\"", "sphere_clearance = \"0 m\""));
  const auto r = run_mixdem("fv-dem " + deck + " --output " + dir.path() + "/out --quiet --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json first = parse_json(t.first.out), again = parse_json(r.out);
  const auto& with = first["stages"];
  const auto& without = again["stages"];
  ASSERT_EQ(with.size(), without.size());
  const double c = 0.002, rad = 0.006;
  for (std::size_t k = 0; k < with.size(); ++k) {
    const double h = with[k]["bed_height_mm"].get<double>() * 1e-3;
    EXPECT_DOUBLE_EQ(without[k]["bed_height_mm"].get<double>(), h * 1e3);
    for (std::size_t i = 0; i < with[k]["measurement_spheres"].size(); ++i)
      for (int a = 0; a < 3; ++a) {
        const double length = a < 2 ? 0.05 : h;
        const double x1 = with[k]["measurement_spheres"][i]["centre_m"][a];
        const double x0 = without[k]["measurement_spheres"][i]["centre_m"][a];
        EXPECT_NEAR((x1 - c - rad) / (length - 2.0 * (c + rad)), (x0 - rad) / (length - 2.0 * rad),
                    1e-12)
            << "stage " << k + 1 << " sphere " << i << " axis " << a;
      }
  }
}

// Stage 2 starts from stage 1's compacted bed, ball for ball, with its own balls added.
TEST(FvDemCli, StageContinuesFromThePreviousCompactedBed) {
  const TinyRun& t = tiny_run();
  ASSERT_EQ(t.first.status, 0) << t.first.err;
  const std::vector<std::string> bed = ball_lines(t.out + "/stage_01/particles.csv");
  const std::vector<std::string> input = ball_lines(t.out + "/stage_02/input.csv");
  ASSERT_EQ(bed.size(), 200u);
  ASSERT_EQ(input.size(), 600u);
  for (std::size_t i = 0; i < bed.size(); ++i)
    ASSERT_EQ(input[i], bed[i]) << i;
}

// A finished pipeline run again reuses its stages; with the last stage removed it runs that stage
// again from the kept bed, bit for bit.
TEST(FvDemCli, ResumesFromTheLastCompleteStage) {
  const TinyRun& t = tiny_run();
  ASSERT_EQ(t.first.status, 0) << t.first.err;
  const std::string table = slurp(t.out + "/fv_table.toml");
  const std::string stage1 = slurp(t.out + "/stage_01/results.json");
  const std::string stage2 = slurp(t.out + "/stage_02/results.json");
  const std::string cmd =
      "fv-dem " + source_path("inputs/dem/fv_tiny.toml") + " --output " + t.out + " --quiet";
  const auto again = run_mixdem(cmd);
  ASSERT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(slurp(t.out + "/stage_02/results.json"), stage2); // not run again (timings too)
  EXPECT_EQ(slurp(t.out + "/fv_table.toml"), table);
  fs::remove_all(t.out + "/stage_02");
  const auto rerun = run_mixdem(cmd);
  ASSERT_EQ(rerun.status, 0) << rerun.err;
  EXPECT_EQ(slurp(t.out + "/stage_01/results.json"), stage1);
  EXPECT_EQ(slurp(t.out + "/fv_table.toml"), table);
  // A deck that changed a key the stages depend on is refused, naming it.
  const std::string changed =
      t.dir.write("changed.toml", replaced(tiny_deck(), "friction = 0.5\ndensity = \"2650",
                                           "friction = 0.4\ndensity = \"2650"));
  const auto refused = run_mixdem("fv-dem " + changed + " --output " + t.out + " --quiet");
  EXPECT_EQ(refused.status, 2);
  EXPECT_NE(refused.err.find("material"), std::string::npos) << refused.err;
  EXPECT_EQ(slurp(t.out + "/fv_table.toml"), table); // refused before anything moved
}

// A run that stops before it completes leaves no earlier pipeline's summary beside its stages
// (it is in previous/), and makes a stage input no checkpoint continues from again.
TEST(FvDemCli, AnIncompleteRunLeavesNoEarlierSummary) {
  TempDir dir("fv_dem_stale");
  const std::string out = dir.path() + "/out";
  fs::create_directories(out + "/stage_01");
  const char* summary[] = {"fv_dem.json", "fv_table.toml", "fv_table.csv", "fs.csv",
                           "stages.csv",  "stages.json",   "fv_fs.svg",    "porosity.png"};
  for (const char* f : summary)
    dir.write(std::string("out/") + f, "earlier");
  dir.write("out/stage_01/input.csv", "x,y,z,d\n"); // no balls: a stale input of another deck
  const std::string deck =
      dir.write("stopped.toml", replaced(tiny_deck(), "check_interval = 100",
                                         "check_interval = 100\nmax_wall_time = \"1 ms\""));
  const auto r = run_mixdem("fv-dem " + deck + " --output " + out + " --quiet --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = parse_json(r.out);
  EXPECT_EQ(j["complete"], false);
  EXPECT_EQ(j["earlier_run_files_set_aside"], 8);
  for (const char* f : summary) {
    EXPECT_FALSE(fs::exists(out + "/" + f)) << f;
    EXPECT_EQ(slurp(out + "/previous/" + f), "earlier") << f;
  }
  EXPECT_EQ(ball_lines(out + "/stage_01/input.csv").size(), 200u); // made again: counts[0]
}

// The table fv-dem wrote feeds vma through dem:<file>: eq. (5.12) with its values and the
// gradation's volumes retained (computed here).
TEST(FvDemCli, VmaReadsTheDemTable) {
  const TinyRun& t = tiny_run();
  ASSERT_EQ(t.first.status, 0) << t.first.err;
  const nlohmann::json j = parse_json(t.first.out);
  const double f1 = j["fv"]["9.5"], f2 = j["fv"]["4.75"];
  for (const char* file : {"fv_table.toml", "fv_table.csv"}) {
    const auto r =
        run_mixdem("vma --passing 9.5=100,4.75=40,2.36=20,1.18=10,0.6=6,0.3=3 --fv dem:" + t.out +
                   "/" + file + " --json");
    ASSERT_EQ(r.status, 0) << r.err;
    const nlohmann::json v = parse_json(r.out);
    // Retained: 60 % on 4.75 (f_v of 9.5), 20 % on 2.36 (f_v of 4.75), then 10, 4, 3 % and 3 %
    // in the pan, all f_v = -1.
    const double num = 60 * f1 + 20 * f2 - 20;
    const double den = 60 * (1 + f1) + 20 * (1 + f2);
    EXPECT_NEAR(v["vma_percent"].get<double>(), 100.0 * num / den, 1e-3) << file;
    EXPECT_NE(v["fv_table_source"].get<std::string>().find("mixdem fv-dem"), std::string::npos);
  }
}

TEST(FvDemCli, DemTablesOfAnotherOriginOrWithBadHeadersAreExit2) {
  const TinyRun& t = tiny_run();
  ASSERT_EQ(t.first.status, 0) << t.first.err;
  const std::string passing = "vma --passing 9.5=100,4.75=40,2.36=20,1.18=10,0.6=6,0.3=3 --fv dem:";
  const auto other = run_mixdem(passing + source_path("inputs/fv_tables/coarse-regression.csv"));
  EXPECT_EQ(other.status, 2);
  EXPECT_NE(other.err.find("not written by mixdem fv-dem"), std::string::npos) << other.err;
  const std::string csv = slurp(t.out + "/fv_table.csv");
  const auto header =
      run_mixdem(passing + t.dir.write("h.csv", replaced(csv, "sieve_mm,fv", "sieve,fv")));
  EXPECT_EQ(header.status, 2);
  EXPECT_NE(header.err.find("header"), std::string::npos) << header.err;
  const auto missing =
      run_mixdem(passing + t.dir.write("m.csv", replaced(csv, "\n4.75,[^\n]*", "")));
  EXPECT_EQ(missing.status, 2);
  EXPECT_NE(missing.err.find("4.75"), std::string::npos) << missing.err;
}

// --repeat 2: two seeds, the table holds their mean, and the interval is Student's with one
// degree of freedom: mean +- 12.706 s / sqrt(2) = mean +- 12.706 |a - b| / 2.
TEST(FvDemCli, RepeatGivesTheMeanAndItsStudentInterval) {
  TempDir dir("fv_dem_repeat");
  const auto r = run_mixdem("fv-dem " + source_path("inputs/dem/fv_tiny.toml") + " --output " +
                            dir.path() + "/out --quiet --no-plots --repeat 2 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = parse_json(r.out);
  ASSERT_EQ(j["repeats"].size(), 2u);
  EXPECT_EQ(j["repeats"][1]["particles_seed"], 8); // particles.seed 7 + 1
  for (const char* sieve : {"9.5", "4.75"}) {
    const double a = j["repeats"][0]["fv"][sieve], b = j["repeats"][1]["fv"][sieve];
    EXPECT_NE(a, b) << sieve; // another seed, another bed
    const auto& i = j["fv_interval"][sieve];
    EXPECT_NEAR(j["fv"][sieve].get<double>(), 0.5 * (a + b), 1e-15);
    EXPECT_NEAR(i["half_width"].get<double>(), 12.706 * std::fabs(a - b) / 2.0, 1e-12);
    EXPECT_NEAR(i["low"].get<double>(), 0.5 * (a + b) - i["half_width"].get<double>(), 1e-15);
  }
  EXPECT_TRUE(fs::exists(dir.path() + "/out/repeat_02/stage_02/particles.csv"));
  EXPECT_TRUE(fs::exists(dir.path() + "/out/fv_table.toml"));
}

TEST(FvDemCli, BadDecksAreExit2AndWriteNothing) {
  TempDir dir("fv_dem_bad");
  const std::string deck = tiny_deck();
  const std::vector<std::tuple<std::string, std::string, std::string, std::string>> cases = {
      {"smallest_sieve = \"2.36 mm\"", "smallest_sieve = \"3 mm\"", "", "smallest_sieve"},
      {"basic_sieve = \"4.75 mm\"", "basic_sieve = \"1.18 mm\"", "", "basic_sieve"},
      {"basic_sieve = \"4.75 mm\"", "basic_sieve = \"5 mm\"", "", "basic_sieve"},
      {"\"0.12 m\"\\]", "\"0.03 m\"]", "", "cannot be generated in the box"},
      {"fines = \"fill\"", "fines = \"table\"\nfines_table = \"t.toml\"", "", "no f_v for the"},
      {"fines = \"fill\"", "fines = \"fill\"\nporosity = \"lattice\"", "", "fv.porosity"},
      {"fines = \"fill\"", "fines = \"fill\"\nbogus = 1", "", "fv.bogus"},
      {"sphere_clearance = \"2 mm\"", "sphere_clearance = \"-1 mm\"", "", "fv.sphere_clearance"},
      {"sphere_clearance = \"2 mm\"", "sphere_clearance = \"20 mm\"", "", "random_radius"},
      {"random_radius = \"0.006 m\"", "random_radius = \"0.03 m\"", "", "random_radius"},
      {"seed = 7", "seed = 7", "--repeat 0", "--repeat"},
  };
  dir.write("t.toml", "sieve_mm = [9.5, 4.75, 2.36]\nfv = [0.4, 0.4, 0.1]\n");
  for (const auto& [pattern, with, option, message] : cases) {
    const std::string text = pattern == with ? deck : replaced(deck, pattern, with);
    const std::string path = dir.write("d.toml", text);
    const auto r =
        run_mixdem("fv-dem " + path + " --output " + dir.path() + "/out --quiet " + option);
    EXPECT_EQ(r.status, 2) << with << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << with << ": " << r.err;
    EXPECT_FALSE(fs::exists(dir.path() + "/out")) << with;
  }
}

#endif

// `mixdem fv-dem` with a [clumps] basic model (inputs/dem/fv_angularity_quick.toml cut to 15000
// cycles and a one-template library, so the bed's clumps all have one known union volume): f_v by
// eq. (5.9) from the measured porosity, the bed's solid volume as the clumps' union volumes (not
// their pebbles' summed volumes), measurement spheres counting a clump's pebbles once, and the
// combinations still refused (later stages, the passes, each_group) exit 2 naming the key.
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
using mixdem::test::TempDir;

namespace fs = std::filesystem;

namespace {
constexpr double pi = 3.141592653589793238462643383279502884;
const std::string template_file = "ai375-450_1.toml";
constexpr double template_volume = 4.97528029e-07; // volume_m3 of that template file, at 9.5 mm
constexpr int clump_count = 64;                    // [[clumps.size]] count of the quick deck

// Volume of a sphere of radius r, centre d from a sphere of radius R, inside that sphere.
double lens(double R, double r, double d) {
  if (d >= R + r) return 0.0;
  if (d + r <= R) return 4.0 / 3.0 * pi * r * r * r;
  if (d + R <= r) return 4.0 / 3.0 * pi * R * R * R;
  return pi * (R + r - d) * (R + r - d) *
         (d * d + 2.0 * d * r - 3.0 * r * r + 2.0 * d * R + 6.0 * r * R - 3.0 * R * R) / (12.0 * d);
}

struct Ball {
  double x, y, z, r;
};
std::vector<Ball> csv_balls(const std::string& path) {
  std::vector<Ball> out;
  std::istringstream in(slurp(path));
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#' || line[0] == 'x') continue;
    Ball b{};
    char c = 0;
    std::istringstream l(line);
    l >> b.x >> c >> b.y >> c >> b.z >> c >> b.r;
    b.r *= 0.5; // the file gives diameters
    out.push_back(b);
  }
  return out;
}

struct ClumpDir {
  TempDir dir{"fv_dem_clump"};
  std::string deck;
  ClumpDir() {
    dir.write(template_file,
              slurp(std::string(MIXDEM_SOURCE_DIR) + "/inputs/clumps/" + template_file));
    dir.write("library.toml",
              "[[template]]\nfile = \"" + template_file +
                  "\"\ngroup = \"375-450\"\nparticle_angularity_index = 411.1\n"
                  "angularity_index = 458.0\nvolume_error = 0.2447\nspheres = 14\n");
    std::string text =
        slurp(std::string(MIXDEM_SOURCE_DIR) + "/inputs/dem/fv_angularity_quick.toml");
    text = replaced(text, "\"\\.\\./clumps/library\\.toml\"", "\"library.toml\"");
    deck = replaced(text, "max_cycles = 600000", "max_cycles = 15000");
  }
  mixdem::test::RunResult run(const std::string& text, const std::string& args = "") {
    return mixdem::test::run_fv_mixdem("fv-dem " + dir.write("d.toml", text) + " --output " +
                                       dir.path() + "/out --quiet " + args);
  }
};
} // namespace

TEST(FvDemClumpCli, BasicModelFvFromTheUnionPorosity) {
  ClumpDir c;
  const auto r = c.run(c.deck, "--json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = parse_json(r.out);
  ASSERT_EQ(j["stages"].size(), 1u);
  const auto& s = j["stages"][0];
  EXPECT_EQ(s["clumps"].get<int>(), clump_count);
  EXPECT_EQ(j["repeats"][0]["clumps_seed"].get<int>(), 11); // the deck's clumps.seed
  // The solid is the clumps' union volume: 64 copies of the one template at its own size (1e-8
  // relative: the template file's 9 digits); the pebbles summed as balls overlap and exceed it.
  const double solid = s["solid_volume_m3"];
  EXPECT_NEAR(solid, clump_count * template_volume, 1e-8 * solid);
  double pebbles = 0.0;
  const std::vector<Ball> balls = csv_balls(c.dir.path() + "/out/stage_01/particles.csv");
  ASSERT_EQ(balls.size(), static_cast<std::size_t>(clump_count * 14));
  for (const Ball& b : balls)
    pebbles += 4.0 / 3.0 * pi * b.r * b.r * b.r;
  EXPECT_GT(pebbles, 1.1 * solid);
  EXPECT_NEAR(s["porosity_bulk"].get<double>(), 1.0 - solid / s["total_volume_m3"].get<double>(),
              1e-12);
  // Each measurement sphere holds at most the pebbles' summed lenses; the clumps' overlaps make
  // the union smaller in at least one of them.
  const double R = 0.006;
  bool smaller = false;
  double mean = 0.0;
  for (const auto& m : s["measurement_spheres"]) {
    const auto& x = m["centre_m"];
    double sum = 0.0;
    for (const Ball& b : balls)
      sum += lens(
          R, b.r,
          std::hypot(b.x - x[0].get<double>(), b.y - x[1].get<double>(), b.z - x[2].get<double>()));
    const double solid_in = (1.0 - m["porosity"].get<double>()) * 4.0 / 3.0 * pi * R * R * R;
    EXPECT_LE(solid_in, sum * (1.0 + 1e-9));
    smaller = smaller || solid_in < 0.98 * sum;
    mean += m["porosity"].get<double>() / 8.0; // measure.random_count
  }
  EXPECT_TRUE(smaller);
  // f_v of the basic model by eq. (5.9) from the spheres' mean porosity (fv.porosity = spheres).
  const double n = s["porosity_spheres"];
  EXPECT_NEAR(n, mean, 1e-12);
  EXPECT_NEAR(s["fv"].get<double>(), n / (1.0 - n), 1e-12);
  EXPECT_DOUBLE_EQ(j["fv"]["12.5"].get<double>(), s["fv"].get<double>());
  EXPECT_DOUBLE_EQ(j["fv"]["9.5"].get<double>(), -1.0); // eq. (5.10) below the basic model
  EXPECT_DOUBLE_EQ(s["clump_angularity_index"].get<double>(), 458.0);
  // Coordination per clump (touching clumps), not per pebble: at 15000 cycles the clumps touch.
  const nlohmann::json run = parse_json(slurp(c.dir.path() + "/out/stage_01/results.json"));
  EXPECT_EQ(s["coordination_number"], run["body_coordination_number"]);
  EXPECT_EQ(s["pebble_coordination_number"], run["coordination_number"]);
  EXPECT_GT(s["coordination_number"].get<double>(), s["pebble_coordination_number"].get<double>());
}

TEST(FvDemClumpCli, StillRefusedCombinationsAreExit2AndWriteNothing) {
  ClumpDir c;
  const std::vector<std::tuple<std::string, std::string, std::string>> cases = {
      {"smallest_sieve = \"9.5 mm\"([^\n]*\nsize_scale = 0.5\n)counts = \\[64\\]",
       "smallest_sieve = \"4.75 mm\"$1counts = [64, 100]", "particles.smallest_sieve"},
      {"\\[model\\]", "[fv.densify]\nfriction = 0\nmax_cycles = 200\n\n[model]", "fv.densify"},
      {"group = \"375-450\"\n(seed = 11\nbox = [^\n]*)",
       "each_group = true\n$1\n[clumps.angularity]\n\"375-450\" = 1.0", "clumps.each_group"},
      {"size = \"9.5 mm\"", "size = \"4.75 mm\"", "clumps.size.size"},
  };
  for (const auto& [pattern, with, key] : cases) {
    const auto r = c.run(replaced(c.deck, pattern, with));
    EXPECT_EQ(r.status, 2) << with << r.err;
    EXPECT_NE(r.err.find(key), std::string::npos) << with << ": " << r.err;
    EXPECT_FALSE(fs::exists(c.dir.path() + "/out")) << with;
  }
}

#endif

// The denser protocols of `mixdem fv-dem` on the tiny deck's basic bed (200 balls, one stage):
// [fv.expand] fills the closed box to its target porosity (the lid height and the full radii
// computed here from the deck), [fv.servo] holds its lid at the stated stress, and bad protocol
// keys are exit 2 with nothing written.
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

mixdem::test::RunResult run_mixdem(const std::string& args) {
  return mixdem::test::run_fv_mixdem(args);
}

// The tiny deck's basic model alone (`balls` balls of radii 2.375-4.75 mm, 50 x 50 mm floor, 3 mm
// measurement spheres) with `protocol` added to its [fv] table.
std::string basic_deck(const std::string& protocol, int balls = 200) {
  std::string d = slurp(std::string(MIXDEM_SOURCE_DIR) + "/inputs/dem/fv_tiny.toml");
  d = replaced(d, "smallest_sieve = \"2.36 mm\"", "smallest_sieve = \"4.75 mm\"");
  d = replaced(d, "counts = \\[200, 400\\]", "counts = [" + std::to_string(balls) + "]");
  d = replaced(d, "random_radius = \"0.006 m\"", "random_radius = \"0.003 m\"");
  d = replaced(d, "sphere_clearance = \"2 mm\"", "sphere_clearance = \"0 m\"");
  return replaced(d, "\\[model\\]", protocol + "\n[model]");
}

struct Ball {
  double x, y, z, r;
};
std::vector<Ball> balls(const std::string& csv) {
  std::vector<Ball> out;
  std::istringstream in(slurp(csv));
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

const std::string expand_table = "[fv.expand]\nporosity = 0.40\nstart_fraction = 0.3\nsteps = 10\n"
                                 "cycles_per_step = 300\nmax_cycles = 10000\n";
const std::string servo_table =
    "[fv.servo]\nstress = \"5 kPa\"\nmax_step = \"2 um\"\nmax_cycles = 60000\n";

} // namespace

// The closed box holds the balls' expected solid volume (200 x 4/3 pi E[r^3], radius uniform in
// [a, b]: E[r^3] = (b^4 - a^4) / (4 (b - a))) at the target porosity; the radii start at
// cbrt(0.3 / 0.6) of the full ones and end at them; the closed box's porosity is the target to
// the stratified radii's few 1e-4; below the walls' random close packing (0.40 in a box four
// largest diameters wide) the grown balls press on the lid.
TEST(FvDemProtocolCli, ExpansionFillsTheClosedBoxToItsTargetPorosity) {
  TempDir dir("fv_dem_expand");
  const std::string deck = dir.write("d.toml", basic_deck(expand_table));
  const std::string out = dir.path() + "/out";
  const auto r = run_mixdem("fv-dem " + deck + " --output " + out + " --quiet --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json pass = parse_json(slurp(out + "/stage_01/expand/pass.json"));
  const double a = 2.375e-3, b = 4.75e-3, area = 0.05 * 0.05;
  const double solid = 200.0 * 4.0 / 3.0 * pi * (std::pow(b, 4) - std::pow(a, 4)) / (4.0 * (b - a));
  const double lid = solid / (area * (1.0 - 0.40));
  EXPECT_NEAR(pass["lid_height_m"].get<double>(), lid, 1e-12 * lid);
  EXPECT_NEAR(pass["porosity_closed_box"].get<double>(), 0.40, 2e-3);
  const double c = std::cbrt(0.3 / 0.6);
  EXPECT_NEAR(pass["start_radius_ratio"].get<double>(), c, 1e-15);
  EXPECT_GT(pass["closed_box_stress_pa"].get<double>(), 0.0);
  EXPECT_EQ(pass["cycles"].get<long>(),
            10 * 300 + pass["settle_cycles"].get<long>() + pass["release_cycles"].get<long>());
  // Released: the lid backed off until it carried nothing, above where it closed the box.
  EXPECT_TRUE(pass["released"].get<bool>());
  EXPECT_EQ(pass["lid_stress_pa"].get<double>(), 0.0);
  EXPECT_GE(pass["lid_height_released_m"].get<double>(), lid);

  const std::vector<Ball> start = balls(out + "/stage_01/input.csv");
  const std::vector<Ball> grown = balls(out + "/stage_01/expand/particles.csv");
  ASSERT_EQ(start.size(), 200u);
  ASSERT_EQ(grown.size(), 200u);
  for (std::size_t i = 0; i < start.size(); ++i) {
    EXPECT_NEAR(grown[i].r, start[i].r / c, 1e-12) << i;
    EXPECT_LE(start[i].z + start[i].r, lid * (1.0 + 1e-12)) << i; // placed below the lid
    EXPECT_LE(start[i].r, c * b * (1.0 + 1e-12)) << i;
  }
  // The stage then settles the released bed under gravity; its row carries the pass.
  const nlohmann::json j = parse_json(r.out);
  EXPECT_EQ(j["stages"][0]["passes"]["expand"]["lid_height_m"], pass["lid_height_m"]);
  // With the stage's own compaction gone (as if stopped before it) the pass alone holds the run:
  // other [fv.expand] settings are refused by name.
  fs::remove(out + "/stage_01/results.json");
  fs::remove(out + "/stage_01/checkpoint.h5");
  const std::string other =
      dir.write("other.toml", basic_deck(replaced(expand_table, "0.40", "0.41")));
  const auto refused = run_mixdem("fv-dem " + other + " --output " + out + " --quiet");
  EXPECT_EQ(refused.status, 2);
  EXPECT_NE(refused.err.find("fv.expand"), std::string::npos) << refused.err;
}

// On a settled bed of 60 balls the lid ends within its tolerance of the stated stress with the
// bed at [run]'s criterion; the porosity under it is the balls' volume against the lid height
// (computed here from the bed).
TEST(FvDemProtocolCli, ServoHoldsTheLidAtTheStatedStress) {
  TempDir dir("fv_dem_servo");
  const std::string deck = dir.write("d.toml", basic_deck(servo_table, 60));
  const std::string out = dir.path() + "/out";
  const auto r = run_mixdem("fv-dem " + deck + " --output " + out + " --quiet --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json pass = parse_json(slurp(out + "/stage_01/servo/pass.json"));
  EXPECT_EQ(pass["stop_reason"], "equilibrium");
  EXPECT_NEAR(pass["lid_stress_pa"].get<double>(), 5000.0, 0.05 * 5000.0);
  EXPECT_LE(pass["unbalanced_ratio"].get<double>(), 0.01);
  double solid = 0.0, top = 0.0;
  for (const Ball& x : balls(out + "/stage_01/servo/particles.csv")) {
    solid += 4.0 / 3.0 * pi * x.r * x.r * x.r;
    top = std::max(top, x.z + x.r);
  }
  const double lid = pass["lid_height_m"].get<double>();
  EXPECT_NEAR(pass["porosity_under_lid"].get<double>(), 1.0 - solid / (0.05 * 0.05 * lid), 1e-12);
  EXPECT_NEAR(top, lid, 0.05 * 4.75e-3); // the lid rests on the highest balls (their overlap)
  // Run again: the finished pass is read back, not run again.
  const std::string before = slurp(out + "/stage_01/servo/pass.json");
  ASSERT_EQ(run_mixdem("fv-dem " + deck + " --output " + out + " --quiet").status, 0);
  EXPECT_EQ(slurp(out + "/stage_01/servo/pass.json"), before);
}

TEST(FvDemProtocolCli, BadProtocolKeysAreExit2AndWriteNothing) {
  TempDir dir("fv_dem_protocol_bad");
  const std::vector<std::pair<std::string, std::string>> cases = {
      {replaced(expand_table, "porosity = 0.40", "porosity = 1.5"), "fv.expand.porosity"},
      // 0.1 solid fraction fills the box to 0.168 m, above its 0.12 m.
      {replaced(replaced(expand_table, "porosity = 0.40", "porosity = 0.9"), "start_fraction = 0.3",
                "start_fraction = 0.05"),
       "fv.expand.porosity"},
      {replaced(expand_table, "start_fraction = 0.3", "start_fraction = 0.61"),
       "fv.expand.start_fraction"},
      {replaced(expand_table, "steps = 10", "steps = 0"), "fv.expand.steps"},
      {replaced(expand_table, "max_cycles = 10000", "max_cycles = 10050"), "fv.expand.max_cycles"},
      {expand_table + "release_stress = \"-1 kPa\"\n", "fv.expand.release_stress"},
      {expand_table + "bogus = 1\n", "fv.expand.bogus"},
      {replaced(servo_table, "5 kPa", "-5 kPa"), "fv.servo.stress"},
      {replaced(servo_table, "2 um", "2 mm"), "fv.servo.max_step"},
      {servo_table + "tolerance = nan\n", "fv.servo.tolerance"},
  };
  for (const auto& [table, message] : cases) {
    const std::string deck = dir.write("d.toml", basic_deck(table));
    const auto r = run_mixdem("fv-dem " + deck + " --output " + dir.path() + "/out --quiet");
    EXPECT_EQ(r.status, 2) << table << r.err;
    EXPECT_NE(r.err.find(message), std::string::npos) << table << ": " << r.err;
    EXPECT_FALSE(fs::exists(dir.path() + "/out")) << table;
  }
}

#endif

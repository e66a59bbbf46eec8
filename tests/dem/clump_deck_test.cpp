// Packing decks with a [clumps] population (host/dem/clump_deck.hpp, angularity_study.cpp).
#include "host/dem/measurement.hpp"
#include "host/dem/pack_run.hpp"
#include "host/dem/particle_csv.hpp"
#include "host/io/hdf5_file.hpp"
#include "tests/mixdesign/input_error_message.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <tuple>
#include <utility>

#include <unistd.h>

using namespace mixdem::dem;
using mixdem::testing::input_error_message;
namespace fs = std::filesystem;

namespace {

const std::string kDeck = std::string(MIXDEM_SOURCE_DIR) + "/inputs/dem/packing_angularity.toml";

std::string deck_with(const std::string& from, const std::string& to) {
  std::ifstream f(kDeck);
  std::stringstream s;
  s << f.rdbuf();
  std::string text = s.str();
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

} // namespace

// The study deck: the library's 15 templates become engine shapes with their union volumes; the
// gradation is 100 clumps of 9.5 mm, three seeds per group.
TEST(ClumpDeck, AngularityDeckLoadsTheLibrary) {
  const PackDeck d = load_pack_deck(kDeck);
  ASSERT_TRUE(d.clumps);
  EXPECT_TRUE(d.clumps->each_group);
  ASSERT_EQ(d.model.clump_shapes.size(), 15u);
  for (const ClumpShape& s : d.model.clump_shapes) {
    EXPECT_GE(s.pebble_radius.size(), 11u); // seed 9.2.2: 11 to 16 balls per clump
    EXPECT_LE(s.pebble_radius.size(), 16u);
    EXPECT_GT(s.volume, 0.0);
  }
  ASSERT_EQ(d.clumps->population.sizes.size(), 1u);
  EXPECT_EQ(d.clumps->population.sizes[0].count, 100);
  EXPECT_EQ(d.clumps->study_seeds, (std::vector<std::uint64_t>{11, 12, 13}));
  // Box at least 8 particle sizes wide (issue #27's study).
  EXPECT_GE(d.box.size.x, 8 * d.clumps->population.sizes[0].size - 1e-12);
  EXPECT_EQ(d.measure.random_count, 5);
  EXPECT_DOUBLE_EQ(d.measure.random_margin, 0.003);
}

TEST(ClumpDeck, BadInputNamesTheKey) {
  EXPECT_NE(input_error_message([&] {
              parse_pack_deck(deck_with("material = \"aggregate\"\neach", "material = \"x\"\neach"),
                              kDeck);
            }).find("clumps.material"),
            std::string::npos);
  for (const auto& [from, to, key] :
       {std::tuple<std::string, std::string, std::string>{"each_group = true", "",
                                                          "clumps.study_seeds"},
        {"[11, 12, 13]", "[]", "clumps.study_seeds"},
        {"[11, 12, 13]", "[3, 3]", "clumps.study_seeds"},
        {"[11, 12, 13]", "[1.5]", "clumps.study_seeds"},
        {"each_group = true", "each_group = true\ngroup = \"450-525\"", "clumps.angularity"},

        {"wall_margin = \"3 mm\"", "wall_margin = \"-1 mm\"", "measure.wall_margin"}})
    EXPECT_NE(input_error_message([&] { parse_pack_deck(deck_with(from, to), kDeck); }).find(key),
              std::string::npos)
        << to;
  std::string one_group = deck_with("seed = 11\n", "seed = 11\ngroup = \"700+\"\n");
  one_group.erase(one_group.find("[clumps.angularity]"),
                  one_group.find("[run]") - one_group.find("[clumps.angularity]"));
  EXPECT_NE(input_error_message([&] {
              parse_pack_deck(one_group, kDeck);
            }).find("clumps.group: unknown AI group '700+'"),
            std::string::npos);
  EXPECT_NE(input_error_message([&] {
              parse_pack_deck(deck_with("\"375-450\" = 1.0", "\"375-450\" = 0.7"), kDeck);
            }).find("angularity"),
            std::string::npos);
  EXPECT_NE(input_error_message([&] {
              parse_pack_deck(deck_with("../clumps/library.toml", "no_such/library.toml"), kDeck);
            }).find("library.toml"),
            std::string::npos);
}

// A short run of the study with a few clumps: one packing per AI group, a table, every group's
// outputs; snapshots hold the clump poses beside the pebbles, and the weight is the clumps' union
// mass (not the pebbles' sum, which counts overlaps twice).
TEST(ClumpDeck, EachGroupStudyRunsEveryGroupSlow) {
  std::string text = deck_with("count = 100", "count = 6");
  for (const auto& [from, to] :
       {std::pair<std::string, std::string>{"max_cycles = 60000", "max_cycles = 200"},
        {"study_seeds = [11, 12, 13]", "study_seeds = [11, 12]"},
        {"random_count = 5", "random_count = 2"}}) {
    ASSERT_NE(text.find(from), std::string::npos) << from;
    text.replace(text.find(from), from.size(), to);
  }
  const fs::path dir =
      fs::temp_directory_path() / ("mixdem_clump_deck_" + std::to_string(getpid()));
  fs::remove_all(dir);
  PackRunOptions o;
  o.output_directory = dir.string();
  o.progress = false;
  const PackDeck deck = parse_pack_deck(text, kDeck);
  const PackResult r = run_pack(deck, o);
  ASSERT_EQ(r.results["groups"].size(), 10u); // 5 groups x 2 seeds
  EXPECT_NE(r.report.find("AI group"), std::string::npos);
  EXPECT_NE(r.report.find(">675"), std::string::npos);
  ASSERT_EQ(r.results["summary"].size(), 5u);
  double last_ai = 0.0;
  for (const auto& g : r.results["summary"]) {
    EXPECT_EQ(g["runs"].get<int>(), 2);
    EXPECT_GT(g["clump_angularity_index"].get<double>(), last_ai); // the library keeps the order
    last_ai = g["clump_angularity_index"].get<double>();
    const auto& n = g["sphere_porosity"];
    EXPECT_LE(n["min"].get<double>(), n["mean"].get<double>());
    EXPECT_GE(n["max"].get<double>(), n["mean"].get<double>());
    // Two seeds: the sample deviation is |a - b| / sqrt(2).
    EXPECT_NEAR(n["std"].get<double>(),
                (n["max"].get<double>() - n["min"].get<double>()) / std::sqrt(2.0), 1e-12);
  }
  EXPECT_TRUE(fs::exists(dir / "porosity_vs_ai.svg"));
  EXPECT_NE(r.results["groups"][0]["seed"], r.results["groups"][1]["seed"]);
  for (const auto& g : r.results["groups"]) {
    EXPECT_EQ(g["clumps"].get<long>(), 6);
    EXPECT_EQ(g["measurement_spheres"].get<long>(), 2);
    EXPECT_GT(g["sphere_porosity"].get<double>(), 0.0);
    EXPECT_LE(g["sphere_porosity"].get<double>(), 1.0);
    EXPECT_GE(g["pebbles"].get<long>(), 66);
    EXPECT_EQ(g["cycles"].get<long>(), 200);
    EXPECT_GT(g["core_porosity"].get<double>(), 0.0);
    EXPECT_LT(g["core_porosity"].get<double>(), 1.0);
    EXPECT_TRUE(fs::exists(fs::path(g["directory"].get<std::string>()) / "final.xdmf"));
  }
  const fs::path first = r.results["groups"][0]["directory"].get<std::string>();
  mixdem::io::H5Reader h5((first / "final.h5").string());
  std::vector<std::size_t> dims;
  h5.read_double("clumps/orientation_wxyz", &dims);
  EXPECT_EQ(dims, (std::vector<std::size_t>{6, 4}));
  const auto owner = h5.read_int("particles/clump");
  EXPECT_EQ(owner.size(), r.results["groups"][0]["pebbles"].get<std::size_t>());
  EXPECT_EQ(owner.front(), 0);
  std::ifstream in(first / "results.json");
  const nlohmann::json j = nlohmann::json::parse(in);
  double mass = 0.0; // group 375-450 clumps, scaled: rho V s^3 per clump
  const std::vector<std::int64_t> shape = h5.read_int("clumps/template");
  const std::vector<double> scale = h5.read_double("clumps/scale");
  for (std::size_t k = 0; k < shape.size(); ++k)
    mass += 2650.0 * deck.model.clump_shapes[shape[k]].volume * std::pow(scale[k], 3);
  EXPECT_NEAR(j["weight_n"].get<double>() / (mass * 9.81), 1.0, 1e-12);
  // The census counts free balls only: a bed of clumps has none, not a count of zero.
  EXPECT_FALSE(j.contains("unbalanced_census"));
  // particles.csv keeps the clump membership: `mixdem measure` of it finds the run's porosity.
  const ParticleSet bed = read_particle_csv((first / "particles.csv").string());
  EXPECT_EQ(bed.clumps.size(), 6u);
  for (const auto& m : j["measurement_spheres"]) {
    const auto c = m["centre"];
    const MeasurementSphere sphere{{c[0].get<double>(), c[1].get<double>(), c[2].get<double>()},
                                   m["radius"].get<double>()};
    EXPECT_NEAR(measure_porosity(bed, sphere).porosity, m["porosity"].get<double>(), 1e-12);
  }
  // A second start finds every run finished and only gathers them again, also when only the
  // deck's comments changed; a changed value runs them all again.
  const auto finished = [](const std::string& report) {
    long n = 0;
    for (auto at = report.find("not run again"); at != std::string::npos;
         at = report.find("not run again", at + 1))
      ++n;
    return n;
  };
  const PackResult again = run_pack(parse_pack_deck("# a new comment\n" + text, kDeck), o);
  EXPECT_EQ(finished(again.report), 10);
  EXPECT_EQ(again.results["groups"], r.results["groups"]);
  std::string longer = text;
  longer.replace(longer.find("max_cycles = 200"), 16, "max_cycles = 400");
  EXPECT_EQ(finished(run_pack(parse_pack_deck(longer, kDeck), o).report), 0);
  fs::remove_all(dir);
}

// Lattice porosity against exact volumes: one ball of radius 0.3 in a unit cube leaves
// 1 - 4/3 pi 0.027 = 0.88690; two overlapping balls count their lens once (union volume
// 2 V - V_lens, V_lens = pi (4R + d)(2R - d)^2 / 12). Tolerance 2e-3: the 100^3 lattice's
// surface error.
TEST(ClumpDeck, LatticePorosityCountsOverlapsOnce) {
  const double pi = 3.14159265358979323846;
  ParticleSet one;
  one.add(1, {0.5, 0.5, 0.5}, 0.3);
  EXPECT_NEAR(lattice_porosity(one, {0, 0, 0}, {1, 1, 1}), 1.0 - 4.0 / 3.0 * pi * 0.027, 2e-3);
  ParticleSet two;
  two.add(1, {0.4, 0.5, 0.5}, 0.25);
  two.add(2, {0.6, 0.5, 0.5}, 0.25);
  const double r = 0.25, d = 0.2, v = 4.0 / 3.0 * pi * r * r * r;
  const double lens = pi * (4.0 * r + d) * (2.0 * r - d) * (2.0 * r - d) / 12.0;
  EXPECT_NEAR(lattice_porosity(two, {0, 0, 0}, {1, 1, 1}), 1.0 - (2.0 * v - lens), 2e-3);
}

#include "host/dem/pack_deck.hpp"
#include "tests/mixdesign/input_error_message.hpp"

#include "tests/support/text_edit.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

using namespace mixdem::dem;
using mixdem::test::regex_replaced;
using mixdem::testing::input_error_message;

namespace {

std::string deck_path(const std::string& name) {
  return std::string(MIXDEM_SOURCE_DIR) + "/inputs/dem/" + name;
}

std::string read(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// The tiny deck with `from` replaced by `to` (which must occur).
std::string tiny_with(const std::string& from, const std::string& to) {
  std::string text = read(deck_path("packing_tiny.toml"));
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

} // namespace

TEST(PackDeck, SeedModelDecksGiveTable5_9) {
  const std::vector<long> counts = {68, 412, 3061, 13848, 65450};
  const long totals[] = {3541, 17389, 82839};
  for (int m = 1; m <= 3; ++m) {
    const PackDeck d = load_pack_deck(deck_path("packing_model" + std::to_string(m) + ".toml"));
    ASSERT_EQ(d.particles.fractions.size(), static_cast<std::size_t>(m + 2));
    long total = 0;
    for (std::size_t i = 0; i < d.particles.fractions.size(); ++i) {
      EXPECT_EQ(ball_count(d.particles.fractions[i]), counts[i]);
      total += ball_count(d.particles.fractions[i]);
    }
    EXPECT_EQ(total, totals[m - 1]);
    EXPECT_DOUBLE_EQ(d.particles.fractions.back().min_radius, m == 1   ? 4.75e-3
                                                              : m == 2 ? 2.36e-3
                                                                       : 1.18e-3);
    EXPECT_DOUBLE_EQ(d.particles.fractions.front().max_radius, 19e-3);
    // Seed 5.3.2-5.3.3: 0.3 x 0.3 x 0.5 m box, 30 GPa balls, 300 GPa walls, mu 0.5, 0.01 %.
    EXPECT_DOUBLE_EQ(d.box.size.x, 0.3);
    EXPECT_DOUBLE_EQ(d.box.size.z, 0.5);
    EXPECT_DOUBLE_EQ(d.model.materials[d.ball_material].young_modulus, 30e9);
    EXPECT_DOUBLE_EQ(d.model.materials[d.model.walls[floor_wall].material].young_modulus, 300e9);
    EXPECT_DOUBLE_EQ(d.model.materials[d.ball_material].friction, 0.5);
    EXPECT_DOUBLE_EQ(*d.limits.unbalanced_ratio, 1e-4);
    EXPECT_EQ(d.limits.measure, UnbalancedMeasure::Max);
    EXPECT_EQ(d.model.walls.size(), 5u);
    EXPECT_EQ(d.model.law, ContactLaw::HertzMindlin);
    // Inertia from the contacts (docs/decisions.md, "Density scaling from the contacts").
    EXPECT_TRUE(d.model.density_scaling);
    EXPECT_TRUE(d.model.contact_stiffness_scaling);
  }
}

TEST(PackDeck, SolidVolumeIsSharedByTheGradation) {
  const std::string text =
      tiny_with("sieves = [9.5, 4.75]\nsieves_unit = \"mm\"\npassing = [100, 0]",
                "sieves = [9.5, 4.75, 2.36]\nsieves_unit = \"mm\"\npassing = [100, 60, 0]");
  const std::string t2 =
      regex_replaced(text, "smallest_sieve = \"4.75 mm\"", "smallest_sieve = \"2.36 mm\"");
  const std::string t3 = regex_replaced(t2, "counts = \\[150\\]", "solid_volume = \"20000 mm3\"");
  const PackDeck d = parse_pack_deck(t3, "v.toml");
  ASSERT_EQ(d.particles.fractions.size(), 2u);
  EXPECT_NEAR(*d.particles.fractions[0].solid_volume, 0.4 * 20000e-9, 1e-18);
  EXPECT_NEAR(*d.particles.fractions[1].solid_volume, 0.6 * 20000e-9, 1e-18);
}

TEST(PackDeck, BadInputNamesTheKey) {
  EXPECT_NE(input_error_message([] {
              parse_pack_deck(tiny_with("friction = 0.5", "friction = -0.1"), "d.toml");
            }).find("material[0].friction: must not be negative, got -0.1"),
            std::string::npos);
  EXPECT_NE(input_error_message([] {
              parse_pack_deck(tiny_with("friction = 0.5", "friction = 1e300"), "d.toml");
            }).find("material[0].friction: must lie in [0, 100], got 1e+300"),
            std::string::npos);
  EXPECT_NE(input_error_message([] {
              parse_pack_deck(tiny_with("gravity = \"9.81 m/s2\"", "gravity = \"-9.81 m/s2\""),
                              "d.toml");
            })
                .find("model.gravity: must lie in [0, 1000] m/s2 (its magnitude, pointing down), "
                      "got -9.81"),
            std::string::npos);
  EXPECT_NE(input_error_message([] {
              parse_pack_deck(tiny_with("seed = 3\n", "seed = -3\n"), "d.toml");
            }).find("measure.seed: must not be negative, got -3"),
            std::string::npos);
  EXPECT_NE(input_error_message([] {
              parse_pack_deck(tiny_with("ball_hiding = [\"3.5 mm\"]", "ball_hiding = [\"-1 mm\"]"),
                              "d.toml");
            }).find("measure.ball_hiding: sizes must be positive, got -1 mm"),
            std::string::npos);
  EXPECT_NE(input_error_message([] {
              parse_pack_deck(tiny_with("random_count = 3", "random_count = 2000000000"), "d.toml");
            }).find("measure.random_count: must lie in [0, 100000], got 2000000000"),
            std::string::npos);
  const std::string unknown = input_error_message(
      [] { parse_pack_deck(tiny_with("[run]\n", "[run]\nmax_cycle = 3\n"), "d.toml"); });
  EXPECT_NE(unknown.find("run.max_cycle: unknown key (d.toml line"), std::string::npos) << unknown;
  EXPECT_NE(input_error_message([] {
              parse_pack_deck(tiny_with("wall_material = \"wall\"", "wall_material = \"steel\""),
                              "d.toml");
            }).find("box.wall_material: no [[material]] named 'steel'"),
            std::string::npos);
  EXPECT_NE(input_error_message([] {
              parse_pack_deck(tiny_with("max_cycles = 200000\nmax_wall_time = \"2 min\"\n", ""),
                              "d.toml");
            }).find("run.max_cycles: give max_cycles or max_wall_time"),
            std::string::npos);
  EXPECT_NE(input_error_message([] {
              parse_pack_deck(tiny_with("young_modulus = \"30 GPa\"", "young_modulus = \"30\""),
                              "d.toml");
            }).find("material[0].young_modulus"),
            std::string::npos);
  EXPECT_NE(input_error_message([] {
              parse_pack_deck(tiny_with("snapshot_interval = 0", "snapshot_interval = 150"),
                              "d.toml");
            }).find("multiple of run.check_interval"),
            std::string::npos);
}

TEST(PackDeck, DensityScalingFromTheContactsOrTheRayleighTime) {
  EXPECT_FALSE(parse_pack_deck(tiny_with("", ""), "d.toml").model.contact_stiffness_scaling);
  EXPECT_TRUE(parse_pack_deck(tiny_with("density_scaling = true",
                                        "density_scaling = true\n"
                                        "density_scaling_from = \"contact_stiffness\""),
                              "d.toml")
                  .model.contact_stiffness_scaling);
  EXPECT_NE(input_error_message([] {
              parse_pack_deck(tiny_with("density_scaling = true",
                                        "density_scaling = true\ndensity_scaling_from = \"mass\""),
                              "d.toml");
            })
                .find("model.density_scaling_from: must be \"rayleigh_time\" or "
                      "\"contact_stiffness\", got \"mass\""),
            std::string::npos);
  EXPECT_NE(input_error_message([] {
              parse_pack_deck(tiny_with("density_scaling = true",
                                        "density_scaling = false\n"
                                        "density_scaling_from = \"contact_stiffness\""),
                              "d.toml");
            }).find("model.density_scaling_from: needs density_scaling = true"),
            std::string::npos);
}

TEST(PackDeck, ImpossibleGenerationAndParticlesOutsideTheBox) {
  const PackDeck crowded =
      parse_pack_deck(tiny_with("counts = [150]", "counts = [1500]"), "d.toml");
  EXPECT_NE(input_error_message([&] { make_pack_particles(crowded); }).find("particles.region"),
            std::string::npos);

  const auto dir = std::filesystem::temp_directory_path() / "mixdem_pack_deck_test";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "outside.csv") << "x,y,z,d\n0.03,0.03,0.02,0.01\n0.059,0.03,0.02,0.01\n";
  std::ofstream(dir / "zero.csv") << "x,y,z,d\n0.03,0.03,0.02,0\n";
  std::ofstream(dir / "pebbles.csv") << "x,y,z,d,clump\n0.03,0.03,0.02,0.01,0\n";
  // Settled on the floor: pressed into it by 0.2 % of its radius, which a bed file may hold.
  std::ofstream(dir / "settled.csv") << "x,y,z,d\n0.03,0.03,0.00499,0.01\n";
  const std::string with_file = regex_replaced(read(deck_path("packing_tiny.toml")),
                                               "sieves = [^]*?seed = 7\n", "file = \"FILE\"\n");
  const auto deck_for = [&](const std::string& csv) {
    return parse_pack_deck(regex_replaced(with_file, "FILE", csv), (dir / "d.toml").string());
  };
  const std::string outside =
      input_error_message([&] { make_pack_particles(deck_for("outside.csv")); });
  EXPECT_NE(outside.find("particles.file: ball 2 at (0.059, 0.03, 0.02) m with radius 0.005 m is "
                         "not enclosed by the box walls"),
            std::string::npos)
      << outside;
  EXPECT_NE(input_error_message([&] {
              make_pack_particles(deck_for("zero.csv"));
            }).find("zero.csv line 2: diameter must be positive"),
            std::string::npos);
  // A clump bed's particles.csv: pebbles without their clumps' poses cannot start a run.
  EXPECT_NE(input_error_message([&] {
              make_pack_particles(deck_for("pebbles.csv"));
            }).find("pebbles.csv: its clump column makes its balls pebbles of clumps"),
            std::string::npos);
  EXPECT_NE(input_error_message([&] {
              make_pack_particles(deck_for("missing.csv"));
            }).find("missing.csv: cannot open the file for reading"),
            std::string::npos);
  EXPECT_NE(input_error_message([&] {
              parse_pack_deck(regex_replaced(with_file, "FILE\"\n", "x.csv\"\ncounts = [3]\n"),
                              "d.toml");
            }).find("particles.counts: not used with particles.file"),
            std::string::npos);
  std::filesystem::remove_all(dir);
}

TEST(PackDeck, DepositionStageAndInitialSolidFraction) {
  const std::string text = tiny_with("seed = 7\n", "seed = 7\ninitial_solid_fraction = 0.3\n") +
                           "[deposition]\ncycles = 3000\nlocal_damping = 0.3\n";
  const PackDeck d = parse_pack_deck(text, "d.toml");
  EXPECT_DOUBLE_EQ(*d.particles.generation.solid_fraction, 0.3);
  ASSERT_TRUE(d.deposition.has_value());
  EXPECT_EQ(d.deposition->cycles, 3000);
  EXPECT_TRUE(d.deposition->scaled_weight); // the default under density scaling
  EXPECT_DOUBLE_EQ(d.deposition->local_damping, 0.3);
  EXPECT_DOUBLE_EQ(d.model.local_damping, 0.7); // the equilibrium stage keeps the model's
  // 150 balls of 210.4 mm3 on average over 0.06 x 0.06 m at 30 %: 29.2 mm high.
  const PackParticles p = make_pack_particles(d);
  double top = 0.0;
  for (std::size_t i = 0; i < p.particles.size(); ++i)
    top = std::max(top, p.particles.position[i].z + p.particles.radius[i]);
  EXPECT_LE(top, p.generated->total_solid_volume() / (0.0036 * 0.3) * (1.0 + 1e-12));
  EXPECT_GT(top, 0.025);
  EXPECT_FALSE(parse_pack_deck(read(deck_path("packing_tiny.toml")), "d.toml").deposition);
  // Unloading over the last 1000 of 3000 cycles: full scaling, then linear back to none.
  DepositionSpec ramp = *d.deposition;
  ramp.unload_cycles = 1000;
  EXPECT_DOUBLE_EQ(ramp.weight_scaling(0), 1.0);
  EXPECT_DOUBLE_EQ(ramp.weight_scaling(2000), 1.0);
  EXPECT_DOUBLE_EQ(ramp.weight_scaling(2500), 0.5);
  EXPECT_DOUBLE_EQ(ramp.weight_scaling(2900), 0.1);
  EXPECT_DOUBLE_EQ(ramp.weight_scaling(3000), 0.0);
  ramp.scaled_weight = false;
  EXPECT_DOUBLE_EQ(ramp.weight_scaling(0), 0.0);
}

TEST(PackDeck, BadDepositionAndSolidFractionNameTheKey) {
  const auto message = [](const std::string& text) {
    return input_error_message([&] { parse_pack_deck(text, "d.toml"); });
  };
  const std::string base = read(deck_path("packing_tiny.toml"));
  EXPECT_NE(message(tiny_with("seed = 7\n", "seed = 7\ninitial_solid_fraction = 0.7\n"))
                .find("particles.initial_solid_fraction: must be in (0, 0.64] (random placement "
                      "cannot fill more), got 0.7"),
            std::string::npos);
  EXPECT_NE(message(tiny_with("seed = 7\n", "seed = 7\ninitial_solid_fraction = 0\n"))
                .find("particles.initial_solid_fraction: must be in (0, 0.64]"),
            std::string::npos);
  EXPECT_NE(message(base + "[deposition]\ncycles = 0\n")
                .find("deposition.cycles: must be at least 1, got 0"),
            std::string::npos);
  EXPECT_NE(message(base + "[deposition]\nlocal_damping = 0.3\n").find("deposition.cycles"),
            std::string::npos);
  EXPECT_NE(message(base + "[deposition]\ncycles = 100\nlocal_damping = 1.5\n")
                .find("deposition.local_damping: must be in [0, 1), got 1.5"),
            std::string::npos);
  EXPECT_NE(message(base + "[deposition]\ncycles = 100\nunload_cycles = 200\n")
                .find("deposition.unload_cycles: must be in [0, deposition.cycles = 100], got 200"),
            std::string::npos);
  EXPECT_NE(message(base + "[deposition]\ncycles = 1000\nunload_cycles = 150\n")
                .find("deposition.unload_cycles: must be a multiple of run.check_interval (100)"),
            std::string::npos);
  EXPECT_NE(message(base + "[deposition]\ncycles = 100\nweight = 1\n")
                .find("deposition.weight: unknown key"),
            std::string::npos);
  const std::string unscaled = tiny_with("density_scaling = true", "density_scaling = false") +
                               "[deposition]\ncycles = 100\n";
  EXPECT_NE(message(unscaled).find("deposition.scaled_weight: needs model.density_scaling = true"),
            std::string::npos);
  EXPECT_FALSE(
      parse_pack_deck(unscaled + "scaled_weight = false\n", "d.toml").deposition->scaled_weight);
  // 31566 mm3 of balls at 1 % over 0.06 x 0.06 m would need 0.88 m; the box is 0.08 m high.
  const PackDeck low =
      parse_pack_deck(tiny_with("seed = 7\n", "seed = 7\ninitial_solid_fraction = 0.01\n"), "d");
  const std::string m = input_error_message([&] { make_pack_particles(low); });
  EXPECT_NE(m.find("particles.initial_solid_fraction: 0.01 needs a region 0.8"), std::string::npos)
      << m;
}

// [[contact_law]]: a law per material pair with its own parameters (the contact-law registry's
// keys), bonding gaps for bonded laws, and every bad input named by its key.
TEST(PackDeck, ContactLawTablesSetPairLaws) {
  const std::string glue = "[[contact_law]]\nmaterials = [\"aggregate\", \"aggregate\"]\n"
                           "law = \"contact_bond\"\nnormal_stiffness = \"2e6 N/m\"\n"
                           "shear_stiffness = 1e6\nnormal_strength = \"5 N\"\n"
                           "shear_strength = 8.0\nbonding_gap = \"0.1 mm\"\n\n[run]\n";
  const PackDeck d = parse_pack_deck(tiny_with("[run]\n", glue), "d.toml");
  ASSERT_EQ(d.model.pair_laws.size(), 1u);
  const PairLaw& p = d.model.pair_laws.front();
  EXPECT_EQ(p.law, ContactLaw::ContactBond);
  EXPECT_EQ(p.material_a, 0);
  EXPECT_DOUBLE_EQ(p.bonding_gap, 1e-4);
  const auto* bond = std::get_if<ContactBondLaw::Pair>(&p.parameters);
  ASSERT_NE(bond, nullptr);
  EXPECT_DOUBLE_EQ(bond->normal_stiffness, 2e6);
  EXPECT_DOUBLE_EQ(bond->shear_strength, 8.0);
  EXPECT_EQ(d.model.law_between(0, 0), ContactLaw::ContactBond);
  EXPECT_EQ(d.model.law_between(0, 1), d.model.law); // the walls keep the model's law

  const auto message = [&](const std::string& from, const std::string& to) {
    std::string edited = glue;
    const auto at = edited.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    edited.replace(at, from.size(), to);
    return input_error_message([&] { parse_pack_deck(tiny_with("[run]\n", edited), "d.toml"); });
  };
  EXPECT_NE(message("\"contact_bond\"", "\"glue\"").find("contact_law[0].law"), std::string::npos);
  EXPECT_NE(message("\"aggregate\", \"aggregate\"", "\"aggregate\", \"mastic\"")
                .find("contact_law[0].materials: no [[material]] named 'mastic'"),
            std::string::npos);
  EXPECT_NE(message("\"aggregate\", \"aggregate\"", "\"aggregate\"")
                .find("contact_law[0].materials: expected two material names, got 1"),
            std::string::npos);
  EXPECT_NE(message("bonding_gap = \"0.1 mm\"", "bonding_gap = \"-0.1 mm\"")
                .find("contact_law[0].bonding_gap"),
            std::string::npos);
  EXPECT_NE(message("normal_stiffness = \"2e6 N/m\"", "normal_stiffness = -3")
                .find("contact_law[0].normal_stiffness"),
            std::string::npos);
  const std::string twice = glue.substr(0, glue.size() - 6) + glue;
  EXPECT_NE(input_error_message([&] {
              parse_pack_deck(tiny_with("[run]\n", twice), "d.toml");
            }).find("already has a [[contact_law]]"),
            std::string::npos);
  EXPECT_NE(input_error_message([] {
              parse_pack_deck(tiny_with("law = \"hertz_mindlin\"", "law = \"burgers\""), "d.toml");
            }).find("model.law: 'burgers' takes parameters of its own"),
            std::string::npos);
}

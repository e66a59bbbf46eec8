// Strength decks: the tiny deck reads back as written, and bad values are refused naming the key.
#include "host/lab/strength_deck.hpp"
#include "math/error.hpp"
#include "tests/lab/lab_fixture.hpp"

#include <gtest/gtest.h>

using namespace mixdem;

namespace {

void expect_refused(const std::string& from, const std::string& to, const std::string& key) {
  test::TempDir dir("strength_deck");
  const std::string text = test::regex_replaced(test::tiny_deck_text("strength_tiny"), from, to);
  ASSERT_TRUE(text != test::tiny_deck_text("strength_tiny")) << from;
  try {
    lab::load_strength_deck(test::write_deck(dir, text));
    ADD_FAILURE() << "accepted " << to;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(key), std::string::npos) << e.what();
  }
}

} // namespace

TEST(StrengthDeck, TheTinyDeckReadsBack) {
  test::TempDir dir("strength_deck_ok");
  const lab::StrengthDeck d =
      lab::load_strength_deck(test::write_deck(dir, test::tiny_deck_text("strength_tiny")));
  ASSERT_EQ(d.strength.rates_mm_min, (std::vector<double>{10.0, 100.0}));
  ASSERT_EQ(d.strength.temperatures.size(), 2u);
  const lab::MasticBond& hot = lab::bond_at(d.strength, (130.0 - 32.0) / 1.8 + 273.15, "t");
  EXPECT_DOUBLE_EQ(hot.bond.normal.maxwell_viscosity, 152788.745);
  EXPECT_DOUBLE_EQ(hot.bond.tensile_strength, 15.0);
  EXPECT_DOUBLE_EQ(hot.bond.max_plastic_displacement, 100e-6);
  EXPECT_DOUBLE_EQ(hot.bonding_gap, 0.3e-3);
  EXPECT_DOUBLE_EQ(d.strength.stop_fraction, 0.5); // seed 9.7.1: to 50 % of the peak
}

TEST(StrengthDeck, BadValuesAreRefusedNamingTheKey) {
  expect_refused("rates = \\[10, 100\\]", "rates = [10, 0]", "strength.rates");
  expect_refused("rates = \\[10, 100\\]", "rates = [-10]", "strength.rates");
  expect_refused("inertial_number = 2e-4", "inertial_number = 2e-3", "inertial_number");
  expect_refused("max_strain = 0.04", "max_strain = nan", "max_strain");
  expect_refused("law = \"burgers_softening\"", "law = \"burgers\"", "law");
  expect_refused("tensile_strength = \"15 N\"", "tensile_strength = \"-15 N\"", "tensile_strength");
  expect_refused("max_strain = 0.04", "max_strain = 0.04\nstop_fractoin = 0.4", "stop_fractoin");
  expect_refused("max_plastic_displacement = \"100 um\"\nbonding_gap = \"0.3 mm\"\n\n\\[output\\]",
                 "max_plastic_displacement = \"1 um\"\nbonding_gap = \"0.3 mm\"\n\n[output]",
                 "max_plastic_displacement");
}

TEST(StrengthDeck, ATemperatureWithoutABondIsNamed) {
  test::TempDir dir("strength_deck_t");
  const lab::StrengthDeck d =
      lab::load_strength_deck(test::write_deck(dir, test::tiny_deck_text("strength_tiny")));
  try {
    lab::bond_at(d.strength, (70.0 - 32.0) / 1.8 + 273.15, "--temperature");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--temperature"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("70F"), std::string::npos) << e.what();
  }
}

// The decks a user runs as shipped: C-1 (Table 9-2) at the seed's rates and temperatures.
TEST(StrengthDeck, TheShippedC1DecksLoad) {
  for (const char* name : {"strength_c1_small.toml", "strength_c1.toml"}) {
    const lab::StrengthDeck d =
        lab::load_strength_deck(std::string(MIXDEM_SOURCE_DIR) + "/inputs/dem/" + name);
    EXPECT_EQ(d.strength.rates_mm_min, lab::seed_rates_mm_min) << name;
    ASSERT_EQ(d.strength.temperatures.size(), 2u) << name;
    EXPECT_NEAR(d.strength.temperatures[1].temperature_k, (130.0 - 32.0) / 1.8 + 273.15, 1e-9);
  }
}

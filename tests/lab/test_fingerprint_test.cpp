// What changes a lab test's fingerprint (and so sets an earlier run's rows aside) and what a
// resumed run may change freely.
#include "host/lab/test_fingerprint.hpp"

#include "tests/lab/lab_fixture.hpp"

#include <gtest/gtest.h>

using namespace mixdem;

TEST(TestFingerprint, TitleOutputAndTheConditionListsMayChange) {
  const std::string base = test::tiny_deck_text();
  const std::string fp = lab::test_fingerprint(base, "");
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"title = \"Tiny dynamic modulus specimen\"", "title = \"another\""},
           {"directory = \"emod_tiny\"", "directory = \"elsewhere\""},
           {"frequencies = \\[\"10 Hz\"\\]", "frequencies = [\"10 Hz\", \"5 Hz\"]"},
           {"cycles = 4\n", "cycles = 4 # a comment\n"}}) {
    const std::string changed = test::regex_replaced(base, from, to);
    ASSERT_NE(changed, base) << from;
    EXPECT_EQ(lab::test_fingerprint(changed, ""), fp) << from;
  }
  const std::string strength = test::tiny_deck_text("strength_tiny");
  EXPECT_EQ(lab::test_fingerprint(
                test::regex_replaced(strength, "rates = \\[10, 100\\]", "rates = [10]"), ""),
            lab::test_fingerprint(strength, ""));
}

TEST(TestFingerprint, EveryKeyOfTheTestOrSpecimenChangesIt) {
  const std::string base = test::tiny_deck_text();
  const std::string fp = lab::test_fingerprint(base, "");
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"strain_amplitude = 100e-6", "strain_amplitude = 80e-6"},
           {"cycles = 4\n", "cycles = 5\n"},
           {"maxwell_normal_stiffness = 15108000", "maxwell_normal_stiffness = 15108001"},
           {"seed = 3", "seed = 4"},
           {"friction = 0.3", "friction = 0.31"}}) {
    const std::string changed = test::regex_replaced(base, from, to);
    ASSERT_NE(changed, base) << from;
    EXPECT_NE(lab::test_fingerprint(changed, ""), fp) << from;
  }
  const std::string strength = test::tiny_deck_text("strength_tiny");
  EXPECT_NE(
      lab::test_fingerprint(
          test::regex_replaced(strength, "inertial_number = 2e-4", "inertial_number = 1e-4"), ""),
      lab::test_fingerprint(strength, ""));
}

TEST(TestFingerprint, TheParametersFileCountsByItsContentNotItsPath) {
  test::TempDir dir("test_fingerprint_parameters");
  const std::string text = test::tiny_deck_text();
  const std::string a = dir.write("a.toml", "[[emod.temperature]]\ntemperature = \"70 F\"\n");
  const std::string b = dir.write("b.toml", "[[emod.temperature]]\ntemperature = \"70 F\"\n");
  const std::string c = dir.write("c.toml", "[[emod.temperature]]\ntemperature = \"40 F\"\n");
  const std::string with_a =
      test::regex_replaced(text, "\\[emod\\]\n", "[emod]\nparameters = \"a.toml\"\n");
  const std::string with_b =
      test::regex_replaced(text, "\\[emod\\]\n", "[emod]\nparameters = \"b.toml\"\n");
  ASSERT_NE(with_a, text);
  EXPECT_EQ(lab::test_fingerprint(with_a, a), lab::test_fingerprint(with_b, b));
  EXPECT_NE(lab::test_fingerprint(with_a, a), lab::test_fingerprint(with_a, c));
  EXPECT_NE(lab::test_fingerprint(with_a, a), lab::test_fingerprint(text, ""));
}

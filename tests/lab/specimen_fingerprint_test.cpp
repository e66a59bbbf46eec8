#include "host/lab/specimen_fingerprint.hpp"
#include "tests/lab/lab_fixture.hpp"

#include <gtest/gtest.h>

using namespace mixdem;

namespace {

// The tiny deck with one edit, which must change its text.
std::string edited(const std::string& pattern, const std::string& with) {
  const std::string deck = test::tiny_deck_text();
  std::string out = test::regex_replaced(deck, pattern, with);
  EXPECT_NE(out, deck) << pattern;
  return out;
}

} // namespace

TEST(SpecimenFingerprint, OnlyTheSpecimensOwnKeysCount) {
  const std::string deck = test::tiny_deck_text();
  const std::string base = lab::specimen_fingerprint(deck);
  // Comments, the title, the output folder and the test tables leave the specimen as it was.
  EXPECT_EQ(lab::specimen_fingerprint("# a note\n" + deck), base);
  EXPECT_EQ(lab::specimen_fingerprint(edited("title = \"[^\"]*\"", "title = \"another\"")), base);
  EXPECT_EQ(
      lab::specimen_fingerprint(edited("strain_amplitude = 100e-6", "strain_amplitude = 8e-5")),
      base);
  EXPECT_EQ(
      lab::specimen_fingerprint(edited("directory = \"emod_tiny\"", "directory = \"elsewhere\"")),
      base);
  // The clumps' seed, a material's modulus or the gradation make another specimen.
  EXPECT_NE(lab::specimen_fingerprint(edited("seed = 3", "seed = 4")), base);
  EXPECT_NE(lab::specimen_fingerprint(
                edited("young_modulus = \"0.3 GPa\"", "young_modulus = \"0.4 GPa\"")),
            base);
  EXPECT_NE(lab::specimen_fingerprint(edited("passing = \\[100, 40\\]", "passing = [100, 30]")),
            base);
}

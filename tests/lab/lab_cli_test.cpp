// The lab commands as a user runs them: bad input is exit 2 naming the key, with nothing written.
#include "tests/lab/lab_fixture.hpp"

#include <gtest/gtest.h>

using namespace mixdem;

using test::expect_refused;

TEST(LabCli, EmodRefusesBadConditionsBeforeAnythingRuns) {
  test::TempDir dir("lab_cli");
  const std::string deck = test::write_deck(dir, test::tiny_deck_text());
  const std::string out = dir.path() + "/out";
  const std::string base = "emod '" + deck + "' --output '" + out + "'";
  expect_refused(base + " --frequency 0Hz", "--frequency", out);
  expect_refused(base + " --frequency -5Hz", "--frequency", out);
  expect_refused(base + " --temperature 55F", "--temperature", out);
  expect_refused(base + " --temperature 70F,130F", "130F", out);
  expect_refused(base + " --temperature 70", "--temperature", out); // a unit is required
}

TEST(LabCli, SpecimenRefusesAMissingLibraryAndAnUnknownKey) {
  test::TempDir dir("lab_cli_specimen");
  const std::string out = dir.path() + "/out";
  const std::string missing = test::write_deck(
      dir, test::regex_replaced(test::tiny_deck_text(), "library = \"[^\"]*\"",
                                "library = \"" + dir.path() + "/none/library.toml\""));
  expect_refused("specimen '" + missing + "' --output '" + out + "'", "library.toml", out);
  const std::string unknown = test::write_deck(
      dir, test::regex_replaced(test::tiny_deck_text(), "seed = 3", "seed = 3\nsead = 4"));
  expect_refused("specimen '" + unknown + "' --output '" + out + "'", "sead", out);
}

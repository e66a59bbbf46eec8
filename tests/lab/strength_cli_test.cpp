// `mixdem strength` as a user runs it: bad conditions and a missing clump library are exit 2
// naming the key, with nothing written.
#include "tests/lab/lab_fixture.hpp"

#include <gtest/gtest.h>

using namespace mixdem;

using test::expect_refused;

TEST(StrengthCli, RefusesBadConditionsBeforeAnythingRuns) {
  test::TempDir dir("strength_cli");
  const std::string deck = test::write_deck(dir, test::tiny_deck_text("strength_tiny"));
  const std::string out = dir.path() + "/out";
  const std::string base = "strength '" + deck + "' --output '" + out + "'";
  expect_refused(base + " --rate 0", "--rate", out);
  expect_refused(base + " --rate 10,-50", "--rate", out);
  expect_refused(base + " --rate fast", "--rate", out);
  expect_refused(base + " --temperature 70F", "--temperature", out);
  expect_refused(base + " --temperature 100F,40F", "40F", out);
}

TEST(StrengthCli, RefusesAMissingClumpLibrary) {
  test::TempDir dir("strength_cli_library");
  const std::string out = dir.path() + "/out";
  const std::string deck = test::write_deck(
      dir, test::regex_replaced(test::tiny_deck_text("strength_tiny"), "library = \"[^\"]*\"",
                                "library = \"" + dir.path() + "/none/library.toml\""));
  expect_refused("strength '" + deck + "' --output '" + out + "' --rate 10", "library", out);
}

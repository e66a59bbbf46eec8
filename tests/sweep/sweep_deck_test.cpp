// Bad sweep decks are refused before any case runs: exit 2, one line naming the key, no output.
#include "host/sweep/sweep_deck.hpp"
#include "host/sweep/sweep_run.hpp"
#include "math/error.hpp"
#include "tests/support/run_mixdem.hpp"

#include <gtest/gtest.h>

using namespace mixdem;
using namespace mixdem::sweep;

namespace {
std::string base() {
  return "base = \"" + std::string(MIXDEM_SOURCE_DIR) + "/inputs/design/appendix_c.toml\"\n";
}

std::string deck_with(const std::string& sweep_extra, const std::string& axes) {
  return "[sweep]\ncommand = \"design\"\n" + base() + sweep_extra + axes;
}

void expect_refused(const std::string& text, const std::string& needle) {
  mixdem::test::TempDir dir("sweep_refused");
  const std::string deck = dir.write("sweep.toml", text);
  const mixdem::test::RunResult r =
      mixdem::test::run_mixdem("sweep '" + deck + "' --output '" + dir.file("out") + "'");
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.file("out"))) << "nothing is written";
}
} // namespace

TEST(SweepDeck, AxisOnAKeyTheBaseDeckLacks) {
  expect_refused(deck_with("", "[[axis]]\nkey = \"volumetrics.air_void\"\nvalues = [4]\n"),
                 "axis[0].key: the base deck");
}

TEST(SweepDeck, RangeWithNoValues) {
  expect_refused(deck_with("", "[[axis]]\nkey = \"volumetrics.air_voids\"\n"
                               "range = { from = 3, to = 5, count = 0 }\n"),
                 "axis[0].range.count: a range with 0 values has none to run");
}

TEST(SweepDeck, EmptyLatinHypercube) {
  expect_refused(deck_with("plan = \"latin-hypercube\"\nsamples = 0\n",
                           "[[axis]]\nkey = \"volumetrics.air_voids\"\n"
                           "range = { from = 3, to = 5 }\n"),
                 "sweep.samples: a Latin hypercube of 0 samples is empty");
}

TEST(SweepDeck, GradationAxisThatMakesEveryCaseInvalid) {
  // 4.75 mm passes 53 % in the base; every offset lands above the axis maximum of 40 %.
  expect_refused(deck_with("", "[[axis]]\ngradation = \"final.passing\"\nsieve = \"4.75 mm\"\n"
                               "offsets = [-5, 0, 5]\nmax = 40\n"),
                 "every one of the 3 cases is invalid");
}

TEST(SweepDeck, UnknownKeysAndEmptyListsAndNonNumbers) {
  expect_refused(
      deck_with("sample = 3\n", "[[axis]]\nkey = \"volumetrics.air_voids\"\nvalues = [4]\n"),
      "sweep.sample");
  expect_refused(deck_with("", "[[axis]]\nkey = \"volumetrics.air_voids\"\nvalues = []\n"),
                 "axis[0].values: is empty");
  expect_refused(deck_with("", "[[axis]]\nkey = \"binder.grade\"\nvalues = [4]\n"),
                 "is not a number");
  expect_refused(deck_with("", ""), "no [[axis]] given");
  expect_refused("[sweep]\ncommand = \"vma\"\n" + base() +
                     "[[axis]]\nkey = \"volumetrics.air_voids\"\nvalues = [4]\n",
                 "'vma' is not a deck command");
}

TEST(SweepDeck, LatinHypercubeOfRangesAndLists) {
  const SweepDeck d = parse_sweep_deck(
      deck_with("plan = \"latin-hypercube\"\nsamples = 5\nseed = 3\n",
                "[[axis]]\nkey = \"volumetrics.air_voids\"\nrange = { from = 3, to = 5 }\n"
                "[[axis]]\nkey = \"modulus.hirsch\"\nchoices = [\"field-virgin\", \"original\"]\n"),
      "lhs.toml", {"design"});
  const auto cases = plan_cases(d);
  ASSERT_EQ(cases.size(), 5u);
  for (const auto& c : cases) {
    EXPECT_GE(c[0].number, 3.0);
    EXPECT_LT(c[0].number, 5.0);
    EXPECT_TRUE(c[1].text == std::string("field-virgin") || c[1].text == std::string("original"));
  }
}

TEST(SweepDeck, BadOptionsAreRefusedBeforeAnything) {
  mixdem::test::TempDir dir("sweep_options");
  const std::string deck = dir.write(
      "sweep.toml", deck_with("", "[[axis]]\nkey = \"volumetrics.air_voids\"\nvalues = [4]\n"));
  for (const char* bad : {"--jobs 0", "--threads-per-rank -2"}) {
    const mixdem::test::RunResult r =
        mixdem::test::run_mixdem("sweep '" + deck + "' --output '" + dir.file("out") + "' " + bad);
    EXPECT_EQ(r.status, 2) << bad;
    EXPECT_NE(r.err.find(std::string(bad).substr(0, std::string(bad).find(' ')) + ": must be"),
              std::string::npos)
        << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir.file("out")));
  }
}

// A Latin hypercube of 1e9 samples ran on until killed; sizes are now bounded before any case.
TEST(SweepDeck, CaseCountsAreBounded) {
  const std::string air = "[[axis]]\nkey = \"volumetrics.air_voids\"\n";
  expect_refused(deck_with("plan = \"latin-hypercube\"\nsamples = 1000000000\n",
                           air + "range = { from = 3, to = 5 }\n"),
                 "sweep.samples: 1e+09 cases; at most 1e+06 with latin-hypercube");
  expect_refused(deck_with("", air + "range = { from = 3, to = 5, count = 1000001 }\n"),
                 "axis[0].range.count: 1000001 values; at most 1000000 an axis");
  // 1001 x 1000 = 1.001e6 factorial cases, one past the cases engine's limit.
  expect_refused(deck_with("", air + "range = { from = 3, to = 5, count = 1001 }\n" +
                                   "[[axis]]\nkey = \"volumetrics.pba\"\n"
                                   "range = { from = 0.5, to = 1.5, count = 1000 }\n"),
                 "1.001e+06 cases; at most 1e+06 with factorial and the cases engine");
}

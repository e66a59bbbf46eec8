// The one-at-a-time plan (the base point, then each axis's other levels alone), the per-level
// summary (mean, standard deviation, range over the cases sharing a level) and sweeps of several
// commands per case, checked against cases and figures written out by hand.
#include "host/sweep/level_summary.hpp"
#include "host/sweep/sweep_deck.hpp"
#include "math/error.hpp"
#include "tests/support/run_mixdem.hpp"

#include <gtest/gtest.h>

using namespace mixdem;
using namespace mixdem::sweep;

namespace {
std::string deck(const std::string& sweep_extra, const std::string& axes) {
  return "[sweep]\ncommand = \"design\"\nbase = \"" + std::string(MIXDEM_SOURCE_DIR) +
         "/inputs/design/appendix_c.toml\"\n" + sweep_extra + axes;
}

const std::string two_axes = "[[axis]]\nkey = \"volumetrics.air_voids\"\nvalues = [4, 3, 5]\n"
                             "[[axis]]\nkey = \"modulus.hirsch\"\n"
                             "choices = [\"field-virgin\", \"original\"]\n";

CaseRecord record(std::size_t index, std::vector<AxisValue> axes, std::vector<double> metrics) {
  CaseRecord r;
  r.index = index;
  r.axes = std::move(axes);
  for (double m : metrics)
    r.metrics.emplace_back(m);
  return r;
}
} // namespace

TEST(OneAtATime, BaseThenEachAxisAloneAtItsOtherLevels) {
  const SweepDeck d =
      parse_sweep_deck(deck("plan = \"one-at-a-time\"\n", two_axes), "oat.toml", {"design"});
  const auto cases = plan_cases(d);
  // 1 + (3 - 1) + (2 - 1) = 4, not the factorial's 6.
  ASSERT_EQ(cases.size(), 4u);
  const double air[] = {4, 3, 5, 4};
  const char* hirsch[] = {"field-virgin", "field-virgin", "field-virgin", "original"};
  for (std::size_t c = 0; c < 4; ++c) {
    EXPECT_EQ(cases[c][0].number, air[c]) << c;
    EXPECT_EQ(*cases[c][1].text, hirsch[c]) << c;
  }
  EXPECT_FALSE(one_at_a_time_axis(d.axes, 0));
  EXPECT_EQ(*one_at_a_time_axis(d.axes, 1), 0u);
  EXPECT_EQ(*one_at_a_time_axis(d.axes, 2), 0u);
  EXPECT_EQ(*one_at_a_time_axis(d.axes, 3), 1u);
}

TEST(OneAtATime, TheVectorisedEngineRefusesIt) {
  try {
    parse_sweep_deck(deck("plan = \"one-at-a-time\"\nengine = \"vectorised\"\n",
                          "[[axis]]\nkey = \"volumetrics.air_voids\"\nvalues = [4, 3]\n"),
                     "v.toml", {"design"});
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sweep.plan"), std::string::npos) << e.what();
  }
}

// Hand figures: air voids 4 holds cases 0 (metric 10) and 3 (metric 14): mean 12, standard
// deviation sqrt(((10 - 12)^2 + (14 - 12)^2) / 1) = 2.828427, range [10, 14]. One at a time,
// the hirsch axis's levels hold only the base point and case 3.
TEST(LevelSummary, MeanSpreadAndRangePerLevel) {
  SweepDeck d = parse_sweep_deck(deck("", two_axes), "f.toml", {"design"});
  d.metrics = {{"m", "/m"}};
  const AxisValue fv{0, "field-virgin"}, orig{0, "original"};
  const std::vector<CaseRecord> records{
      record(0, {{4, {}}, fv}, {10}), record(1, {{3, {}}, fv}, {20}),
      record(2, {{5, {}}, fv}, {30}), record(3, {{4, {}}, orig}, {14})};
  const nlohmann::json s = level_summary(d, records);
  const nlohmann::json& air = s["axes"][0]["levels"];
  ASSERT_EQ(air.size(), 3u);
  EXPECT_EQ(air[0]["level"], 4.0);
  EXPECT_EQ(air[0]["count"], 2);
  EXPECT_DOUBLE_EQ(air[0]["metrics"]["m"]["mean"].get<double>(), 12.0);
  EXPECT_NEAR(air[0]["metrics"]["m"]["std"].get<double>(), 2.8284271247, 1e-9);
  EXPECT_EQ(air[0]["metrics"]["m"]["least"], 10.0);
  EXPECT_EQ(air[0]["metrics"]["m"]["greatest"], 14.0);
  EXPECT_EQ(air[1]["metrics"]["m"]["std"], 0.0); // one case
  const nlohmann::json& hirsch = s["axes"][1]["levels"];
  EXPECT_EQ(hirsch[0]["level"], "field-virgin");
  EXPECT_EQ(hirsch[0]["count"], 3);
  EXPECT_DOUBLE_EQ(hirsch[0]["metrics"]["m"]["mean"].get<double>(), 20.0);

  d.plan = Plan::one_at_a_time;
  const nlohmann::json o = level_summary(d, records);
  EXPECT_EQ(o["axes"][1]["levels"][0]["count"], 1); // the base point only
  EXPECT_EQ(o["axes"][1]["levels"][1]["count"], 1);
  EXPECT_EQ(o["axes"][0]["levels"][0]["count"], 1); // case 3 varies the other axis
}

TEST(SeveralCommands, PointersNameTheCommandTheyRead) {
  const std::string axis = "[[axis]]\nkey = \"volumetrics.air_voids\"\nvalues = [4]\n";
  const SweepDeck d =
      parse_sweep_deck("[sweep]\ncommand = [\"design\", \"volumetrics\"]\nbase = \"" +
                           std::string(MIXDEM_SOURCE_DIR) + "/inputs/design/appendix_c.toml\"\n" +
                           "[sweep.metrics]\nvma = \"/design/vma_percent\"\n" + axis,
                       "two.toml", {"design", "volumetrics"});
  EXPECT_EQ(d.commands, (std::vector<std::string>{"design", "volumetrics"}));
  for (const std::string& bad :
       {std::string("[sweep.metrics]\nvma = \"/vma_percent\"\n"), std::string("")}) {
    try {
      parse_sweep_deck("[sweep]\ncommand = [\"design\", \"volumetrics\"]\nbase = \"" +
                           std::string(MIXDEM_SOURCE_DIR) + "/inputs/design/appendix_c.toml\"\n" +
                           bad + axis,
                       "bad.toml", {"design", "volumetrics"});
      ADD_FAILURE() << "accepted: " << bad;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("sweep.metrics"), std::string::npos) << e.what();
    }
  }
}

// Clump populations from a gradation and an AI distribution, using the stored library.
#include "host/shape/population.hpp"

#include "math/error.hpp"

#include <gtest/gtest.h>

using namespace mixdem::shape;

namespace {

const std::vector<LibraryTemplate>& library() {
  static const std::vector<LibraryTemplate> lib =
      read_library(std::string(MIXDEM_SOURCE_DIR) + "/inputs/clumps/library.toml");
  return lib;
}

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const mixdem::InputError& e) {
    return e.what();
  }
  return "no error";
}

const char* deck_text = R"(
[population]
seed = 11
box = ["40 mm", "40 mm", "60 mm"]
[[population.size]]
size = "9.5 mm"
count = 12
[[population.size]]
size = "4.75 mm"
count = 40
[population.angularity]
"375-450" = 0.1
"450-525" = 0.2
"525-600" = 0.4
"600-675" = 0.2
">675" = 0.1
)";

PopulationSpec spec_from(const std::string& text) {
  const auto deck = mixdem::io::parse_deck(text, "pop.toml");
  PopulationSpec s = read_population_spec(deck.table("population"));
  deck.finish();
  return s;
}

} // namespace

TEST(Population, ProportionsMustSumToOneAndNameTheKey) {
  std::string bad = deck_text;
  bad.replace(bad.find("\"525-600\" = 0.4"), 15, "\"525-600\" = 0.3");
  std::string m = error_of([&] { spec_from(bad); });
  EXPECT_NE(m.find("population.angularity: AI group proportions sum to 0.9"), std::string::npos)
      << m;
  EXPECT_NE(m.find("pop.toml"), std::string::npos) << m;
  std::string unknown = deck_text;
  unknown.replace(unknown.find("\">675\""), 6, "\"700+\"");
  m = error_of([&] { spec_from(unknown); });
  EXPECT_NE(m.find("population.angularity.700+: unknown AI group"), std::string::npos) << m;
  std::string negative = deck_text;
  negative.replace(negative.find("\"375-450\" = 0.1"), 15, "\"375-450\" = -0.1");
  m = error_of([&] { spec_from(negative); });
  EXPECT_NE(m.find("population.angularity.375-450"), std::string::npos) << m;
}

// Counts are bounded before anything is allocated (count = 1e12 ended in std::bad_alloc), and a
// negative seed is refused instead of wrapping to a huge unsigned one.
TEST(Population, CountsAreBoundedAndSeedsNotNegative) {
  std::string huge = deck_text;
  huge.replace(huge.find("count = 40"), 10, "count = 1000000000000");
  std::string m = error_of([&] { spec_from(huge); });
  EXPECT_NE(m.find("population.size[1].count: the population would hold more than 1000000 clumps"),
            std::string::npos)
      << m;
  std::string over = deck_text;
  over.replace(over.find("count = 40"), 10, "count = 999989");
  m = error_of([&] { spec_from(over); });
  EXPECT_NE(m.find("more than 1000000 clumps"), std::string::npos) << m;
  std::string at_limit = deck_text;
  at_limit.replace(at_limit.find("count = 40"), 10, "count = 999988");
  EXPECT_EQ(error_of([&] { spec_from(at_limit); }), "no error");
  std::string seed = deck_text;
  seed.replace(seed.find("seed = 11"), 9, "seed = -3");
  m = error_of([&] { spec_from(seed); });
  EXPECT_NE(m.find("population.seed: must not be negative, got -3"), std::string::npos) << m;
}

TEST(Population, OverlapFreeInsideTheBoxWithApportionedGroups) {
  const PopulationSpec spec = spec_from(deck_text);
  const Population p = generate_population(spec, library());
  ASSERT_EQ(p.clumps.size(), 52u);
  // 52 clumps at 0.1/0.2/0.4/0.2/0.1 -> 5.2, 10.4, 20.8, 10.4, 5.2: floors give 50, the two left
  // go to the largest remainders, 0.8 (525-600) and the first 0.4 (450-525; ties in group order).
  std::array<int, 5> per_group{};
  for (const ClumpInstance& c : p.clumps) {
    ++per_group[c.group];
    EXPECT_EQ(library()[c.template_index].group, c.group);
    EXPECT_NEAR(mixdem::math::norm(c.orientation), 1.0, 1e-12);
  }
  EXPECT_EQ(per_group, (std::array<int, 5>{5, 11, 21, 10, 5}));
  // Largest first, scaled to the sieve size of their class.
  EXPECT_NEAR(p.clumps.front().scale * library()[p.clumps.front().template_index].clump.sieve_size,
              0.0095, 1e-12);
  EXPECT_NEAR(p.clumps.back().scale * library()[p.clumps.back().template_index].clump.sieve_size,
              0.00475, 1e-12);
  // Brute force: no pebble of one clump overlaps a pebble of another; all inside the box.
  for (std::size_t a = 0; a < p.pebbles.size(); ++a) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(p.pebbles[a].centre[k] - p.pebbles[a].radius, spec.box_lo[k] - 1e-12);
      EXPECT_LE(p.pebbles[a].centre[k] + p.pebbles[a].radius, spec.box_hi[k] + 1e-12);
    }
    for (std::size_t b = a + 1; b < p.pebbles.size(); ++b) {
      if (p.owner[a] == p.owner[b]) continue;
      const double gap = mixdem::math::norm(p.pebbles[a].centre - p.pebbles[b].centre) -
                         p.pebbles[a].radius - p.pebbles[b].radius;
      ASSERT_GE(gap, 0.0) << "pebbles " << a << " and " << b;
    }
  }
  // World pebbles are the template moved by the instance's pose.
  const ClumpInstance& c = p.clumps[3];
  const Pebble& body = library()[c.template_index].clump.clump.pebbles[0];
  std::size_t first = 0;
  while (p.owner[first] != 3)
    ++first;
  const mixdem::math::Vec3 expected =
      c.position + c.scale * mixdem::math::rotate(c.orientation, body.centre);
  EXPECT_NEAR(mixdem::math::norm(p.pebbles[first].centre - expected), 0.0, 1e-15);
}

TEST(Population, SeededAndReproducible) {
  PopulationSpec spec = spec_from(deck_text);
  const Population a = generate_population(spec, library()),
                   b = generate_population(spec, library());
  EXPECT_EQ(clumps_csv(a, library()), clumps_csv(b, library()));
  EXPECT_EQ(pebbles_csv(a), pebbles_csv(b));
  spec.seed = 12;
  EXPECT_NE(clumps_csv(generate_population(spec, library()), library()), clumps_csv(a, library()));
}

TEST(Population, TooFullBoxIsAnInputError) {
  PopulationSpec spec = spec_from(deck_text);
  spec.box_hi = {0.02, 0.02, 0.02};
  spec.sizes = {{0.0095, 60}};
  spec.max_attempts = 200;
  const std::string m = error_of([&] { generate_population(spec, library()); });
  EXPECT_NE(m.find("found no overlap-free place"), std::string::npos) << m;
}

// `group = "..."` puts every clump in one AI group (what a sweep's choice axis sets); with an
// angularity table as well, or naming no group, it is refused naming the key.
TEST(Population, OneGroupByName) {
  std::string both = deck_text;
  both.insert(both.find("seed = 11\n"), "group = \"600-675\"\n");
  std::string one = both;
  one.erase(one.find("[population.angularity]"));
  const PopulationSpec s = spec_from(one);
  EXPECT_EQ(s.group_proportions, (std::array<double, 5>{0, 0, 0, 1, 0}));
  for (const ClumpInstance& c : generate_population(s, library()).clumps)
    EXPECT_EQ(library()[c.template_index].group, 3);
  EXPECT_NE(error_of([&] { spec_from(both); }).find("population.angularity: give either"),
            std::string::npos);
  std::string unknown = one;
  unknown.replace(unknown.find("600-675"), 7, "700+");
  EXPECT_NE(error_of([&] { spec_from(unknown); }).find("population.group: unknown AI group '700+'"),
            std::string::npos);
}

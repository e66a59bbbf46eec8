#include "host/lab/emod_deck.hpp"
#include "math/error.hpp"
#include "tests/lab/lab_fixture.hpp"

#include <gtest/gtest.h>

using namespace mixdem;

namespace {

// The tiny deck with `emod_keys` added to [emod] and its 10 Hz frequency list replaced.
lab::EmodDeck deck_with(const test::TempDir& dir, const std::string& emod_keys,
                        const std::string& frequencies = "[\"10 Hz\"]") {
  std::string text = test::regex_replaced(test::tiny_deck_text(), "side_material = \"membrane\"",
                                          "side_material = \"membrane\"\n" + emod_keys);
  text =
      test::regex_replaced(text, "frequencies = \\[\"10 Hz\"\\]", "frequencies = " + frequencies);
  return lab::load_emod_deck(test::write_deck(dir, text));
}

std::string refusal(const test::TempDir& dir, const std::string& emod_keys,
                    const std::string& frequencies = "[\"10 Hz\"]") {
  try {
    deck_with(dir, emod_keys, frequencies);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

} // namespace

TEST(EmodDeck, CycleCountsAreTheSeedsOrAashtoT342s) {
  test::TempDir dir("emod_deck_cycles");
  const lab::EmodDeck seed = deck_with(dir, "");
  // The tiny deck's own counts (cycles = 4, analysed_cycles = 2) at any frequency.
  EXPECT_EQ(lab::cycles_at(seed.emod, 7.0).cycles, 4);
  EXPECT_EQ(lab::cycles_at(seed.emod, 7.0).analysed, 2);
  const lab::EmodDeck t342 = deck_with(dir, "cycle_counts = \"aashto_t342\"");
  // AASHTO T 342 Table 2: 200 cycles at 25 and 10 Hz, 100 at 5 Hz, 20 at 1 Hz, 15 below.
  for (const auto& [f, n] :
       {std::pair{25.0, 200}, {10.0, 200}, {5.0, 100}, {1.0, 20}, {0.5, 15}, {0.1, 15}}) {
    EXPECT_EQ(lab::cycles_at(t342.emod, f).cycles, n) << f;
    EXPECT_EQ(lab::cycles_at(t342.emod, f).analysed, 5) << f;
  }
  EXPECT_THROW(lab::cycles_at(t342.emod, 2.0), InputError);
}

TEST(EmodDeck, BadCycleCountsAreRefusedNamingTheKey) {
  test::TempDir dir("emod_deck_bad_cycles");
  EXPECT_NE(refusal(dir, "cycle_counts = \"astm\"").find("cycle_counts"), std::string::npos);
  const std::string off_grid =
      refusal(dir, "cycle_counts = \"aashto_t342\"", "[\"10 Hz\", \"2 Hz\"]");
  EXPECT_NE(off_grid.find("emod.cycle_counts"), std::string::npos) << off_grid;
  EXPECT_NE(off_grid.find("2 Hz"), std::string::npos) << off_grid;
}

TEST(EmodDeck, TheTestsStepSafetyIsItsOwnAndBoundedNamingTheKey) {
  test::TempDir dir("emod_deck_step_safety");
  EXPECT_FALSE(deck_with(dir, "").emod.time_step_safety.has_value()); // the [model]'s then
  EXPECT_DOUBLE_EQ(*deck_with(dir, "time_step_safety = 0.4").emod.time_step_safety, 0.4);
  for (const char* bad : {"time_step_safety = 0.0", "time_step_safety = 1.5",
                          "time_step_safety = -0.2", "time_step_safety = nan"}) {
    const std::string why = refusal(dir, bad);
    EXPECT_NE(why.find("time_step_safety"), std::string::npos) << bad << ": " << why;
  }
}

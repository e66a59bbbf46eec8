#include "host/lab/loading_model.hpp"

#include "host/lab/emod_deck.hpp"
#include "host/lab/specimen_fingerprint.hpp"
#include "host/lab/specimen_run.hpp"
#include "math/error.hpp"
#include "tests/lab/lab_fixture.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

using namespace mixdem;

namespace {

dem::PairLaw law_between(int a, int b, dem::ContactLaw law) {
  dem::PairLaw p;
  p.material_a = a;
  p.material_b = b;
  p.law = law;
  return p;
}

// The specimen's law for the pair (a, b) in either order, or nullptr.
const dem::PairLaw* find(const dem::Model& m, int a, int b) {
  for (const dem::PairLaw& p : m.pair_laws)
    if ((p.material_a == a && p.material_b == b) || (p.material_a == b && p.material_b == a))
      return &p;
  return nullptr;
}

} // namespace

// Materials: 0 aggregate, 1 platen steel, 2 membrane. The specimen had laws for the aggregate
// pair and aggregate-steel (written steel first); the test replaces the aggregate pair's with the
// mastic and, when given, the aggregate-wall pairs' with the given ones, each pair once.
TEST(LoadingModel, TheMasticAndTheWallLawsReplaceTheSpecimensForTheirPairs) {
  dem::Model specimen;
  specimen.materials.resize(3);
  specimen.gravity = {0, 0, -9.81};
  specimen.local_damping = 0.7;
  specimen.pair_laws = {law_between(0, 0, dem::ContactLaw::HertzMindlin),
                        law_between(1, 0, dem::ContactLaw::HertzMindlin)};
  std::vector<dem::Wall> walls(4);
  for (dem::Wall& w : walls)
    w.velocity = {0, 0, 1};
  const dem::PairLaw mastic = law_between(2, 2, dem::ContactLaw::Burgers); // materials reset

  // Strength: the PFC linear springs for the walls (no wall law given) keep the specimen's pair.
  const dem::Model plain = lab::loading_model(specimen, 0, mastic, walls, 2, 40e9);
  ASSERT_EQ(plain.pair_laws.size(), 2u);
  ASSERT_NE(find(plain, 0, 0), nullptr);
  EXPECT_EQ(find(plain, 0, 0)->law, dem::ContactLaw::Burgers);
  EXPECT_EQ(find(plain, 0, 1)->law, dem::ContactLaw::HertzMindlin);
  EXPECT_EQ(plain.law, dem::ContactLaw::Linear);
  EXPECT_DOUBLE_EQ(plain.materials[0].young_modulus, 40e9);
  EXPECT_EQ(plain.gravity.z, 0.0);
  EXPECT_EQ(plain.local_damping, 0.0);
  for (std::size_t k = 0; k < walls.size(); ++k) {
    EXPECT_EQ(plain.walls[k].velocity.z, 0.0) << k;
    EXPECT_EQ(plain.walls[k].material, k >= lab::first_side_wall ? 2 : 0) << k;
  }

  // Emod: its wall laws for steel and membrane replace the specimen's aggregate-steel law.
  const dem::Model relaxed = lab::loading_model(
      specimen, 0, mastic, walls, 2, 40e9,
      {law_between(0, 1, dem::ContactLaw::Burgers), law_between(0, 2, dem::ContactLaw::Burgers)});
  ASSERT_EQ(relaxed.pair_laws.size(), 3u);
  for (int w : {0, 1, 2}) {
    ASSERT_NE(find(relaxed, 0, w), nullptr) << w;
    EXPECT_EQ(find(relaxed, 0, w)->law, dem::ContactLaw::Burgers) << w;
  }
}

// A saved specimen of other specimen keys is refused before anything is made or read; the
// fingerprint of the deck itself is accepted up to reading the checkpoint.
TEST(LoadingModel, ASavedSpecimenOfAnotherDeckIsRefused) {
  test::TempDir dir("loading_model_specimen");
  const std::string text = test::tiny_deck_text("strength_tiny");
  const lab::SpecimenDeck deck = lab::load_any_specimen_deck(test::write_deck(dir, text));
  const std::filesystem::path out = dir.path() + "/out";
  std::filesystem::create_directories(out / "specimen");
  const auto saved_by = [&](const std::string& deck_text) {
    std::ofstream(out / "specimen" / "results.json")
        << nlohmann::json{{"specimen_fingerprint", lab::specimen_fingerprint(deck_text)}}.dump();
  };
  saved_by(test::regex_replaced(text, "seed = [0-9]+", "seed = 99"));
  try {
    lab::test_specimen(deck, out);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("output.directory"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(out / "specimen" / "checkpoint.h5"));
  // The same keys pass the check (and then miss the checkpoint this test never wrote).
  saved_by(text);
  std::string what;
  try {
    lab::test_specimen(deck, out);
  } catch (const std::exception& e) {
    what = e.what();
  }
  EXPECT_EQ(what.find("was not made from this deck"), std::string::npos) << what;
}

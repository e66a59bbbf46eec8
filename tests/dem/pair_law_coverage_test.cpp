// A law with parameters of its own (Burger's, the bonded laws) must have them for every material
// pair a bed forms: a Model that names one as its default law, or a PairLaw without its Pair, is
// an InputError naming the field; pairs no ball forms (wall-wall) need no parameters.
#include "host/dem/simulation.hpp"
#include "math/error.hpp"

#include <gtest/gtest.h>

#include <string>

namespace mixdem::dem {
namespace {

// Two rock balls resting on a steel floor, touching each other: rock 0, steel 1, and a second
// steel (2) that only a wall has, so wall-wall pairs exist in the material table.
std::pair<Model, ParticleSet> two_balls_on_a_floor() {
  const auto material = [](const char* name, double young_modulus) {
    Material mat;
    mat.name = name;
    mat.young_modulus = young_modulus;
    return mat;
  };
  Model m;
  m.materials = {material("rock", 30e6), material("steel", 300e6), material("steel", 300e6)};
  m.local_damping = 0.7;
  m.domain_min = {-0.05, -0.05, -0.01};
  m.domain_max = {0.05, 0.05, 0.1};
  Wall floor;
  floor.normal = {0.0, 0.0, 1.0};
  floor.material = 1;
  Wall side = floor;
  side.point = {-0.04, 0.0, 0.0};
  side.normal = {1.0, 0.0, 0.0};
  side.material = 2;
  m.walls = {floor, side};
  ParticleSet p;
  p.add(1, {0.0, 0.0, 0.00499}, 0.005);
  p.add(2, {0.00999, 0.0, 0.00499}, 0.005);
  return {m, p};
}

BurgersLaw::Pair burgers() {
  BurgersLaw::Pair b;
  b.normal = {1.0e6, 2.0e4, 5.0e5, 1.0e4};
  b.shear = {4.0e5, 8.0e3, 2.0e5, 4.0e3};
  b.friction = 0.5;
  return b;
}

PairLaw pair_law(int a, int b, ContactLaw law, LawParameters parameters = {}) {
  PairLaw p;
  p.material_a = a;
  p.material_b = b;
  p.law = law;
  p.parameters = parameters;
  return p;
}

std::string field_of_refusal(const Model& model, const ParticleSet& particles) {
  try {
    Simulation sim(model, particles);
  } catch (const InputError& e) {
    return e.field() + ": " + e.what();
  }
  return "accepted";
}

TEST(PairLawCoverage, DefaultLawWithOwnParametersIsRefusedNamingModelLaw) {
  auto [model, particles] = two_balls_on_a_floor();
  model.law = ContactLaw::Burgers;
  const std::string refusal = field_of_refusal(model, particles);
  EXPECT_EQ(refusal.rfind("model.law: ", 0), 0u) << refusal;
  EXPECT_NE(refusal.find("burgers"), std::string::npos) << refusal;
  EXPECT_NE(refusal.find("0 'rock'"), std::string::npos) << refusal;
}

TEST(PairLawCoverage, BallWallPairWithoutParametersIsRefused) {
  auto [model, particles] = two_balls_on_a_floor();
  model.law = ContactLaw::Burgers;
  model.pair_laws = {pair_law(0, 0, ContactLaw::Burgers, burgers()),
                     pair_law(1, 0, ContactLaw::HertzMindlin)};
  const std::string refusal = field_of_refusal(model, particles); // steel 2 - rock has none
  EXPECT_EQ(refusal.rfind("model.law: ", 0), 0u) << refusal;
  EXPECT_NE(refusal.find("2 'steel'"), std::string::npos) << refusal;
}

TEST(PairLawCoverage, PairLawWithoutItsPairIsRefusedNamingIt) {
  auto [model, particles] = two_balls_on_a_floor();
  const PairLaw bond = pair_law(0, 0, ContactLaw::ContactBond); // parameters left monostate
  const PairLaw wrong = pair_law(0, 0, ContactLaw::ContactBond, burgers()); // another law's Pair
  for (const PairLaw& p : {bond, wrong}) {
    model.pair_laws = {pair_law(1, 0, ContactLaw::HertzMindlin), p};
    const std::string refusal = field_of_refusal(model, particles);
    EXPECT_EQ(refusal.rfind("pair_laws[1]: ", 0), 0u) << refusal;
    EXPECT_NE(refusal.find("contact_bond"), std::string::npos) << refusal;
  }
}

// Every pair a ball forms has Burger's parameters; the wall-wall pairs (1-1, 1-2, 2-2), a
// material nothing has (3) and model.law = burgers for them have none, and need none: the bed
// builds and runs.
TEST(PairLawCoverage, WallWallPairsNeedNoParameters) {
  auto [model, particles] = two_balls_on_a_floor();
  model.materials.push_back(model.materials[0]);
  model.law = ContactLaw::Burgers;
  for (int m : {0, 1, 2})
    model.pair_laws.push_back(pair_law(m, 0, ContactLaw::Burgers, burgers()));
  Simulation sim(model, particles);
  sim.cycle(20);
  EXPECT_EQ(sim.contact_count(), 3u); // ball-ball and both balls on the floor
}

} // namespace
} // namespace mixdem::dem

// The contact-law registry and the law-table reader: values, units, domains, and errors that
// name the key.
#include "host/contact/law_reader.hpp"
#include "tests/contact/burgers_table.hpp"

#include <gtest/gtest.h>

#include <string>

namespace mixdem::contact {
namespace {

toml::table parse(const std::string& text) {
  return toml::parse(text);
}

const std::string& burgers = testing::kBurgersTable;

// The message of the InputError `f` throws, or "" if it throws none.
template <class F> std::string error_of(F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(LawReader, ReadsBurgersNumbersAndUnitStrings) {
  const toml::table t = parse(burgers);
  const ContactLawSpec spec = read_contact_law(t, "materials.pair");
  ASSERT_EQ(spec.info->name, "burgers");
  const auto& p = std::get<dem::BurgersLaw::Pair>(spec.params);
  EXPECT_EQ(p.normal.maxwell_stiffness, 1.0e6);
  EXPECT_EQ(p.normal.maxwell_viscosity, 2.0e4);
  EXPECT_EQ(p.normal.kelvin_stiffness, 5.0e5);
  EXPECT_EQ(p.shear.kelvin_viscosity, 6.0e3);
  EXPECT_LT(p.friction, 0.0); // absent: no Coulomb cap
  EXPECT_EQ(p.tension, 1.0);
  EXPECT_FALSE(spec.info->acts_beyond_touch);
  EXPECT_EQ(spec.info->state_size, dem::BurgersLaw::state_size);
}

TEST(LawReader, ErrorsNameTheKey) {
  auto message = [](const std::string& text) {
    const toml::table t = parse(text);
    return error_of([&] { read_contact_law(t, "pairs.mastic"); });
  };
  EXPECT_NE(message("law = \"burger\"").find("pairs.mastic.law"), std::string::npos);
  EXPECT_NE(message("law = \"burger\"").find("known: linear | hertz_mindlin | burgers"),
            std::string::npos);
  std::string missing = burgers;
  missing.replace(missing.find("kelvin_shear_viscosity"), 22, "kelvin_shear_viscosit");
  EXPECT_NE(message(missing).find("pairs.mastic.kelvin_shear_viscosity"), std::string::npos);
  std::string negative = burgers;
  negative.replace(negative.find("1.0e6"), 5, "-1.0e6");
  const std::string n = message(negative);
  EXPECT_NE(n.find("pairs.mastic.maxwell_normal_stiffness"), std::string::npos) << n;
  EXPECT_NE(n.find("> 0"), std::string::npos) << n;
  // A key the law does not have is refused (the bare-table reader finishes the table).
  EXPECT_NE(message(burgers + "viscosity = 3\n").find("pairs.mastic.viscosity"), std::string::npos);
  // A wrong unit names the key too.
  std::string unit = burgers;
  unit.replace(unit.find("\"20 kN s/m\""), 11, "\"20 kPa\"");
  EXPECT_NE(message(unit).find("pairs.mastic.maxwell_normal_viscosity"), std::string::npos);
}

const std::string softening = R"(
law = "displacement_softening"
normal_stiffness = 1.0e6
shear_stiffness = 5.0e5
tensile_strength = 10.0
shear_strength = 20.0
max_plastic_displacement = 1.0e-4
)";

TEST(LawReader, BondedLawsCheckTheirCrossConditionsAndOptions) {
  const toml::table ok = parse(softening + "bonding_gap = \"0.1 mm\"\nafter_break = \"none\"\n");
  const ContactLawSpec spec = read_contact_law(ok, "p");
  EXPECT_TRUE(spec.info->acts_beyond_touch);
  EXPECT_DOUBLE_EQ(spec.bonding_gap, 1e-4);
  EXPECT_EQ(std::get<dem::DisplacementSofteningLaw::Pair>(spec.params).after_break,
            dem::kAfterBreakNone);
  auto message = [](const std::string& text) {
    const toml::table t = parse(text);
    return error_of([&] { read_contact_law(t, "p"); });
  };
  // U_pmax <= 0, and U_pmax inside the elastic reach 20 N / 5e5 N/m = 4e-5 m (snap-back).
  std::string zero = softening;
  zero.replace(zero.find("1.0e-4"), 6, "0.0");
  EXPECT_NE(message(zero).find("p.max_plastic_displacement"), std::string::npos);
  std::string snap = softening;
  snap.replace(snap.find("1.0e-4"), 6, "3.0e-5");
  EXPECT_NE(message(snap).find("snaps back"), std::string::npos);
  EXPECT_NE(message(softening + "bonding_gap = -1e-5\n").find("p.bonding_gap"), std::string::npos);
  EXPECT_NE(message(softening + "after_break = \"glue\"\n").find("p.after_break"),
            std::string::npos);
}

// Linear and Hertz-Mindlin keep taking their parameters from the materials unless the table
// gives young_modulus; then the Pair is the one the materials route would build.
TEST(LawReader, LinearAndHertzFromMaterialsOrFromTheTable) {
  const toml::table bare = parse("law = \"hertz_mindlin\"\n");
  EXPECT_TRUE(read_contact_law(bare, "p").from_materials);
  const toml::table given =
      parse("law = \"linear\"\nyoung_modulus = \"30 GPa\"\npoisson_ratio = 0.25\nfriction = 0.5\n");
  const ContactLawSpec spec = read_contact_law(given, "p");
  EXPECT_FALSE(spec.from_materials);
  dem::MaterialParams m;
  m.young_modulus = 30e9;
  m.poisson_ratio = 0.25;
  m.friction = 0.5;
  const auto expected = dem::LinearLaw::pair(m, m, false);
  const auto& p = std::get<dem::LinearLaw::Pair>(spec.params);
  EXPECT_EQ(p.young_a, expected.young_a);
  EXPECT_EQ(p.shear_ratio_b, expected.shear_ratio_b);
  EXPECT_EQ(p.friction, 0.5);
  // K^n + K^s for two 5 mm balls: 2 E R (1 + 2 (1 - nu) / (2 - nu)), eq. (4.7)-(4.8).
  EXPECT_NEAR(critical_stiffness(spec, 0.005, 0.005), 2.0 * 30e9 * 0.005 * (1.0 + 1.5 / 1.75),
              1e-3);
  const toml::table half = parse("law = \"linear\"\nfriction = 0.5\n");
  EXPECT_NE(error_of([&] { read_contact_law(half, "p"); }).find("p.friction"), std::string::npos);
}

// The registry's table order is the variant's, and its widths are the structs'.
TEST(LawRegistry, OrderAndWidthsMatchTheLawStructs) {
  const auto& laws = contact_laws();
  ASSERT_EQ(laws.size(), std::variant_size_v<LawParams>);
  const char* names[] = {
      "linear",       "hertz_mindlin", "burgers",          "displacement_softening",
      "contact_bond", "parallel_bond", "burgers_softening"};
  for (std::size_t i = 0; i < laws.size(); ++i) {
    EXPECT_EQ(laws[i].name, names[i]);
    EXPECT_EQ(find_contact_law(names[i]), &laws[i]);
  }
  EXPECT_EQ(find_contact_law("hertz"), nullptr);
  EXPECT_EQ(laws[3].state_size, 6);
  EXPECT_EQ(laws[4].state_size, 5);
  EXPECT_EQ(laws[5].state_size, 12);
  EXPECT_TRUE(laws[5].has_moment);
  EXPECT_FALSE(laws[4].has_moment);
  // broken_slot is where each bonded State stores its flag.
  auto slot_of = [](auto st) {
    using State = decltype(st);
    st.broken = 1.0;
    double row[State::size] = {};
    State::store(st, row);
    for (int s = 0; s < State::size; ++s)
      if (row[s] == 1.0) return s;
    return -1;
  };
  EXPECT_EQ(laws[3].broken_slot, slot_of(dem::DisplacementSofteningLaw::State{}));
  EXPECT_EQ(laws[4].broken_slot, slot_of(dem::ContactBondLaw::State{}));
  EXPECT_EQ(laws[5].broken_slot, slot_of(dem::ParallelBondLaw::State{}));
  EXPECT_EQ(laws[6].broken_slot, slot_of(dem::BurgersSofteningLaw::State{}));
  EXPECT_EQ(laws[6].state_size, 10);
  EXPECT_EQ(laws[2].broken_slot, -1);
  // Each law's table builds the variant alternative of its own index.
  const toml::table t = parse(burgers);
  EXPECT_EQ(read_contact_law(t, "p").params.index(), 2u);
}

// Burger's stable step: the viscous bound 2 / (K_m (1/C_m + 1/C_k)) of each direction, and
// the oscillator 2 sqrt(m / K_m) once a mass is given.
TEST(LawReader, BurgersStableStep) {
  const toml::table t = parse(burgers);
  const ContactLawSpec spec = read_contact_law(t, "p");
  const double normal = 2.0 / (1e6 * (1.0 / 2e4 + 1.0 / 1e4));
  const double shear = 2.0 / (6e5 * (1.0 / 1.5e4 + 1.0 / 6e3));
  EXPECT_DOUBLE_EQ(max_stable_step(spec, 0.002, 0.002, 0.0), std::fmin(normal, shear));
  EXPECT_DOUBLE_EQ(max_stable_step(spec, 0.002, 0.002, 1e-6), 2.0 * std::sqrt(1e-6 / (1e6 + 6e5)));
}

// Burger's-softening: the eight Burger's keys and the slider's; the snap-back check on the Maxwell
// springs (U_pmax > max(F_c) / min(K_m) = 20 N / 6e5 N/m = 3.3e-5 m), Burger's stable step.
TEST(LawReader, BurgersSofteningReadsBothPartsAndChecksSnapBack) {
  std::string text = burgers;
  text.replace(text.find("\"burgers\""), 9, "\"burgers_softening\"");
  const std::string slider = "tensile_strength = \"10 N\"\nshear_strength = 20\n";
  const toml::table t = parse(text + slider + "max_plastic_displacement = 1e-4\n");
  const ContactLawSpec spec = read_contact_law(t, "p");
  const auto& p = std::get<dem::BurgersSofteningLaw::Pair>(spec.params);
  EXPECT_DOUBLE_EQ(p.normal.maxwell_viscosity, 2e4);
  EXPECT_DOUBLE_EQ(p.shear.kelvin_viscosity, 6e3);
  EXPECT_DOUBLE_EQ(p.tensile_strength, 10.0);
  EXPECT_DOUBLE_EQ(p.max_plastic_displacement, 1e-4);
  const toml::table b = parse(burgers);
  EXPECT_DOUBLE_EQ(max_stable_step(spec, 0.002, 0.002, 0.0),
                   max_stable_step(read_contact_law(b, "p"), 0.002, 0.002, 0.0));
  const toml::table snap = parse(text + slider + "max_plastic_displacement = 3e-5\n");
  const std::string message = error_of([&] { read_contact_law(snap, "p"); });
  EXPECT_NE(message.find("p.max_plastic_displacement"), std::string::npos) << message;
  EXPECT_NE(message.find("maxwell_normal_stiffness"), std::string::npos) << message;
  const toml::table cap = parse(text + slider + "max_plastic_displacement = 1e-4\ntension = 0\n");
  EXPECT_NE(error_of([&] { read_contact_law(cap, "p"); }).find("tension"), std::string::npos);
}

} // namespace
} // namespace mixdem::contact

// The engine's laws and the contact-law registry (host/contact/law_registry.hpp) describe the same
// laws in the same order: names round-trip, and what the registry says of each law (state width,
// bonds, moment) is what its kernel struct does (contact/law_traits.hpp).
#include "host/contact/law_registry.hpp"
#include "host/dem/contact_law_registry.hpp"
#include "kokkos_kernels/contact/law_traits.hpp"
#include "math/error.hpp"

#include <gtest/gtest.h>

namespace mixdem::dem {
namespace {

template <class Law> void expect_registry_agrees(ContactLaw law) {
  const contact::LawInfo& info = contact::contact_laws().at(static_cast<std::size_t>(law));
  EXPECT_EQ(law_named(info.name), law);
  EXPECT_EQ(law_name(law), info.name);
  EXPECT_EQ(info.state_size, Law::state_size) << info.name;
  EXPECT_EQ(info.acts_beyond_touch, law_bonds<Law>) << info.name;
  EXPECT_EQ(info.has_moment, law_has_moment<Law>) << info.name;
}

TEST(LawRegistry, EngineLawsAndRegistryAgree) {
  EXPECT_EQ(contact::contact_laws().size(), 7u);
  expect_registry_agrees<LinearLaw>(ContactLaw::Linear);
  expect_registry_agrees<HertzMindlinLaw>(ContactLaw::HertzMindlin);
  expect_registry_agrees<BurgersLaw>(ContactLaw::Burgers);
  expect_registry_agrees<DisplacementSofteningLaw>(ContactLaw::DisplacementSoftening);
  expect_registry_agrees<ContactBondLaw>(ContactLaw::ContactBond);
  expect_registry_agrees<ParallelBondLaw>(ContactLaw::ParallelBond);
  expect_registry_agrees<BurgersSofteningLaw>(ContactLaw::BurgersSoftening);
  EXPECT_FALSE(law_named("hertz").has_value());
}

// A pair law's own parameters survive the doubles a checkpoint keeps them as.
TEST(LawRegistry, ParametersRoundTripThroughDoubles) {
  BurgersLaw::Pair b;
  b.normal = {1e6, 2e4, 5e5, 1e4};
  b.shear = {4e5, 8e3, 2e5, 4e3};
  b.friction = 0.4;
  const std::vector<double> v = parameter_doubles(b);
  ASSERT_EQ(v.size(), sizeof(BurgersLaw::Pair) / sizeof(double));
  const LawParameters back = parameters_from_doubles(ContactLaw::Burgers, v.data(),
                                                     static_cast<std::int64_t>(v.size()), "test");
  const auto* p = std::get_if<BurgersLaw::Pair>(&back);
  ASSERT_NE(p, nullptr);
  EXPECT_EQ(p->shear.kelvin_viscosity, 4e3);
  EXPECT_EQ(p->friction, 0.4);
  EXPECT_TRUE(parameter_doubles(std::monostate{}).empty());
  EXPECT_THROW(parameters_from_doubles(ContactLaw::ContactBond, v.data(),
                                       static_cast<std::int64_t>(v.size()), "test"),
               InputError);
}

} // namespace
} // namespace mixdem::dem

#pragma once
// The parameters of every contact law the engine knows, as one std::variant over the laws' Pair
// types, in the order of the registry (law_registry.hpp). LawFor<Pair>::type names the law.
#include "kokkos_kernels/contact/burgers_law.hpp"
#include "kokkos_kernels/contact/burgers_softening_law.hpp"
#include "kokkos_kernels/contact/contact_bond_law.hpp"
#include "kokkos_kernels/contact/displacement_softening_law.hpp"
#include "kokkos_kernels/contact/hertz_mindlin_law.hpp"
#include "kokkos_kernels/contact/linear_law.hpp"
#include "kokkos_kernels/contact/parallel_bond_law.hpp"

#include <variant>

namespace mixdem::contact {

using LawParams =
    std::variant<dem::LinearLaw::Pair, dem::HertzMindlinLaw::Pair, dem::BurgersLaw::Pair,
                 dem::DisplacementSofteningLaw::Pair, dem::ContactBondLaw::Pair,
                 dem::ParallelBondLaw::Pair, dem::BurgersSofteningLaw::Pair>;

template <class Pair> struct LawFor;
template <> struct LawFor<dem::LinearLaw::Pair> { using type = dem::LinearLaw; };
template <> struct LawFor<dem::HertzMindlinLaw::Pair> { using type = dem::HertzMindlinLaw; };
template <> struct LawFor<dem::BurgersLaw::Pair> { using type = dem::BurgersLaw; };
template <> struct LawFor<dem::DisplacementSofteningLaw::Pair> {
  using type = dem::DisplacementSofteningLaw;
};
template <> struct LawFor<dem::ContactBondLaw::Pair> { using type = dem::ContactBondLaw; };
template <> struct LawFor<dem::ParallelBondLaw::Pair> { using type = dem::ParallelBondLaw; };
template <> struct LawFor<dem::BurgersSofteningLaw::Pair> {
  using type = dem::BurgersSofteningLaw;
};

} // namespace mixdem::contact

#pragma once
// Table 10-2's parameter sets for the seed's mixtures G-1 and G-2, with the readings of
// docs/seed-notes.md (alpha from phi, the isotropic surface, w1 on the IDT's tensile axis: the
// compression tests set DamageAxis::loading); inputs/rutting/g1.toml and g2.toml
// carry the same numbers for the CLI. Used by the tests and benchmarks as a known material.
#include "host/constitutive/parameters.hpp"

namespace mixdem::constitutive {

enum class SeedMixture { g1, g2 };
ModelParameters table_10_2(SeedMixture mixture);

} // namespace mixdem::constitutive

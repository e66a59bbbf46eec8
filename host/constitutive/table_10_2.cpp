#include "host/constitutive/table_10_2.hpp"

namespace mixdem::constitutive {

ModelParameters table_10_2(SeedMixture mixture) {
  ModelParameters p;
  p.surface = {1e6, 0.5}; // c = 1000 kPa, phi = 0.500 rad for both
  if (mixture == SeedMixture::g1) {
    p.elastic = {0.40, 2.2e5, -0.154, 101325};
    p.anisotropy = {0.5, 20, 18, 17, false};
    p.viscoplastic = {4e-6, 0.60, 1e7, 1.0, 0.2196};
    p.damage = {0, 1.15, 0.3, 0, 0.1, 0.3, DamageAxis::tensile};
  } else {
    p.elastic = {0.38, 1.0e4, -0.170, 101325};
    p.anisotropy = {0.5, 20, 20.4, 15, false};
    p.viscoplastic = {8e-9, 0.10, 2e7, 1.0, 0.2196};
    p.damage = {0, 3.0, 0.8, 0, 0.2, 0.7, DamageAxis::tensile};
  }
  return p;
}

} // namespace mixdem::constitutive

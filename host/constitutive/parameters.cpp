#include "host/constitutive/parameters.hpp"

#include "math/error.hpp"

#include <fmt/format.h>

#include <cmath>

namespace mixdem::constitutive {
namespace {

void require(bool ok, const std::string& key, double value, const char* domain) {
  if (!ok || !std::isfinite(value))
    throw InputError(key, fmt::format("{} is out of its domain: must be {}", value, domain));
}

} // namespace

DamageAxis damage_axis_from_name(const std::string& name) {
  for (DamageAxis a : {DamageAxis::loading, DamageAxis::tensile})
    if (name == damage_axis_name(a)) return a;
  throw InputError("damage.w1_axis", fmt::format("unknown axis '{}' (loading, tensile)", name));
}

const char* damage_axis_name(DamageAxis a) {
  return a == DamageAxis::tensile ? "tensile" : "loading";
}

void validate(const ModelParameters& p) {
  const double pi = std::acos(-1.0);
  const ElasticParameters& e = p.elastic;
  require(e.modulus_number > 0, "elastic.modulus_number", e.modulus_number, "> 0");
  require(e.poisson > -1 && e.poisson < 0.5, "elastic.poisson", e.poisson, "in (-1, 0.5)");
  // E grows as |sigma|^(2 lambda) at large stress: from lambda = 0.5 on, the secant law
  // sigma = E(sigma) eps (10.42) no longer gives one stress for each strain.
  require(e.lambda < 0.5, "elastic.lambda", e.lambda, "< 0.5");
  require(e.atmospheric_pa > 0, "elastic.atmospheric_pressure", e.atmospheric_pa, "> 0");
  require(p.surface.cohesion_pa > 0, "surface.cohesion", p.surface.cohesion_pa, "> 0");
  require(p.surface.friction_rad >= 0 && p.surface.friction_rad < pi / 2, "surface.friction_angle",
          p.surface.friction_rad, "in [0, pi/2) rad");
  if (p.surface.friction_rad == 0 && e.lambda < 0)
    throw InputError(
        "elastic.lambda",
        fmt::format("{} < 0 needs friction_angle_rad > 0: the modulus (10.13) is taken "
                    "on the stress shifted by c cot(phi), and without the shift a "
                    "negative lambda makes it infinite at zero stress",
                    e.lambda));
  const AnisotropyParameters& a = p.anisotropy;
  require(a.delta >= 0 && a.delta < 1, "anisotropy.delta", a.delta, "in [0, 1)");
  for (const auto& [key, v] : {std::pair{"anisotropy.xi", a.xi}, std::pair{"anisotropy.mu", a.mu},
                               std::pair{"anisotropy.zeta", a.zeta}})
    require(std::isfinite(v), key, v, "finite");
  if (a.in_loading_surface && p.surface.friction_rad == 0)
    throw InputError("anisotropy.in_loading_surface",
                     "the fabric-weighted surface (10.34) needs friction_angle > 0 (at phi = 0 the "
                     "E-M-N surface is its von Mises limit)");
  const ViscoplasticParameters& v = p.viscoplastic;
  require(v.eta > 0, "viscoplastic.eta", v.eta, "> 0");
  require(v.m > 0, "viscoplastic.m", v.m, "> 0");
  require(v.x > 0, "viscoplastic.x", v.x, "> 0");
  require(v.l > 0, "viscoplastic.l", v.l, "> 0");
  require(std::isfinite(v.alpha), "viscoplastic.alpha", v.alpha, "finite");
  const DamageParameters& d = p.damage;
  require(d.d11 >= 0 && d.d11 < 1, "damage.d11", d.d11, "in [0, 1)");
  require(d.d21 >= 0 && d.d21 < 1, "damage.d21", d.d21, "in [0, 1)");
  require(d.d12 >= 0, "damage.d12", d.d12, ">= 0");
  require(d.d22 >= 0, "damage.d22", d.d22, ">= 0");
  require(d.d13 > 0, "damage.d13", d.d13, "> 0");
  require(d.d23 > 0, "damage.d23", d.d23, "> 0");
}

} // namespace mixdem::constitutive

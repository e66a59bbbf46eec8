#include "host/contact/law_registry.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <initializer_list>
#include <utility>

namespace mixdem::contact {

namespace {

using math::units::Dimension;
using D = Domain;

// The parameters every bonded law has: friction of the contact a break leaves, what it leaves,
// and the gap within which the setup bonds two balls.
void add_bond_keys(std::vector<LawParameter>& p) {
  p.push_back({"friction", Dimension::Dimensionless, "-", D::non_negative, 0.0,
               "Coulomb friction of the contact left after the break"});
  p.push_back({"after_break", Dimension::Dimensionless, "-", D::after_break,
               dem::kAfterBreakFrictional,
               "what a broken bond leaves: \"frictional\" (PFC's slip contact) or \"none\""});
  p.push_back({"bonding_gap", Dimension::Length, "m", D::non_negative, 0.0,
               "balls closer than this gap are bonded at setup"});
}

std::vector<LawParameter> material_keys() {
  return {
      {"young_modulus", Dimension::Pressure, "Pa", D::positive, std::nullopt,
       "Young's modulus of both entities (absent: from the materials)", true},
      {"poisson_ratio", Dimension::Dimensionless, "-", D::fraction, 0.25, "Poisson's ratio"},
      {"friction", Dimension::Dimensionless, "-", D::non_negative, 0.5, "Coulomb friction"},
      {"normal_damping", Dimension::Dimensionless, "-", D::non_negative, 0.0,
       "normal dashpot, fraction of critical"},
      {"shear_damping", Dimension::Dimensionless, "-", D::non_negative, 0.0,
       "shear dashpot, fraction of critical"},
  };
}

dem::MaterialParams material(const ParameterValues& v) {
  dem::MaterialParams m;
  m.young_modulus = v.at("young_modulus");
  m.poisson_ratio = v.at("poisson_ratio");
  m.shear_modulus = m.young_modulus / (2.0 * (1.0 + m.poisson_ratio));
  m.friction = v.at("friction");
  m.normal_damping = v.at("normal_damping");
  m.shear_damping = v.at("shear_damping");
  return m;
}

LawParams build_linear(const ParameterValues& v, const io::DeckTable&) {
  if (!v.count("young_modulus")) return dem::LinearLaw::Pair{};
  const dem::MaterialParams m = material(v);
  return dem::LinearLaw::pair(m, m, false);
}

LawParams build_hertz(const ParameterValues& v, const io::DeckTable&) {
  if (!v.count("young_modulus")) return dem::HertzMindlinLaw::Pair{};
  const dem::MaterialParams m = material(v);
  return dem::HertzMindlinLaw::pair(m, m, false);
}

// Table 9-1's eight parameters into the normal and shear elements.
void read_burgers_elements(const ParameterValues& v, dem::BurgersElement& normal,
                           dem::BurgersElement& shear) {
  for (auto [e, d] : {std::pair{&normal, "normal"}, std::pair{&shear, "shear"}}) {
    e->maxwell_stiffness = v.at(fmt::format("maxwell_{}_stiffness", d));
    e->maxwell_viscosity = v.at(fmt::format("maxwell_{}_viscosity", d));
    e->kelvin_stiffness = v.at(fmt::format("kelvin_{}_stiffness", d));
    e->kelvin_viscosity = v.at(fmt::format("kelvin_{}_viscosity", d));
  }
}

LawParams build_burgers(const ParameterValues& v, const io::DeckTable&) {
  dem::BurgersLaw::Pair p;
  read_burgers_elements(v, p.normal, p.shear);
  const auto friction = v.find("friction");
  p.friction = friction == v.end() ? -1.0 : friction->second;
  p.tension = v.at("tension");
  return p;
}

// A Pair whose fields are set from the values of these keys.
template <class Pair>
Pair fill(const ParameterValues& v,
          std::initializer_list<std::pair<const char*, double Pair::*>> fields) {
  Pair p;
  for (const auto& [key, field] : fields)
    p.*field = v.at(key);
  return p;
}

// The softening branch must fall more slowly than the elastic one rises (no snap-back), see
// displacement_softening_law.hpp: U_pmax > max(F_c^n, F_c^s) / min(K^n, K^s).
template <class Pair>
void check_no_snap_back(const Pair& p, double kn, double ks, const char* stiffness_keys,
                        const io::DeckTable& t) {
  const double elastic_reach = std::max(p.tensile_strength, p.shear_strength) / std::min(kn, ks);
  if (!(p.max_plastic_displacement > elastic_reach))
    throw t.error("max_plastic_displacement",
                  fmt::format("{:g} m must exceed max(tensile_strength, shear_strength) / "
                              "min({}) = {:g} m, or the softening branch snaps back",
                              p.max_plastic_displacement, stiffness_keys, elastic_reach));
}

LawParams build_softening(const ParameterValues& v, const io::DeckTable& t) {
  using P = dem::DisplacementSofteningLaw::Pair;
  const P p = fill<P>(v, {{"normal_stiffness", &P::normal_stiffness},
                          {"shear_stiffness", &P::shear_stiffness},
                          {"tensile_strength", &P::tensile_strength},
                          {"shear_strength", &P::shear_strength},
                          {"friction", &P::friction},
                          {"max_plastic_displacement", &P::max_plastic_displacement},
                          {"after_break", &P::after_break}});
  check_no_snap_back(p, p.normal_stiffness, p.shear_stiffness, "normal_stiffness, shear_stiffness",
                     t);
  return p;
}

LawParams build_burgers_softening(const ParameterValues& v, const io::DeckTable& t) {
  using P = dem::BurgersSofteningLaw::Pair;
  P p = fill<P>(v, {{"tensile_strength", &P::tensile_strength},
                    {"shear_strength", &P::shear_strength},
                    {"friction", &P::friction},
                    {"max_plastic_displacement", &P::max_plastic_displacement},
                    {"after_break", &P::after_break}});
  read_burgers_elements(v, p.normal, p.shear);
  // The Maxwell springs bound the step's tangent stiffness 1 / C from above.
  check_no_snap_back(p, p.normal.maxwell_stiffness, p.shear.maxwell_stiffness,
                     "maxwell_normal_stiffness, maxwell_shear_stiffness", t);
  return p;
}

LawParams build_contact_bond(const ParameterValues& v, const io::DeckTable&) {
  using P = dem::ContactBondLaw::Pair;
  return fill<P>(v, {{"normal_stiffness", &P::normal_stiffness},
                     {"shear_stiffness", &P::shear_stiffness},
                     {"normal_strength", &P::normal_strength},
                     {"shear_strength", &P::shear_strength},
                     {"friction", &P::friction},
                     {"after_break", &P::after_break}});
}

LawParams build_parallel_bond(const ParameterValues& v, const io::DeckTable&) {
  using P = dem::ParallelBondLaw::Pair;
  return fill<P>(v, {{"normal_stiffness", &P::normal_stiffness},
                     {"shear_stiffness", &P::shear_stiffness},
                     {"friction", &P::friction},
                     {"bond_normal_stiffness", &P::bond_normal_stiffness},
                     {"bond_shear_stiffness", &P::bond_shear_stiffness},
                     {"bond_radius_multiplier", &P::bond_radius_multiplier},
                     {"bond_tensile_strength", &P::bond_tensile_strength},
                     {"bond_shear_strength", &P::bond_shear_strength},
                     {"after_break", &P::after_break}});
}

std::vector<LawParameter> burgers_keys() {
  // Table 9-1's eight parameters, in the names of the deck example.
  return {
      {"maxwell_normal_stiffness", Dimension::Stiffness, "N/m", D::positive, std::nullopt,
       "K_mn, Maxwell spring, normal"},
      {"maxwell_normal_viscosity", Dimension::Viscosity, "N s/m", D::positive, std::nullopt,
       "C_mn, Maxwell dashpot, normal"},
      {"kelvin_normal_stiffness", Dimension::Stiffness, "N/m", D::positive, std::nullopt,
       "K_kn, Kelvin spring, normal"},
      {"kelvin_normal_viscosity", Dimension::Viscosity, "N s/m", D::positive, std::nullopt,
       "C_kn, Kelvin dashpot, normal"},
      {"maxwell_shear_stiffness", Dimension::Stiffness, "N/m", D::positive, std::nullopt,
       "K_ms, Maxwell spring, shear"},
      {"maxwell_shear_viscosity", Dimension::Viscosity, "N s/m", D::positive, std::nullopt,
       "C_ms, Maxwell dashpot, shear"},
      {"kelvin_shear_stiffness", Dimension::Stiffness, "N/m", D::positive, std::nullopt,
       "K_ks, Kelvin spring, shear"},
      {"kelvin_shear_viscosity", Dimension::Viscosity, "N s/m", D::positive, std::nullopt,
       "C_ks, Kelvin dashpot, shear"},
      {"friction", Dimension::Dimensionless, "-", D::non_negative, std::nullopt,
       "Coulomb cap mu |F^n| of the shear force (absent: no cap)", true},
      {"tension", Dimension::Dimensionless, "-", D::flag, 1.0,
       "whether the normal force may pull while the balls overlap (PFC's Mt = 0)"},
  };
}

std::vector<LawInfo> make_registry() {
  std::vector<LawInfo> laws;
  laws.push_back({"linear", "seed 4.4.2-4.4.3, eqs. 4.5-4.11", material_keys(),
                  dem::LinearLaw::state_size, false, false, -1, true,
                  "2 sqrt(m / k) on K^n = 2 E R (host/dem/contact_stiffness.hpp)",
                  "elastic energy 1/2 F^2 / k; slip and dashpot work by difference", build_linear});
  laws.push_back({"hertz_mindlin", "seed 4.4.2, PFC simplified Hertz-Mindlin", material_keys(),
                  dem::HertzMindlinLaw::state_size, false, false, -1, true,
                  "Rayleigh time pi R sqrt(rho / G) / (0.1631 nu + 0.8766)",
                  "elastic energy 2/5 F U^n (normal); slip and dashpot work by difference",
                  build_hertz});
  laws.push_back({"burgers", "seed 4.4.5, eqs. 4.22-4.38; Table 9-1", burgers_keys(),
                  dem::BurgersLaw::state_size, false, false, -1, false,
                  "2 sqrt(m / K_m) on the larger Maxwell stiffness, and 2 / (K_m (1/C_m + "
                  "1/C_k)) per direction (eq. 4.36 rings beyond it)",
                  "springs store 1/2 F^2 / K_m + 1/2 K_k u_k^2; the dashpots dissipate the rest "
                  "of the work",
                  build_burgers});
  std::vector<LawParameter> softening = {
      {"normal_stiffness", Dimension::Stiffness, "N/m", D::positive, std::nullopt, "K^n"},
      {"shear_stiffness", Dimension::Stiffness, "N/m", D::positive, std::nullopt, "K^s"},
      {"tensile_strength", Dimension::Force, "N", D::positive, std::nullopt, "F_c^n, eq. 9.10"},
      {"shear_strength", Dimension::Force, "N", D::positive, std::nullopt,
       "F_c^s, eqs. 9.10, 9.15"},
      {"max_plastic_displacement", Dimension::Length, "m", D::positive, std::nullopt,
       "U_pmax: the strength is zero there, eq. 9.16"},
  };
  add_bond_keys(softening);
  softening[5].meaning = "mu of the slip rule (eq. 9.15) and of the contact left after the break";
  laws.push_back({"displacement_softening", "seed 9.7.2, eqs. 9.10-9.16", softening,
                  dem::DisplacementSofteningLaw::state_size, true, false, 5, false,
                  "2 sqrt(m / (K^n + K^s))",
                  "elastic energy 1/2 F^2 / K; plastic work by difference", build_softening});
  std::vector<LawParameter> bond = {
      {"normal_stiffness", Dimension::Stiffness, "N/m", D::positive, std::nullopt, "K^n"},
      {"shear_stiffness", Dimension::Stiffness, "N/m", D::positive, std::nullopt, "K^s"},
      {"normal_strength", Dimension::Force, "N", D::positive, std::nullopt,
       "tensile force that breaks the bond"},
      {"shear_strength", Dimension::Force, "N", D::positive, std::nullopt,
       "shear force that breaks the bond"},
  };
  add_bond_keys(bond);
  laws.push_back({"contact_bond", "seed 4.4.4.1", bond, dem::ContactBondLaw::state_size, true,
                  false, 4, false, "2 sqrt(m / (K^n + K^s))",
                  "elastic energy 1/2 F^2 / K; what a break releases by difference",
                  build_contact_bond});
  std::vector<LawParameter> parallel = {
      {"normal_stiffness", Dimension::Stiffness, "N/m", D::non_negative, 0.0,
       "point contact K^n in parallel with the bond"},
      {"shear_stiffness", Dimension::Stiffness, "N/m", D::non_negative, 0.0, "point contact K^s"},
      {"bond_normal_stiffness", Dimension::StiffnessPerArea, "Pa/m", D::positive, std::nullopt,
       "bond k^n per unit area"},
      {"bond_shear_stiffness", Dimension::StiffnessPerArea, "Pa/m", D::positive, std::nullopt,
       "bond k^s per unit area"},
      {"bond_radius_multiplier", Dimension::Dimensionless, "-", D::positive, 1.0,
       "lambda: bond radius lambda min(R_A, R_B)"},
      {"bond_tensile_strength", Dimension::Pressure, "Pa", D::positive, std::nullopt,
       "sigma_c against the peripheral normal stress"},
      {"bond_shear_strength", Dimension::Pressure, "Pa", D::positive, std::nullopt,
       "tau_c against the peripheral shear stress"},
  };
  add_bond_keys(parallel);
  parallel[7].meaning = "Coulomb friction of the point contact";
  laws.push_back({"parallel_bond", "seed 4.4.4.2", parallel, dem::ParallelBondLaw::state_size, true,
                  true, 11, false,
                  "2 sqrt(m / (K^n + K^s + (k^n + k^s) A)); rotation: sqrt(I / (k^n I_bond))",
                  "bond strain energy 1/2 (F^2 / (k A) + M^2 / (k I)); released at a break",
                  build_parallel_bond});
  // Burger's in series with the softening slider: Table 9-1's eight keys, the strengths.
  std::vector<LawParameter> burgers_softening = burgers_keys();
  burgers_softening.resize(8); // no Coulomb cap or tension flag: the slider limits both
  for (std::size_t k = 2; k < 5; ++k)
    burgers_softening.push_back(softening[k]);
  add_bond_keys(burgers_softening);
  burgers_softening[11].meaning = softening[5].meaning;
  laws.push_back({"burgers_softening",
                  "seed 4.4.5 (eq. 4.36) in series with 9.7.2 (eqs. 9.10-9.16)", burgers_softening,
                  dem::BurgersSofteningLaw::state_size, true, false, 9, false,
                  "as burgers: 2 sqrt(m / K_m) and 2 / (K_m (1/C_m + 1/C_k)) per direction",
                  "springs store 1/2 F^2 / K_m + 1/2 K_k u_k^2; dashpot and plastic work by "
                  "difference",
                  build_burgers_softening});
  return laws;
}

} // namespace

const std::vector<LawInfo>& contact_laws() {
  static const std::vector<LawInfo> laws = make_registry();
  return laws;
}

const LawInfo* find_contact_law(std::string_view name) {
  for (const LawInfo& law : contact_laws())
    if (law.name == name) return &law;
  return nullptr;
}

std::string contact_law_names() {
  std::string out;
  for (const LawInfo& law : contact_laws())
    out += (out.empty() ? "" : " | ") + std::string(law.name);
  return out;
}

} // namespace mixdem::contact

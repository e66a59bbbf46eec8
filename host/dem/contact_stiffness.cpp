#include "host/dem/contact_stiffness.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>
#include <variant>

namespace mixdem::dem {

MaterialParams material_params(const Material& m) {
  MaterialParams p;
  p.young_modulus = m.young_modulus;
  p.poisson_ratio = m.poisson_ratio;
  p.shear_modulus = m.young_modulus / (2.0 * (1.0 + m.poisson_ratio));
  p.friction = m.friction;
  p.normal_damping = m.normal_damping_ratio;
  p.shear_damping = m.shear_damping_ratio;
  return p;
}

double ball_critical_time_step(ContactLaw law, const Material& m, double r,
                               double stiffest_wall_modulus, double stiffest_wall_poisson) {
  const double pi = 3.14159265358979323846;
  if (law == ContactLaw::HertzMindlin) {
    const double g = m.young_modulus / (2.0 * (1.0 + m.poisson_ratio));
    return pi * r * std::sqrt(m.density / g) / (0.1631 * m.poisson_ratio + 0.8766);
  }
  const double mass = m.density * 4.0 / 3.0 * pi * r * r * r;
  const double kb = 4.0 * m.young_modulus * r; // entity stiffness, see linear_law.hpp
  const double ratio_b = 2.0 * (1.0 - m.poisson_ratio) / (2.0 - m.poisson_ratio);
  double kn = 0.5 * kb, ks = 0.5 * kb * ratio_b;
  if (stiffest_wall_modulus > 0.0) {
    const double kw = 4.0 * stiffest_wall_modulus * r;
    const double ratio_w = 2.0 * (1.0 - stiffest_wall_poisson) / (2.0 - stiffest_wall_poisson);
    kn = std::max(kn, kb * kw / (kb + kw));
    ks = std::max(ks, kb * ratio_b * kw * ratio_w / (kb * ratio_b + kw * ratio_w));
  }
  const double inertia = 0.4 * mass * r * r;
  return std::min(std::sqrt(mass / kn), std::sqrt(inertia / (ks * r * r)));
}

namespace {

// A law with its own parameters: the oscillator bound sqrt(m / k) on its critical stiffness
// between two balls of radius r, and for a parallel bond its rotational counterpart on the
// bond's bending stiffness k^n I; Burger's adds the viscous bound of its central-difference update
// (BurgersLaw::max_stable_step).
double own_parameters_step(const LawParameters& parameters, const Material& m, double r) {
  const double pi = 3.14159265358979323846;
  const double mass = m.density * 4.0 / 3.0 * pi * r * r * r;
  const double inertia = 0.4 * mass * r * r;
  return std::visit(
      [&](const auto& p) {
        using Pair = std::decay_t<decltype(p)>;
        if constexpr (std::is_same_v<Pair, std::monostate> ||
                      std::is_same_v<Pair, LinearLaw::Pair> ||
                      std::is_same_v<Pair, HertzMindlinLaw::Pair>) {
          return std::numeric_limits<double>::infinity(); // the materials' step (the caller)
        } else {
          double dt = std::numeric_limits<double>::infinity();
          const auto oscillator = [&](auto law) {
            using Law = decltype(law);
            const double k = Law::critical_stiffness(p, r, r);
            if (k > 0.0) dt = std::min(dt, std::sqrt(mass / k));
          };
          if constexpr (std::is_same_v<Pair, BurgersLaw::Pair>) {
            oscillator(BurgersLaw{});
            dt = std::min(dt, BurgersLaw::max_stable_step(p, 0.0));
          } else if constexpr (std::is_same_v<Pair, BurgersSofteningLaw::Pair>) {
            oscillator(BurgersSofteningLaw{});
            dt = std::min(dt, BurgersLaw::max_stable_step(BurgersSofteningLaw::burgers(p), 0.0));
          } else if constexpr (std::is_same_v<Pair, DisplacementSofteningLaw::Pair>) {
            oscillator(DisplacementSofteningLaw{});
          } else if constexpr (std::is_same_v<Pair, ContactBondLaw::Pair>) {
            oscillator(ContactBondLaw{});
          } else {
            oscillator(ParallelBondLaw{});
            const double rb = ParallelBondLaw::bond_radius(p, r, r);
            const double bending = p.bond_normal_stiffness * 0.25 * pi * rb * rb * rb * rb;
            if (bending > 0.0) dt = std::min(dt, std::sqrt(inertia / bending));
          }
          return dt;
        }
      },
      parameters);
}

} // namespace

double ball_critical_time_step(const Model& model, int material, double r,
                               double stiffest_wall_modulus, double stiffest_wall_poisson) {
  const Material& m = model.materials[material];
  double dt = std::numeric_limits<double>::infinity();
  for (std::size_t other = 0; other < model.materials.size(); ++other) {
    const PairLaw* p = model.pair_law_between(material, static_cast<int>(other));
    // Linear and Hertz-Mindlin: the materials' step (seed 4.1) even where a law table sets
    // their stiffness; the laws with parameters of their own: their own bound.
    const ContactLaw law = p ? p->law : model.law;
    const bool own = law != ContactLaw::Linear && law != ContactLaw::HertzMindlin;
    // Without a pair law no ball or wall of `other` meets this ball: Simulation checked that
    // every pair that forms has its parameters (require_pair_law_parameters).
    if (own && !p) continue;
    dt = std::min(
        dt, own ? own_parameters_step(p->parameters, m, r)
                : ball_critical_time_step(law, m, r, stiffest_wall_modulus, stiffest_wall_poisson));
  }
  return dt;
}

} // namespace mixdem::dem

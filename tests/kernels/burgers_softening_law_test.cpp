// Burger's element in series with the displacement-softening slider (burgers_softening_law.hpp)
// against closed forms. With a Kelvin element a million times stiffer than the Maxwell spring
// (its share of the displacement ~1e-6), a bond pulled open at constant speed v is a Maxwell
// element: F = C_m v (1 - exp(-t K_m / C_m)) below the strength. Past F_c^n the force is the
// softened strength F_c (1 - U_p / U_pmax) (eq. 9.16), and U_p follows from the Maxwell element's
// share of the displacement, v t = U_p + F / K_m + int F / C_m dt:
//   dU_p/dt (1 - F_c / (K_m U_pmax)) = v - F_c / C_m + F_c U_p / (C_m U_pmax),
// a linear ODE, U_p(t') = (a / b) (exp(b t' / c) - 1) with a = v - F_c / C_m,
// b = F_c / (C_m U_pmax), c = 1 - F_c / (K_m U_pmax), t' from the yield. A bond pulled slowly
// (C_m v < F_c) never yields: the rate effect of the strength test. The trapezoidal update's
// error is O((dt / tau)^2) = 1e-8 at dt = tau / 1e4; tolerances 1e-4 of F_c leave room.
#include "kokkos_kernels/contact/burgers_softening_law.hpp"
#include "tests/kernels/single_contact.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mixdem::dem {
namespace {

using testing::SingleContact;
using Law = BurgersSofteningLaw;

constexpr double km = 1.0e6, cm = 1.0e3; // tau = C_m / K_m = 1 ms
constexpr double tau = cm / km;

Law::Pair pair() {
  Law::Pair p;
  for (BurgersElement* e : {&p.normal, &p.shear}) {
    e->maxwell_stiffness = km;
    e->maxwell_viscosity = cm;
    e->kelvin_stiffness = 1e6 * km;
    e->kelvin_viscosity = 1e6 * km * 1e-7; // Kelvin time 1e-7 s: at equilibrium every step
  }
  p.tensile_strength = 10.0;
  p.shear_strength = 20.0;
  p.friction = 0.4;
  p.max_plastic_displacement = 1.0e-4;
  return p;
}

SingleContact contact() {
  SingleContact c;
  c.dt = tau * 1e-4;
  return c;
}

TEST(BurgersSofteningLaw, SlowPullCreepsBelowTheStrengthAsAMaxwellElement) {
  const Law::Pair p = pair();
  SingleContact c = contact();
  Law::State st;
  const double v = 0.5 * p.tensile_strength / cm; // C_m v = F_c / 2
  for (int n = 1; n <= 100000; ++n) {             // 10 tau
    const ContactForce out = Law::update(st, c.step(-v * c.dt, 0.0), p);
    const double t = n * c.dt;
    if (n % 1000 == 0)
      ASSERT_NEAR(-out.normal, cm * v * (1.0 - std::exp(-t / tau)), 1e-4 * p.tensile_strength) << t;
  }
  EXPECT_EQ(st.plastic_displacement, 0.0);
  EXPECT_EQ(st.broken, 0.0);
}

TEST(BurgersSofteningLaw, FastPullYieldsSoftensAndBreaksAsTheClosedFormSays) {
  const Law::Pair p = pair();
  SingleContact c = contact();
  Law::State st;
  const double fc = p.tensile_strength, umax = p.max_plastic_displacement;
  const double v = 2.0 * fc / cm; // C_m v = 2 F_c
  const double t_yield = -tau * std::log(1.0 - fc / (cm * v));
  const double a = v - fc / cm, b = fc / (cm * umax), cc = 1.0 - fc / (km * umax);
  const double t_break = t_yield + cc / b * std::log(1.0 + b * umax / a);
  double peak = 0.0;
  for (int n = 1; n <= 200000; ++n) {
    const ContactForce out = Law::update(st, c.step(-v * c.dt, 0.0), p);
    const double t = n * c.dt, f = -out.normal;
    peak = std::fmax(peak, f);
    if (st.broken != 0.0) {
      EXPECT_NEAR(t, t_break, 2.0 * c.dt + 1e-4 * t_break);
      // The peak step already softens by at most one step's displacement over U_pmax.
      EXPECT_NEAR(peak, fc, fc * v * c.dt / umax);
      EXPECT_EQ(Law::update(st, c.step(-v * c.dt, 0.0), p).normal, 0.0); // at a gap
      return;
    }
    if (n % 500 != 0) continue;
    if (t < t_yield - c.dt) {
      ASSERT_NEAR(f, cm * v * (1.0 - std::exp(-t / tau)), 1e-4 * fc) << t;
      ASSERT_EQ(st.plastic_displacement, 0.0) << t;
    } else if (t > t_yield + c.dt) {
      const double up = a / b * (std::exp(b * (t - t_yield) / cc) - 1.0);
      ASSERT_NEAR(st.plastic_displacement, up, 1e-4 * umax) << t;
      ASSERT_NEAR(f, fc * (1.0 - st.plastic_displacement / umax), 1e-9 * fc) << t;
    }
  }
  ADD_FAILURE() << "never broke";
}

// Below the strength the law is the Burger's law, step for step, in both directions.
TEST(BurgersSofteningLaw, BelowTheStrengthItIsTheBurgersLaw) {
  Law::Pair p = pair();
  p.normal.kelvin_stiffness = 3e5, p.normal.kelvin_viscosity = 50.0;
  p.shear.kelvin_stiffness = 2e5, p.shear.kelvin_viscosity = 40.0;
  BurgersLaw::Pair q = Law::burgers(p);
  SingleContact c1 = contact(), c2 = contact();
  Law::State s1;
  BurgersLaw::State s2;
  for (int n = 1; n <= 20000; ++n) {
    const double t = n * c1.dt;
    const double dn = 1e-9 * std::cos(3000.0 * t), ds = 0.7e-9 * std::sin(2000.0 * t);
    const ContactForce f1 = Law::update(s1, c1.step(dn, ds), p);
    const ContactForce f2 = BurgersLaw::update(s2, c2.step(dn, ds), q);
    ASSERT_LT(math::norm(f1.force), p.tensile_strength);
    ASSERT_NEAR(f1.normal, f2.normal, 1e-12) << t;
    ASSERT_NEAR(f1.force.x, f2.force.x, 1e-12) << t;
  }
  EXPECT_EQ(s1.plastic_displacement, 0.0);
}

// The stiffness the law reports (which contact-based density scaling sums per ball) is the
// step's tangent in both directions, 1 / C_n + 1 / C_s, with the compliance of eq. (4.37) over A:
// C = 1 / K_m + dt / (2 C_m) + dt / (2 C_k + K_k dt).
TEST(BurgersSofteningLaw, ReportedStiffnessIsTheStepsTangentInBothDirections) {
  Law::Pair p = pair();
  p.normal.kelvin_stiffness = 3e5, p.normal.kelvin_viscosity = 50.0;
  p.shear.kelvin_stiffness = 2e5, p.shear.kelvin_viscosity = 40.0;
  p.shear.maxwell_stiffness = 0.5 * km;
  SingleContact c = contact();
  const auto tangent = [&](const BurgersElement& e) {
    return 1.0 / (1.0 / e.maxwell_stiffness + c.dt / (2.0 * e.maxwell_viscosity) +
                  c.dt / (2.0 * e.kelvin_viscosity + e.kelvin_stiffness * c.dt));
  };
  Law::State s;
  const ContactForce f = Law::update(s, c.step(1e-9, 0.5e-9), p);
  ASSERT_LT(math::norm(f.force), p.tensile_strength); // below the strength: no return
  EXPECT_NEAR(f.stiffness / (tangent(p.normal) + tangent(p.shear)), 1.0, 1e-12);
}

// The return on the step's tangent 1 / C (not the Maxwell spring K_m): the Burger's element then
// carries exactly the elastic share of each increment, du - dU_p along the flow, so a bare
// Burger's element (eqs. 4.25, 4.36) driven by that share reproduces the bond's force, step by
// step, while it softens. A Kelvin dashpot with dt / (2 C_k) = 1 / K_m and h = K_k dt / (2 C_k)
// = 1 makes the tangent 2 / (3 / K_m + dt / C_m) = 0.67 K_m, so a return on K_m misses by a third
// of every plastic step. Tolerance 1e-9 of F_c: the identity is exact up to rounding.
TEST(BurgersSofteningLaw, SofteningReturnsOnTheStepTangentInTensionAndInShear) {
  Law::Pair p = pair();
  const double dt = contact().dt;
  for (BurgersElement* e : {&p.normal, &p.shear}) {
    e->kelvin_viscosity = 0.5 * km * dt;
    e->kelvin_stiffness = km;
  }
  const BurgersStep sn = burgers_step(p.normal, dt), ss = burgers_step(p.shear, dt);
  ASSERT_LT(sn.a * sn.inverse_ca, 0.7 * km); // the tangent is far from K_m
  for (const bool shear : {false, true}) {
    SingleContact c = contact();
    Law::State st;
    const BurgersStep& s = shear ? ss : sn;
    double uk = 0.0, g = 0.0; // the bare element, "+" convention: tension pulls g < 0
    const double v = 2.0 * (shear ? p.shear_strength : p.tensile_strength) / cm; // C_m v = 2 F_c
    int softening_steps = 0;
    for (int n = 1; n <= 200000 && st.broken == 0.0; ++n) {
      const double up_before = st.plastic_displacement;
      const ContactForce out = shear ? Law::update(st, c.step(0.0, v * c.dt), p)
                                     : Law::update(st, c.step(-v * c.dt, 0.0), p);
      if (st.broken != 0.0) break;
      // The elastic share: the pull (or slide) less the plastic flow along it.
      const double du = (shear ? v * c.dt : -v * c.dt) +
                        (shear ? -1.0 : 1.0) * (st.plastic_displacement - up_before);
      const double g_new = burgers_force(s, du, uk, g);
      uk = kelvin_displacement(s, uk, g_new, g);
      g = g_new;
      const double carried = shear ? -st.shear_force.x : out.normal;
      ASSERT_NEAR(carried, g, 1e-9 * p.tensile_strength) << (shear ? "shear " : "normal ") << n;
      if (st.plastic_displacement > up_before) ++softening_steps;
    }
    EXPECT_GT(softening_steps, 100) << shear;
    EXPECT_NE(st.broken, 0.0) << shear;
  }
}

// A contact made after setup (start_unbonded) is a mastic film: pressed, the Burger's element
// step for step; pulled apart, no tension, and stress-free again once the balls part; slid,
// Coulomb's mu F_n on the film's force.
TEST(BurgersSofteningLaw, AContactMadeAfterSetupIsAFilmWithoutTension) {
  const Law::Pair p = pair();
  double row[Law::state_size];
  Law::start_unbonded(row, p);
  Law::State st = Law::load(row);
  EXPECT_FALSE(Law::holds(st, p));
  BurgersLaw::State reference;
  SingleContact c1 = contact(), c2 = contact();
  const double v = 0.5 * p.tensile_strength / cm;
  for (int n = 1; n <= 20000; ++n) {
    const double fn = Law::update(st, c1.step(v * c1.dt, 0.0), p).normal;
    ASSERT_NEAR(fn, BurgersLaw::update(reference, c2.step(v * c2.dt, 0.0), Law::burgers(p)).normal,
                1e-12)
        << n;
  }
  const double pressed = st.normal_force;
  EXPECT_GT(pressed, 0.0);
  double slid = 0.0;
  for (int n = 0; n < 2000; ++n) { // a slide at the film's creeping force
    const ContactForce out = Law::update(st, c1.step(0.0, 10.0 * v * c1.dt), p);
    slid = math::norm(out.force - out.normal * math::Vec3{0, 0, 1});
    ASSERT_LE(slid, p.friction * out.normal * (1.0 + 1e-12)) << n;
  }
  EXPECT_NEAR(slid, p.friction * st.normal_force, 1e-9 * pressed); // it slides
  for (int n = 0; n < 40000; ++n) // pulled apart at the same speed, past the first touch
    ASSERT_GE(Law::update(st, c1.step(-v * c1.dt, 0.0), p).normal, 0.0) << n;
  EXPECT_LT(c1.overlap, 0.0);
  EXPECT_EQ(st.normal_force, 0.0);
  EXPECT_EQ(st.kelvin_normal, 0.0);
  EXPECT_EQ(st.broken, Law::film);
}

} // namespace
} // namespace mixdem::dem

#pragma once
// A Burger's element (burgers_law.hpp, seed 4.4.5) in series with the displacement-softening
// slider of seed 9.7.2 (displacement_softening_law.hpp, eqs. 9.10-9.16): the mastic bond of the
// strength test. The seed pairs the softening bond with linear springs, which gives a strength
// independent of the loading rate; its own finding (9.7.5) is that the strength rises with the
// rate, and more at the higher temperature, which is the binder's viscosity. Here the elastic
// part of (9.12) is the Burger's element: each step the trial force follows the central-difference
// update (4.36) of the displacement increment; above the softened strength it returns radially
// as in the softening law, on the step's tangent stiffness 1 / C (the Burger's force is linear
// in the increment with that slope, so the return is exact for the discrete update); the Kelvin
// displacement then follows from the force carried (4.25), as under the Burger's Coulomb cap.
// A contact loaded slowly creeps through the Maxwell dashpot and carries about C_m v: it reaches
// the strength only when C_m v approaches F_c, so the peak of a specimen rises with the rate.
//
// Bonded from setup (a zeroed row: stress-free) within the pair's bonding gap, holding in tension
// at a gap, until U_p reaches U_pmax; then broken_bond.hpp's slip contact on the Maxwell springs.
// A contact made after setup is aggregates meeting through the mastic without a bond: a mastic
// film, the Burger's element in compression with Coulomb shear on it and no tension, stress-free
// from its first touch and again after every separation. As the slip contact instead (linear
// springs K_m, no viscosity) the contacts a compressed specimen gains form an elastic skeleton
// that carries a rising load past ~5 % strain (docs/virtual-lab.md, "Post-peak").
#include "kokkos_kernels/contact/broken_bond.hpp"
#include "kokkos_kernels/contact/burgers_law.hpp"
#include "kokkos_kernels/contact/displacement_softening_law.hpp"

namespace mixdem::dem {

struct BurgersSofteningLaw {
  struct Pair {
    BurgersElement normal, shear;                        // the Burger's element, per direction
    double tensile_strength = 0.0, shear_strength = 0.0; // F_c^n, F_c^s, N
    double friction = 0.0;                               // mu of (9.15) and after the break
    double max_plastic_displacement = 0.0;               // U_pmax, m
    double after_break = kAfterBreakFrictional;
  };
  struct State {
    double kelvin_normal = 0.0;        // Kelvin displacement u_k, m ("+": compression)
    double normal_force = 0.0;         // N, positive in compression
    math::Vec3 kelvin_shear;           // Kelvin shear displacement of b relative to a, m
    math::Vec3 shear_force;            // on b, N
    double plastic_displacement = 0.0; // U_p, m
    double broken = 0.0;
    static constexpr int size = 10;
    MIXDEM_HOST_DEVICE static State load(const double* s) {
      return {s[0], s[1], {s[2], s[3], s[4]}, {s[5], s[6], s[7]}, s[8], s[9]};
    }
    MIXDEM_HOST_DEVICE static void store(const State& st, double* s) {
      s[0] = st.kelvin_normal;
      s[1] = st.normal_force;
      for (int c = 0; c < 3; ++c) {
        s[2 + c] = st.kelvin_shear[c];
        s[5 + c] = st.shear_force[c];
      }
      s[8] = st.plastic_displacement;
      s[9] = st.broken;
    }
  };
  static constexpr int state_size = State::size;
  static constexpr double film = 2.0; // State::broken of a contact made after setup

  // Bonds made at setup start stress-free; contacts made later are films (above).
  static constexpr bool bonds = true;
  MIXDEM_HOST_DEVICE static bool holds(const State& st, const Pair&) { return st.broken == 0.0; }
  MIXDEM_HOST_DEVICE static void start_bonded(double* row, const Pair&, const ContactKinematics&) {
    store(State{}, row);
  }
  MIXDEM_HOST_DEVICE static void start_unbonded(double* row, const Pair&) {
    State st;
    st.broken = film;
    store(st, row);
  }
  MIXDEM_HOST_DEVICE static State load(const double* s) { return State::load(s); }
  MIXDEM_HOST_DEVICE static void store(const State& st, double* s) { State::store(st, s); }

  // The Burger's element alone (no cap), for its step bounds.
  static BurgersLaw::Pair burgers(const Pair& p) {
    BurgersLaw::Pair b;
    b.normal = p.normal;
    b.shear = p.shear;
    return b;
  }
  static double critical_stiffness(const Pair& p, double ra, double rb) {
    return BurgersLaw::critical_stiffness(burgers(p), ra, rb);
  }

  // The mastic film: eq. (4.36) on the increment, the force clipped to no tension and the shear
  // to Coulomb's mu F_n (eq. 4.10), the Kelvin displacement from the force carried (4.25).
  MIXDEM_HOST_DEVICE static ContactForce film_force(State& st, const ContactKinematics& k,
                                                    const Pair& p) {
    if (!(k.overlap > 0.0)) { // apart: the next touch starts stress-free
      st = State{};
      st.broken = film;
      return ContactForce{};
    }
    const BurgersStep sn = burgers_step(p.normal, k.dt);
    const BurgersStep ss = burgers_step(p.shear, k.dt);
    double fn = burgers_force(sn, normal_increment(k), st.kelvin_normal, st.normal_force);
    fn = fn > 0.0 ? fn : 0.0;
    carry_into_contact_plane(st.shear_force, k);
    carry_into_contact_plane(st.kelvin_shear, k);
    const math::Vec3 g_old = -st.shear_force;
    math::Vec3 fs = -burgers_force(ss, shear_velocity(k) * k.dt, st.kelvin_shear, g_old);
    const double limit = p.friction * fn, fs_magnitude = math::norm(fs);
    if (fs_magnitude > limit) fs *= limit / fs_magnitude;
    st.kelvin_normal = kelvin_displacement(sn, st.kelvin_normal, fn, st.normal_force);
    st.kelvin_shear = kelvin_displacement(ss, st.kelvin_shear, -fs, g_old);
    st.normal_force = fn;
    st.shear_force = fs;
    ContactForce out;
    out.normal = fn;
    out.force = fn * k.normal + fs;
    out.stiffness = sn.a * sn.inverse_ca + ss.a * ss.inverse_ca;
    return out;
  }

  MIXDEM_HOST_DEVICE static ContactForce update(State& st, const ContactKinematics& k,
                                                const Pair& p) {
    if (st.broken == film) return film_force(st, k, p);
    if (st.broken != 0.0) {
      ContactForce out = broken_bond_force(st.shear_force, k, p.normal.maxwell_stiffness,
                                           p.shear.maxwell_stiffness, p.friction, p.after_break);
      st.normal_force = out.normal;
      return out;
    }
    const BurgersStep sn = burgers_step(p.normal, k.dt);
    const BurgersStep ss = burgers_step(p.shear, k.dt);
    double fn = burgers_force(sn, normal_increment(k), st.kelvin_normal, st.normal_force);
    carry_into_contact_plane(st.shear_force, k);
    carry_into_contact_plane(st.kelvin_shear, k);
    const math::Vec3 g_old = -st.shear_force; // the "+" convention of burgers_law.hpp
    math::Vec3 fs = -burgers_force(ss, shear_velocity(k) * k.dt, st.kelvin_shear, g_old);
    const double kn = sn.a * sn.inverse_ca, ks = ss.a * ss.inverse_ca; // tangents 1 / C
    double up = st.plastic_displacement;
    DisplacementSofteningLaw::return_to_strength(fn, fs, up, kn, ks, p);
    st.kelvin_normal = kelvin_displacement(sn, st.kelvin_normal, fn, st.normal_force);
    st.kelvin_shear = kelvin_displacement(ss, st.kelvin_shear, -fs, g_old);
    st.normal_force = fn;
    st.shear_force = fs;
    st.plastic_displacement = up;
    st.broken = up >= p.max_plastic_displacement ? 1.0 : 0.0;
    ContactForce out;
    out.normal = fn;
    out.force = fn * k.normal + fs;
    out.stiffness = kn + ks;
    return out;
  }
};

} // namespace mixdem::dem

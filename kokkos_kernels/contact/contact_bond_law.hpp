#pragma once
// PFC's contact bond (seed 4.4.4.1): a point of glue at the contact point with constant normal and
// shear stiffnesses and a tensile and a shear strength. While bonded the contact carries tension
// (at a gap too) and does not slip. Forces are incremental from the bond's creation, so a bond
// made at a gap starts stress-free.
// (at a gap too) and does not slip. Forces are incremental from the bond's creation state
// (`created`): a bond made between touching balls keeps their secant compression K^n U^n, one made
// at a gap starts stress-free, and either way the slip contact a break leaves (K^n U^n) continues
// the normal force without a jump.
// Break rules: a tensile normal force reaching the normal strength breaks the bond and sets both
// forces to zero; a shear force reaching the shear strength breaks it and keeps the forces,
// provided the shear force is within the friction limit and the normal force compressive (so a
// tensile normal force goes to zero and the shear force is capped at mu |F^n|). Then the contact
// is what broken_bond.hpp says.
#include "kokkos_kernels/contact/broken_bond.hpp"

namespace mixdem::dem {

struct ContactBondLaw {
  struct Pair {
    double normal_stiffness = 0.0, shear_stiffness = 0.0; // N/m
    double normal_strength = 0.0, shear_strength = 0.0;   // N
    double friction = 0.0;                                // after the break
    double after_break = kAfterBreakFrictional;
  };
  struct State {
    double normal_force = 0.0; // N, positive in compression
    math::Vec3 shear_force;    // on b, N
    double broken = 0.0;       // 0 bonded, 1 broken
    static constexpr int size = 5;
    MIXDEM_HOST_DEVICE static State load(const double* s) {
      return {s[0], {s[1], s[2], s[3]}, s[4]};
    }
    MIXDEM_HOST_DEVICE static void store(const State& st, double* s) {
      s[0] = st.normal_force;
      for (int c = 0; c < 3; ++c)
        s[1 + c] = st.shear_force[c];
      s[4] = st.broken;
    }
  };
  static constexpr int state_size = State::size;
  MIXDEM_HOST_DEVICE static State load(const double* s) { return State::load(s); }
  MIXDEM_HOST_DEVICE static void store(const State& st, double* s) { State::store(st, s); }

  static double critical_stiffness(const Pair& p, double ra, double rb) {
    (void)ra, (void)rb; // point stiffnesses are per contact
    return p.normal_stiffness + p.shear_stiffness;
  }

  // The state of a bond made at the overlap of `k` (the setup, or a bench's first contact).
  MIXDEM_HOST_DEVICE static State created(const Pair& p, const ContactKinematics& k) {
    return secant_bond_created<State>(p, k);
  }

  MIXDEM_HOST_DEVICE static ContactForce update(State& st, const ContactKinematics& k,
                                                const Pair& p) {
    if (st.broken != 0.0) return broken_point_bond(st, k, p);
    carry_into_contact_plane(st.shear_force, k);
    double fn = st.normal_force + p.normal_stiffness * normal_increment(k);
    math::Vec3 fs = st.shear_force - (p.shear_stiffness * k.dt) * shear_velocity(k);
    const double fs2 = math::norm2(fs);
    if (-fn >= p.normal_strength) { // tensile break
      st.broken = 1.0;
      fn = 0.0;
      fs = math::Vec3{};
    } else if (fs2 >= p.shear_strength * p.shear_strength) { // shear break
      st.broken = 1.0;
      fn = fn > 0.0 ? fn : 0.0;
      const double limit = p.friction * fn;
      fs *= fs2 > limit * limit ? limit / std::sqrt(fs2) : 1.0;
    }
    return point_bond_step(st, k, p, fn, fs);
  }
};

} // namespace mixdem::dem

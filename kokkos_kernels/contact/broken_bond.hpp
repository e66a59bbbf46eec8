#pragma once
// What the bonded laws (contact bond, parallel bond, displacement softening) share: the broken
// flag of their State and the contact a broken bond leaves. Seed 4.4.4.1: "at any given time,
// either the contact-bond model or the slip model is active", so a broken bond becomes PFC's
// linear slip contact (secant normal force K^n U^n without tension, eq. 4.5; incremental shear
// with Coulomb slip, eqs. 4.6, 4.10-4.11) while the balls touch (after_break frictional, the
// default), or transmits nothing at all (after_break none: for glued assemblies whose broken
// pieces must not meet again, e.g. a test that counts fragments).
#include "kokkos_kernels/contact/contact_kinematics.hpp"

namespace mixdem::dem {

// Pair::after_break values (a double, as every Pair field a deck sets).
constexpr double kAfterBreakFrictional = 0.0;
constexpr double kAfterBreakNone = 1.0;

// The force of a broken bond; `shear` is the slip contact's shear force, kept in the law's state.
MIXDEM_HOST_DEVICE ContactForce broken_bond_force(math::Vec3& shear, const ContactKinematics& k,
                                                  double kn, double ks, double friction,
                                                  double after_break) {
  if (after_break == kAfterBreakNone || !(k.overlap > 0.0)) {
    shear = math::Vec3{};
    return ContactForce{};
  }
  return frictional_contact_force(shear, k, kn * k.overlap, kn, ks, friction, 0.0, 0.0);
}

// What the contact bond and displacement softening share, both with a State of normal_force,
// shear_force and broken, and a Pair of point stiffnesses, friction and after_break:
// - a bond made at the overlap of `k` keeps the secant compression K^n U^n (a bond made at a gap
//   starts stress-free), so the slip contact a break leaves continues the normal force;
template <class State, class Pair>
MIXDEM_HOST_DEVICE State secant_bond_created(const Pair& p, const ContactKinematics& k) {
  State st;
  st.normal_force = p.normal_stiffness * (k.overlap > 0.0 ? k.overlap : 0.0);
  return st;
}

// - a broken one is the slip contact of broken_bond_force, its normal force kept in the state.
template <class State, class Pair>
MIXDEM_HOST_DEVICE ContactForce broken_point_bond(State& st, const ContactKinematics& k,
                                                  const Pair& p) {
  ContactForce out = broken_bond_force(st.shear_force, k, p.normal_stiffness, p.shear_stiffness,
                                       p.friction, p.after_break);
  st.normal_force = out.normal;
  return out;
}

// - one intact at the start of the step (it may break in it) keeps its new forces fn, fs in the
//   state and acts through them, with the stiffness of its two springs for the step's bounds.
template <class State, class Pair>
MIXDEM_HOST_DEVICE ContactForce point_bond_step(State& st, const ContactKinematics& k,
                                                const Pair& p, double fn, const math::Vec3& fs) {
  st.normal_force = fn;
  st.shear_force = fs;
  ContactForce out;
  out.normal = fn;
  out.force = fn * k.normal + fs;
  out.stiffness = p.normal_stiffness + p.shear_stiffness;
  return out;
}

} // namespace mixdem::dem

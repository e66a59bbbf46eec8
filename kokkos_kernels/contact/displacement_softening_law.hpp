#pragma once
// PFC's displacement-softening model (seed 9.7.2, eqs. 9.10-9.16): a bond whose strength falls
// linearly with the accumulated plastic displacement U_p, to zero at U_pmax, where it breaks
// (then broken_bond.hpp). Elastic increments dF^k = K^k dU_e^k (9.12) on the elastic part of the
// displacement increment (9.11, 9.13).
// - Tension (F^n < 0): the strength depends on the force's orientation, alpha the angle between
//   the force and the line of centres, F_max = (1 - 2 alpha / pi) F_c^n + 2 alpha / pi F_c^s
//   (9.10); past it the plastic displacement grows along the force (flow rule 9.14).
// - Compression: the slip rule F^s_max = mu |F^n| + F_c^s (9.15), the plastic displacement along
//   the shear force.
// Both strengths soften by F_c (1 - U_p / U_pmax) (9.16). Forces are incremental from the
// bond's creation state (`created`: the secant compression of touching balls, zero at a gap).
//
// The return to the strength is radial along the trial force direction e, with the plastic
// multiplier dl from |F_trial| - K_e dl = S (1 - (U_p + dl) / U_pmax), K_e = K^n e_n^2 + K^s e_s^2
// the stiffness along e and S the unsoftened strength at this alpha: exact for the seed's linear
// softening, so a displacement history along a fixed direction follows the hand-computed
// piecewise-linear curve to rounding (tests/kernels/displacement_softening_law_test.cpp). It
// needs U_pmax > S / K_e (no snap-back), which the deck reader checks as
// U_pmax > max(F_c^n, F_c^s) / min(K^n, K^s).
#include "kokkos_kernels/contact/broken_bond.hpp"

namespace mixdem::dem {

struct DisplacementSofteningLaw {
  struct Pair {
    double normal_stiffness = 0.0, shear_stiffness = 0.0; // K^n, K^s, N/m
    double tensile_strength = 0.0, shear_strength = 0.0;  // F_c^n, F_c^s, N
    double friction = 0.0;                                // mu of (9.15) and after the break
    double max_plastic_displacement = 0.0;                // U_pmax, m
    double after_break = kAfterBreakFrictional;
  };
  struct State {
    double normal_force = 0.0;         // N, positive in compression
    math::Vec3 shear_force;            // on b, N
    double plastic_displacement = 0.0; // U_p, m
    double broken = 0.0;
    static constexpr int size = 6;
    MIXDEM_HOST_DEVICE static State load(const double* s) {
      return {s[0], {s[1], s[2], s[3]}, s[4], s[5]};
    }
    MIXDEM_HOST_DEVICE static void store(const State& st, double* s) {
      s[0] = st.normal_force;
      for (int c = 0; c < 3; ++c)
        s[1 + c] = st.shear_force[c];
      s[4] = st.plastic_displacement;
      s[5] = st.broken;
    }
  };
  static constexpr int state_size = State::size;
  MIXDEM_HOST_DEVICE static State load(const double* s) { return State::load(s); }
  MIXDEM_HOST_DEVICE static void store(const State& st, double* s) { State::store(st, s); }

  static double critical_stiffness(const Pair& p, double ra, double rb) {
    (void)ra, (void)rb;
    return p.normal_stiffness + p.shear_stiffness;
  }

  // The plastic multiplier that brings a trial force `excess` above the current strength back to
  // the softened strength, on stiffness `k` along the flow, with unsoftened strength `s`.
  MIXDEM_HOST_DEVICE static double plastic_multiplier(double excess, double k, double s,
                                                      double u_pmax) {
    const double slope = k - s / u_pmax;
    return slope > 0.0 ? excess / slope : u_pmax; // snap-back (refused by the reader): break
  }

  MIXDEM_HOST_DEVICE static double softened(double strength, double up, double u_pmax) {
    const double s = strength * (1.0 - up / u_pmax); // eq. (9.16)
    return s > 0.0 ? s : 0.0;
  }

  // The state of a bond made at the overlap of `k`.
  MIXDEM_HOST_DEVICE static State created(const Pair& p, const ContactKinematics& k) {
    return secant_bond_created<State>(p, k);
  }

  // The return of a trial force (fn, fs) to the softened strength of `p` (its tensile_strength,
  // shear_strength, friction, max_plastic_displacement) on the stiffnesses kn, ks of the elastic
  // part, accumulating the plastic displacement up: eqs. (9.10), (9.14)-(9.16). Shared with the
  // Burger's-softening law (burgers_softening_law.hpp), whose elastic part is a Burger's element.
  template <class P>
  MIXDEM_HOST_DEVICE static void return_to_strength(double& fn, math::Vec3& fs, double& up,
                                                    double kn, double ks, const P& p) {
    const double u_pmax = p.max_plastic_displacement;
    const double fs_magnitude = math::norm(fs);
    if (fn < 0.0) { // tension: eq. (9.10), flow along the force (9.14)
      const double f = std::sqrt(fn * fn + fs_magnitude * fs_magnitude);
      const double alpha = std::atan2(fs_magnitude, -fn);
      const double w = alpha / 1.5707963267948966; // 2 alpha / pi
      const double s = (1.0 - w) * p.tensile_strength + w * p.shear_strength;
      const double strength = softened(s, up, u_pmax);
      if (f > strength) {
        const double en = fn / f, es = fs_magnitude / f;
        const double ke = kn * en * en + ks * es * es;
        up += plastic_multiplier(f - strength, ke, s, u_pmax);
        const double scale = softened(s, up, u_pmax) / f;
        fn *= scale;
        fs *= scale;
      }
    } else { // compression: slip rule (9.15)
      const double limit = p.friction * fn + softened(p.shear_strength, up, u_pmax);
      if (fs_magnitude > limit) {
        up += plastic_multiplier(fs_magnitude - limit, ks, p.shear_strength, u_pmax);
        fs *= (p.friction * fn + softened(p.shear_strength, up, u_pmax)) / fs_magnitude;
      }
    }
  }

  MIXDEM_HOST_DEVICE static ContactForce update(State& st, const ContactKinematics& k,
                                                const Pair& p) {
    if (st.broken != 0.0) return broken_point_bond(st, k, p);
    carry_into_contact_plane(st.shear_force, k);
    double fn = st.normal_force + p.normal_stiffness * normal_increment(k);
    math::Vec3 fs = st.shear_force - (p.shear_stiffness * k.dt) * shear_velocity(k);
    double up = st.plastic_displacement;
    return_to_strength(fn, fs, up, p.normal_stiffness, p.shear_stiffness, p);
    st.plastic_displacement = up;
    st.broken = up >= p.max_plastic_displacement ? 1.0 : 0.0;
    return point_bond_step(st, k, p, fn, fs);
  }
};

} // namespace mixdem::dem

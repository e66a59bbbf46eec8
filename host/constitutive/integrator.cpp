#include "host/constitutive/integrator.hpp"

#include "math/error.hpp"

#include <fmt/format.h>
#include <unsupported/Eigen/AutoDiff>

#include <cmath>
#include <limits>
#include <optional>
#include <type_traits>

namespace mixdem::constitutive {
namespace {

using Ad = Eigen::AutoDiffScalar<Eigen::Vector3d>;

double value_of(double x) {
  return x;
}
double value_of(const Ad& x) {
  return x.value();
}
template <class T> Eigen::Vector3d values(const Vec3T<T>& v) {
  return {value_of(v(0)), value_of(v(1)), value_of(v(2))};
}

template <class T> struct LocalState {
  Vec3T<T> strain, effective, vp;
  T k;
};

struct Context {
  const ModelParameters& p;
  const ModelConstants& k;
  const IntegrationOptions& o;
  double flow_rate_hint; // dk/dt of the previous step
};

// k_{n+1} = k_n + phi dt / (x + k_{n+1}^l), eq. (10.48), by Newton from the explicit estimate.
template <class T> T hardening_update(const ViscoplasticParameters& v, const T& kn, const T& rate) {
  using std::pow;
  T k = kn + rate / (v.x + (kn > 0.0 ? T(pow(kn, v.l)) : T(0)));
  for (int it = 0; it < 30; ++it) {
    const T kl = pow(k, v.l);
    const T g = k - kn - rate / (v.x + kl);
    const T dg = 1 + rate * v.l * kl / k / ((v.x + kl) * (v.x + kl));
    const T step = g / dg;
    k -= step;
    if (std::abs(value_of(step)) <= 1e-15 * (1 + std::abs(value_of(k)))) break;
  }
  return k;
}

// The end-of-step effective stress for a trial viscoplastic increment dk: eq. (10.42) in its
// secant (total) form sigma_e = C(E(sigma_e)) (eps - eps_vp), the Lade-Nelson stiffness and the
// flow direction (10.24) taken at the end-of-step stress (inner fixed point; the stiffness varies
// slowly with stress). The total form is path-independent: a closed stress cycle leaves no elastic
// strain behind, as the energy conservation of (10.12) demands, where the rate form with E(sigma)
// integrated step by step ratchets by O(dt) per cycle.
template <class T> struct Trial {
  Vec3T<T> effective, direction;
  T f;
  bool defined = false, converged = false;
};

template <class T>
Trial<T> trial(const Context& c, const LocalState<T>& n, const Vec3T<T>& d_eps, const T& dk) {
  Trial<T> t;
  t.effective = n.effective;
  for (int it = 0; it < c.o.max_iterations; ++it) {
    const T e = lade_nelson_modulus<T>(c.p, c.k, t.effective);
    t.direction = flow_direction<T>(c.p, t.effective);
    const Vec3T<T> next =
        elastic_matrix<T>(e, c.p.elastic.poisson) * (n.strain + d_eps - n.vp - dk * t.direction);
    // Newton on r(s) = s - E(s) C1 eps_e with the flow direction held (its change with the stress
    // is of order dk): the Jacobian I - next g^T, g = d ln E / d s, is inverted by
    // Sherman-Morrison. Where 1 - g.next is not safely positive the plain fixed-point step is
    // taken (the substitution converges at the rate g.next, about 2 |lambda|).
    const Vec3T<T> r = t.effective - next;
    const Vec3T<T> g = lade_nelson_log_gradient<T>(c.p, c.k, t.effective);
    const T denominator = 1.0 - g.dot(next);
    const Vec3T<T> step = denominator > 0.1 ? Vec3T<T>(r + next * (g.dot(r) / denominator)) : r;
    const double change = values(step).norm();
    t.effective -= step;
    if (change <= c.o.tolerance * (values(t.effective).norm() + c.p.elastic.atmospheric_pa)) {
      t.converged = true;
      break;
    }
  }
  t.direction = flow_direction<T>(c.p, t.effective);
  const SurfaceValue<T> f = loading_function<T>(c.p, c.k, t.effective); // (10.46)-(10.47)
  t.defined = f.defined;
  t.f = f.f;
  return t;
}

// Phi(dk): the viscoplastic increment Perzyna's law (10.48) gives at the stress that dk leaves;
// infinite beyond the surface's apex (the flow there is unbounded).
template <class T>
T perzyna_increment(const Context& c, const LocalState<T>& n, const Trial<T>& t, double dt) {
  if (!t.defined) return T(std::numeric_limits<double>::infinity());
  if (!(t.f > 0.0)) return T(0);
  using std::pow;
  const ViscoplasticParameters& v = c.p.viscoplastic;
  return hardening_update<T>(v, n.k, T(pow(t.f / v.eta, v.m) * dt)) - n.k; // eq. (10.48)
}

// One step of the scheme (10.44)-(10.51) without sub-stepping. The viscoplastic increment dk
// solves h(dk) = dk - Phi(dk) = 0, the residual strain of (10.51) along the flow direction; Phi
// falls as dk grows (more flow, less stress), so the root is bracketed and found by the Illinois
// false-position method (safe where the flow is stiff near the apex). A last Newton step in the
// scalar type carries the derivatives of the root (implicit function theorem) for the tangent.
template <class T>
StepStatus local_step(const Context& c, const LocalState<T>& n, const Vec3T<T>& strain, double dt,
                      LocalState<T>& out) {
  const Vec3T<T> d_eps = strain - n.strain;
  const LocalState<double> nd{values(n.strain), values(n.effective), values(n.vp), value_of(n.k)};
  const Eigen::Vector3d d_eps_d = values(d_eps);
  Trial<double> last; // the trial of the latest h evaluation: the root's, once found
  auto h = [&](double dk, bool& ok) {
    last = trial<double>(c, nd, d_eps_d, dk);
    ok = last.converged;
    return dk - value_of(perzyna_increment<double>(c, nd, last, dt));
  };
  bool ok = true;
  double dk = 0;
  double h0 = h(0.0, ok);
  if (!ok) return StepStatus::not_converged;
  if (h0 < 0) {
    const double scale = std::max(d_eps_d.norm(), 1e-12);
    double lo = 0, hlo = h0, hi = std::isfinite(h0) ? -h0 : scale, hhi = h(hi, ok);
    for (int grow = 0; ok && hhi < 0 && grow < 60; ++grow) {
      lo = hi;
      hlo = hhi;
      hi *= 2;
      hhi = h(hi, ok);
    }
    if (!ok || hhi < 0) return StepStatus::not_converged;
    // A steady flow keeps its rate from step to step: narrow the bracket to +-2 % of the previous
    // step's increment where that holds the root (about a third fewer evaluations on the G-1 IDT).
    const double guess = c.flow_rate_hint * dt;
    for (double g : {0.98 * guess, 1.02 * guess}) {
      if (!(g > lo && g < hi)) continue;
      const double hg = h(g, ok);
      if (!ok) return StepStatus::not_converged;
      if (hg < 0) {
        lo = g;
        hlo = hg;
      } else {
        hi = g;
        hhi = hg;
        break;
      }
    }
    int side = 0;
    bool converged = false;
    for (int it = 0; it < 200 && ok; ++it) {
      const bool finite = std::isfinite(hlo) && std::isfinite(hhi);
      dk = finite ? (lo * hhi - hi * hlo) / (hhi - hlo) : 0.5 * (lo + hi);
      const double hd = h(dk, ok);
      if (std::abs(hd) <= c.o.tolerance * scale || hi - lo <= 1e-3 * c.o.tolerance * scale) {
        converged = true;
        break;
      }
      if (hd < 0) {
        lo = dk;
        hlo = hd;
        if (side == -1)
          hhi *= 0.5; // Illinois: halve the stale end so the bracket closes from both sides
        side = -1;
      } else {
        hi = dk;
        hhi = hd;
        if (side == 1) hlo *= 0.5;
        side = 1;
      }
    }
    if (!ok || !converged) return StepStatus::not_converged;
  }
  // In doubles the root's trial is the end state; evaluating it again would repeat the work.
  if constexpr (std::is_same_v<T, double>) {
    if (!last.defined) return StepStatus::apex;
    out = {strain, last.effective, Vec3T<T>(n.vp + dk * last.direction), n.k + dk}; // (10.49)
    return StepStatus::converged;
  }
  // Final evaluation in T; for AD scalars one Newton step dk - h(dk)/h'(dk) with h' by a
  // difference in doubles gives d(dk)/d(strain) = -dh/d(strain) / h'.
  T dk_t = T(dk);
  if (dk > 0) {
    const Trial<T> t = trial<T>(c, n, d_eps, dk_t);
    const T ht = dk_t - perzyna_increment<T>(c, n, t, dt);
    const double step = std::max(dk * 1e-6, 1e-18);
    bool ok2 = true;
    const double slope = (h(dk + step, ok2) - h(dk, ok2)) / step;
    if (!ok2 || !std::isfinite(value_of(ht)) || !(slope > 0)) return StepStatus::not_converged;
    dk_t = dk_t - (ht - value_of(ht)) / slope; // keep the value, correct the derivatives
  }
  const Trial<T> t = trial<T>(c, n, d_eps, dk_t);
  if (!t.converged) return StepStatus::not_converged;
  if (!t.defined) return StepStatus::apex;
  out = {strain, t.effective, Vec3T<T>(n.vp + dk_t * t.direction), n.k + dk_t}; // eq. (10.49)
  return StepStatus::converged;
}

// Sub-stepping: a failed step is split into two halves, recursively.
template <class T>
StepStatus advance_local(const Context& c, const LocalState<T>& n, const Vec3T<T>& strain,
                         double dt, int depth, LocalState<T>& out, int& substeps) {
  const StepStatus s = local_step(c, n, strain, dt, out);
  if (s == StepStatus::converged) {
    ++substeps;
    return s;
  }
  if (depth >= c.o.max_substep_depth) return s;
  LocalState<T> mid;
  const Vec3T<T> half = n.strain + 0.5 * (strain - n.strain);
  const StepStatus a = advance_local(c, n, half, 0.5 * dt, depth + 1, mid, substeps);
  if (a != StepStatus::converged) return a;
  return advance_local(c, mid, strain, 0.5 * dt, depth + 1, out, substeps);
}

template <class T> Vec3T<T> nominal(const DamageParameters& d, const LocalState<T>& s) {
  const std::array<T, 2> w = damage<T>(d, s.k); // eq. (10.50)
  // Strain equivalence: the nominal stress carries (1 - w_i) of the effective one (10.29).
  const int axis1 = w1_axis_index(d.w1_axis);
  Vec3T<T> nominal_stress;
  for (int i = 0; i < 3; ++i)
    nominal_stress(i) = (1.0 - w[i == axis1 ? 0 : 1]) * s.effective(i);
  return nominal_stress;
}

} // namespace

Model::Model(const ModelParameters& parameters, IntegrationOptions options)
    : m_p(parameters), m_options(options) {
  validate(m_p);
  m_k = model_constants(m_p);
  // No asphalt mixture is stiffer than its aggregate (~100 GPa); a modulus number, cohesion or
  // lambda giving E(0) of (10.13) above 1000 GPa leaves no increment that converges.
  const double e0 = lade_nelson_modulus<double>(m_p, m_k, Eigen::Vector3d::Zero());
  if (!(e0 <= 1e12))
    throw InputError(
        "elastic.modulus_number",
        fmt::format("{:g} gives the modulus (10.13) at zero stress E = {:.3g} Pa (with "
                    "lambda {:g}, cohesion {:g} Pa, friction angle {:g} rad), above "
                    "1000 GPa",
                    m_p.elastic.modulus_number, e0, m_p.elastic.lambda, m_p.surface.cohesion_pa,
                    m_p.surface.friction_rad));
}

StepResult Model::advance(const MaterialState& from, const Eigen::Vector3d& strain, double dt,
                          bool with_tangent) const {
  const Context c{m_p, m_k, m_options, from.flow_rate};
  StepResult r;
  r.substeps = 0;
  if (!with_tangent) {
    const LocalState<double> n{from.strain, from.effective_stress, from.vp_strain, from.hardening};
    LocalState<double> out;
    r.status = advance_local(c, n, Eigen::Vector3d(strain), dt, 0, out, r.substeps);
    if (r.status != StepStatus::converged) return r;
    r.state.strain = out.strain;
    r.state.effective_stress = out.effective;
    r.state.vp_strain = out.vp;
    r.state.hardening = out.k;
    r.state.stress = nominal(m_p.damage, out);
  } else {
    LocalState<Ad> n{from.strain.cast<Ad>(), from.effective_stress.cast<Ad>(),
                     from.vp_strain.cast<Ad>(), Ad(from.hardening)};
    Vec3T<Ad> target;
    for (int i = 0; i < 3; ++i)
      target(i) = Ad(strain(i), 3, i); // seeded: derivatives with respect to the end strain
    LocalState<Ad> out;
    r.status = advance_local(c, n, target, dt, 0, out, r.substeps);
    if (r.status != StepStatus::converged) return r;
    const Vec3T<Ad> s = nominal(m_p.damage, out);
    r.state.strain = values(out.strain);
    r.state.effective_stress = values(out.effective);
    r.state.vp_strain = values(out.vp);
    r.state.hardening = out.k.value();
    r.state.stress = values(s);
    for (int i = 0; i < 3; ++i)
      r.tangent.row(i) = s(i).derivatives().transpose();
  }
  r.state.flow_rate = (r.state.hardening - from.hardening) / dt;
  const std::array<double, 2> w = damage<double>(m_p.damage, r.state.hardening);
  r.state.omega1 = w[0];
  r.state.omega2 = w[1];
  return r;
}

} // namespace mixdem::constitutive

#include "host/constitutive/lab_test.hpp"

#include "math/error.hpp"
#include "math/interpolation.hpp"

#include <fmt/format.h>

#include <cmath>
#include <limits>

namespace mixdem::constitutive {
namespace {

// Mixed control of one instant: a * stress + b * strain = g (one row per condition).
struct Control {
  Eigen::Matrix3d a = Eigen::Matrix3d::Zero(), b = Eigen::Matrix3d::Zero();
  Eigen::Vector3d g = Eigen::Vector3d::Zero();
};

double haversine(double t, const LabTest& test) {
  const double tc = std::fmod(t, test.period_s);
  if (tc >= test.pulse_s) return 0;
  const double s = std::sin(std::acos(-1.0) * tc / test.pulse_s);
  return s * s;
}

// `axial_start`: the axial strain when a triaxial test's confinement was complete.
Control control_at(const LabTest& test, double t, double axial_start) {
  Control c;
  const double ramp = test.ramp_fraction * test.duration_s;
  switch (test.kind) {
  case TestKind::idt:
    // Centre of the disc (Hondros): sigma_x = 2P/(pi d t), sigma_y = -6P/(pi d t), sigma_z = 0
    // (plane stress); the vertical strain follows the ram, or the horizontal one the record.
    if (test.history_time_s.empty()) {
      c.b(0, 0) = 1;
      c.g(0) = -test.strain_rate * t;
      c.a.row(1) << 1.0 / 3.0, 1, 0;
    } else {
      c.b(1, 1) = 1;
      c.g(1) = math::interp_linear(test.history_time_s, test.history_lateral_strain,
                                   std::min(t, test.history_time_s.back()));
      c.a.row(0) << 1, 3, 0;
    }
    c.a(2, 2) = 1;
    break;
  case TestKind::uniaxial:
    c.b(0, 0) = 1;
    c.g(0) = -test.strain_rate * t;
    c.a(1, 1) = c.a(2, 2) = 1;
    break;
  case TestKind::triaxial:
    if (t <= ramp) {
      c.a.setIdentity();
      c.g.setConstant(-test.confining_pa * t / ramp);
    } else {
      c.b(0, 0) = 1;
      c.g(0) = axial_start - test.strain_rate * (t - ramp);
      c.a(1, 1) = c.a(2, 2) = 1;
      c.g(1) = c.g(2) = -test.confining_pa;
    }
    break;
  case TestKind::creep:
    c.a.setIdentity();
    c.g.setConstant(-test.confining_pa);
    c.g(0) -= test.deviator_pa * std::min(1.0, t / ramp);
    break;
  case TestKind::repeated:
    c.a.setIdentity();
    c.g.setConstant(-test.confining_pa);
    c.g(0) -= test.deviator_pa * haversine(t, test);
    break;
  }
  return c;
}

struct Reported {
  double strain, stress;
};
Reported reported(TestKind kind, const MaterialState& s) {
  if (kind == TestKind::idt) return {s.strain(1), s.stress(1)};
  return {-s.strain(0), -(s.stress(0) - s.stress(1))};
}

// The consistent tangent of the latest step that computed one. Newton passes reuse it (a
// modified Newton iteration: a pass then costs one update in doubles, where the tangent by
// automatic differentiation adds two evaluations of the secant law in AD scalars) and refresh it
// where the residual stops falling fast, as at yield or when the control changes.
struct TangentCache {
  Eigen::Matrix3d tangent = Eigen::Matrix3d::Zero();
  bool valid = false;
};

// Newton iteration on the end-of-step strain for the mixed conditions. Returns false when the
// update or the iteration fails (the caller halves the step).
bool solve_step(const Model& model, const MaterialState& from, const Eigen::Vector3d& guess,
                const Control& c, double t, double dt, TangentCache& tangent, StepResult& out,
                StepStatus& why) {
  const double pa = model.parameters().elastic.atmospheric_pa;
  Eigen::Vector3d eps = guess;
  double last_residual = std::numeric_limits<double>::infinity();
  bool refresh = !tangent.valid;
  for (int it = 0; it < 30; ++it) {
    out = model.advance(from, eps, dt, refresh);
    if (out.status != StepStatus::converged) {
      why = out.status;
      return false;
    }
    if (refresh) tangent = {out.tangent, true};
    // The damage law leaves its domain: parameters unfit for this test (bad input, not numerics).
    if (out.state.omega1 >= 1 || out.state.omega2 >= 1)
      throw InputError(
          "damage",
          fmt::format("w{} reaches 1 at t = {:.6g} s (viscoplastic strain "
                      "{:.4g}): the damage parameters drive w to 1 before the end of the test",
                      out.state.omega1 >= 1 ? 1 : 2, t, out.state.hardening));
    const Eigen::Vector3d r = c.a * out.state.stress + c.b * eps - c.g;
    const Eigen::Matrix3d j = c.a * tangent.tangent + c.b;
    const Eigen::Vector3d d = j.fullPivLu().solve(-r);
    if (!d.allFinite()) {
      if (refresh) break;
      refresh = true; // a stale tangent may be singular for the new conditions
      continue;
    }
    // Converged when the conditions hold to 1e-9 of the stress level (rows mix stress and strain,
    // so the strain correction must also be negligible against the step's increment).
    const double stress_scale = out.state.stress.cwiseAbs().maxCoeff() + pa;
    const double residual = r.cwiseAbs().maxCoeff();
    if (residual <= 1e-9 * stress_scale &&
        d.cwiseAbs().maxCoeff() <= 1e-15 + 1e-9 * (eps - from.strain).cwiseAbs().maxCoeff())
      return true;
    // A stale tangent is kept while it cuts the residual 10^4-fold a pass (elastic steps);
    // otherwise refreshed (measured on the G-1 IDT: a tenfold rule took 4.6 passes a step against
    // 2.2 for this one, a fresh tangent every pass 2.1 at twice the cost each).
    refresh = residual > 1e-4 * last_residual;
    last_residual = residual;
    eps += d;
  }
  why = StepStatus::not_converged;
  return false;
}

} // namespace

TestKind test_kind_from_name(const std::string& name) {
  for (TestKind k :
       {TestKind::idt, TestKind::uniaxial, TestKind::triaxial, TestKind::creep, TestKind::repeated})
    if (name == test_kind_name(k)) return k;
  throw InputError(
      "test.kind",
      fmt::format("unknown test '{}' (idt, uniaxial, triaxial, creep, repeated)", name));
}

const char* test_kind_name(TestKind kind) {
  switch (kind) {
  case TestKind::idt:
    return "idt";
  case TestKind::uniaxial:
    return "uniaxial";
  case TestKind::triaxial:
    return "triaxial";
  case TestKind::creep:
    return "creep";
  case TestKind::repeated:
    return "repeated";
  }
  return "?";
}

TestCurve run_lab_test(const Model& model, const LabTest& test, std::size_t max_points) {
  const bool cyclic = test.kind == TestKind::repeated;
  const long steps = cyclic ? static_cast<long>(test.cycles) * test.steps_per_cycle
                            : static_cast<long>(test.increments);
  const double duration = cyclic ? test.cycles * test.period_s : test.duration_s;
  if (steps <= 0 || !(duration > 0))
    throw InputError("test", "needs a positive duration and number of increments");
  if (model.parameters().damage.w1_axis == DamageAxis::tensile && test.kind != TestKind::idt)
    throw InputError("damage.w1_axis",
                     fmt::format("'tensile' (w1 on the IDT's horizontal axis) applies only to the "
                                 "idt test, not {}: the compression tests have no single tensile "
                                 "axis; use 'loading'",
                                 test_kind_name(test.kind)));
  const bool strain_controlled = test.kind == TestKind::idt || test.kind == TestKind::uniaxial ||
                                 test.kind == TestKind::triaxial;
  const double dt = duration / static_cast<double>(steps);
  // The initial state is a record too: at most max_points - 1 steps are kept.
  const long keep = std::max<long>(1, static_cast<long>(std::min<std::size_t>(
                                          max_points - 1, std::numeric_limits<long>::max() / 2)));
  const long stride = std::max<long>(1, (steps + keep - 1) / keep);
  const long cycle_stride = std::max<long>(1, (test.cycles + keep) / (keep + 1));

  TestCurve curve;
  MaterialState state, previous;
  TangentCache tangent;
  double axial_start = 0;
  bool confined = false;
  auto record = [&](double t, const MaterialState& s) {
    const Reported r = reported(test.kind, s);
    curve.time_s.push_back(t);
    curve.strain.push_back(r.strain);
    curve.stress_pa.push_back(r.stress);
    curve.damage_1.push_back(s.omega1);
    curve.damage_2.push_back(s.omega2);
    curve.viscoplastic_strain.push_back(s.hardening);
    curve.axial_strain.push_back(s.strain(0));
    curve.lateral_strain.push_back(s.strain(1));
  };
  record(0, state);
  for (long n = 1; n <= steps; ++n) {
    const double t0 = (n - 1) * dt;
    // Linear extrapolation of the strain path as the first guess; a failed step is halved.
    MaterialState from = state;
    StepStatus why = StepStatus::converged;
    int pieces = 1;
    for (int level = 0;; ++level) {
      bool ok = true;
      MaterialState s = from, prev = previous;
      const double h = dt / pieces;
      for (int piece = 1; piece <= pieces && ok; ++piece) {
        const double t = t0 + piece * h;
        // First piece after a full step: that step's increment scaled to the piece.
        const double scale = piece == 1 ? 1.0 / pieces : 1.0;
        const Eigen::Vector3d guess = s.strain + scale * (s.strain - prev.strain);
        StepResult r;
        ok = solve_step(model, s, guess, control_at(test, t, axial_start), t, h, tangent, r, why);
        if (ok) {
          prev = s;
          s = r.state;
          curve.substeps += r.substeps;
        }
      }
      if (ok) {
        previous = prev;
        state = s;
        break;
      }
      // With a weakly rate-sensitive flow (small m) the stress is held within rounding of the
      // apex, where no step converges: that is the specimen failing in tension, a stated stop.
      const double shift = model.constants().shift_pa;
      const bool at_apex = why == StepStatus::apex ||
                           (shift > 0 && shift - state.effective_stress.maxCoeff() < 1e-3 * shift);
      if (at_apex && level >= 8) {
        curve.stop_reason = fmt::format("the effective stress reached the tension apex of the "
                                        "loading surface (c cot(phi) = {:.4g} kPa) at t = {:.6g} s",
                                        shift / 1e3, t0);
        if (curve.time_s.back() < t0) record(t0, state);
        return curve;
      }
      // Damage close to 1 leaves the loading axis without stiffness, and the conditions can no
      // longer be met: the damage parameters are unfit for this test.
      const double w = std::max(state.omega1, state.omega2);
      if (level >= 8 && w >= 0.9)
        throw InputError("damage", fmt::format("w{} reaches {:.3f} at t = {:.6g} s and the test "
                                               "cannot go on: the damage parameters drive w to 1 "
                                               "before the end of the test",
                                               state.omega1 >= state.omega2 ? 1 : 2, w, t0));
      // At or past the peak with the damage growing, a softening faster than the control can
      // follow leaves no state meeting the conditions (a snap-back of the point, as G-1 with
      // d12 >= 2 on the IDT's tensile axis): the specimen fails.
      const Reported now = reported(test.kind, state);
      if (level >= 8 && strain_controlled && now.stress >= 0 &&
          now.stress <= curve.peak_stress_pa && state.flow_rate > 0 && w > 0) {
        curve.stop_reason = fmt::format(
            "the softening at the peak outran the test's control at t = {:.6g} s (stress "
            "{:.1f} % of its peak, w1 {:.4f}, w2 {:.4f}): no state meets the conditions, the "
            "specimen fails",
            t0, 100 * now.stress / curve.peak_stress_pa, state.omega1, state.omega2);
        if (curve.time_s.back() < t0) record(t0, state);
        return curve;
      }
      if (level >= 8)
        throw NumericalError(fmt::format("the {} test did not converge at t = {:.6g} s (w1 {:.4f}, "
                                         "w2 {:.4f}) even with the step halved 8 times",
                                         test_kind_name(test.kind), t0, state.omega1,
                                         state.omega2));
      pieces *= 2;
    }
    ++curve.steps;
    const double t = n * dt;
    if (test.kind == TestKind::triaxial && !confined && t >= test.ramp_fraction * duration) {
      confined = true;
      axial_start = state.strain(0);
    }
    const Reported r = reported(test.kind, state);
    if (r.stress > curve.peak_stress_pa) {
      curve.peak_stress_pa = r.stress;
      curve.strain_at_peak = r.strain;
    }
    if (curve.damage_onset_strain < 0 && state.omega1 > 1e-3) curve.damage_onset_strain = r.strain;
    if (cyclic && n % test.steps_per_cycle == 0) {
      const long cycle = n / test.steps_per_cycle;
      if (cycle % cycle_stride == 0 || cycle == test.cycles) {
        curve.cycle.push_back(static_cast<double>(cycle));
        curve.permanent_strain.push_back(-state.strain(0));
      }
    }
    const bool dropped = strain_controlled && curve.peak_stress_pa > 0 &&
                         r.stress < test.stop_fraction * curve.peak_stress_pa;
    if (n % stride == 0 || n == steps || dropped) record(t, state);
    if (dropped) {
      curve.stop_reason =
          fmt::format("the stress fell to {:g} % of its peak", test.stop_fraction * 100);
      return curve;
    }
  }
  curve.stop_reason = "the end of the test";
  return curve;
}

} // namespace mixdem::constitutive

#include "host/contact/contact_bench.hpp"

#include "host/contact/sine_fit.hpp"
#include "math/error.hpp"
#include "math/units.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <type_traits>
#include <utility>

namespace mixdem::contact {

namespace {

using math::units::Dimension;

template <class S, class = void> struct HasBroken : std::false_type {};
template <class S> struct HasBroken<S, std::void_t<decltype(S::broken)>> : std::true_type {};
// Bonded laws say what state a bond made at a given overlap starts with.
template <class L, class = void> struct HasCreated : std::false_type {};
template <class L>
struct HasCreated<L, std::void_t<decltype(L::created(std::declval<typename L::Pair>(),
                                                     std::declval<dem::ContactKinematics>()))>>
    : std::true_type {};

double positive(const io::DeckTable& t, std::string_view key, Dimension dim) {
  const double v = t.si_number(key, dim);
  if (!(v > 0.0)) throw t.error(key, fmt::format("must be > 0, got {:g}", v));
  return v;
}

Control control_from(const io::DeckTable& t) {
  const std::string s = t.string("control");
  if (s == "normal_force") return Control::normal_force;
  if (s == "normal_displacement") return Control::normal_displacement;
  if (s == "shear_displacement") return Control::shear_displacement;
  throw t.error(
      "control",
      fmt::format("'{}' is not normal_force | normal_displacement | shear_displacement", s));
}

History history_from(const io::DeckTable& t) {
  const std::string s = t.string("history");
  if (s == "step") return History::step;
  if (s == "ramp") return History::ramp;
  if (s == "sine") return History::sine;
  throw t.error("history", fmt::format("'{}' is not step | ramp | sine", s));
}

// The prescribed quantity at time t.
double prescribed(const LoadSpec& l, double t) {
  switch (l.history) {
  case History::step:
    return l.amplitude;
  case History::ramp:
    return l.amplitude * t / l.duration;
  case History::sine:
    return l.amplitude * std::sin(math::units::two_pi * l.frequency * t);
  }
  return 0.0;
}

// One contact of law Law between the balls, stepped kinematically.
template <class Law> class Contact {
public:
  Contact(const typename Law::Pair& pair, const BenchSpec& spec)
      : m_pair(pair), m_spec(spec), m_overlap(spec.load.initial_overlap) {
    if constexpr (HasCreated<Law>::value) {
      dem::ContactKinematics k;
      k.overlap = m_overlap;
      m_state = Law::created(pair, k);
    }
  }

  // The normal force after closing by du_n and shearing by du_s, without keeping the step.
  double trial_normal(double du_n, double du_s) const {
    typename Law::State st = m_state;
    return evaluate(st, du_n, du_s).normal;
  }

  dem::ContactForce advance(double du_n, double du_s) {
    const dem::ContactForce out = evaluate(m_state, du_n, du_s);
    m_overlap += du_n;
    return out;
  }
  bool broken() const {
    if constexpr (HasBroken<typename Law::State>::value)
      return m_state.broken != 0.0;
    else
      return false;
  }
  double overlap() const { return m_overlap; }

private:
  dem::ContactForce evaluate(typename Law::State& st, double du_n, double du_s) const {
    const double dt = m_spec.load.time_step;
    dem::ContactKinematics k;
    k.normal = {0.0, 0.0, 1.0};
    k.overlap = m_overlap + du_n;
    k.velocity = {du_s / dt, 0.0, -du_n / dt};
    k.radius_a = m_spec.radius_a;
    k.radius_b = m_spec.radius_b;
    k.dt = dt;
    // A point contact exists only while the balls touch (the force pass ends it at separation).
    if (!m_spec.law.info->acts_beyond_touch && !(k.overlap > 0.0)) {
      st = typename Law::State{};
      return {};
    }
    return Law::update(st, k, m_pair);
  }

  typename Law::Pair m_pair;
  const BenchSpec& m_spec;
  typename Law::State m_state{};
  double m_overlap;
};

// The normal increment that makes the contact carry `target` this step, by secant iteration
// (exact in one secant step for laws linear in the increment); nullopt when it cannot.
template <class Law>
std::optional<double> increment_for_force(const Contact<Law>& c, double target, double scale) {
  double x0 = 0.0, f0 = c.trial_normal(x0, 0.0) - target;
  double x1 = scale, f1 = c.trial_normal(x1, 0.0) - target;
  const double tolerance = 1e-12 * std::fmax(std::fabs(target), 1e-300);
  for (int i = 0; i < 60; ++i) {
    if (std::fabs(f1) <= tolerance) return x1;
    if (f1 == f0) return std::nullopt; // flat: the law carries no more (broken, past the peak)
    const double x2 = x1 - f1 * (x1 - x0) / (f1 - f0);
    x0 = x1, f0 = f1;
    x1 = x2, f1 = c.trial_normal(x1, 0.0) - target;
  }
  return std::fabs(f1) <= 1e-9 * std::fabs(target) ? std::optional<double>(x1) : std::nullopt;
}

struct Series {
  std::vector<double> t, displacement, force;
};

SteadyState steady_state(const Series& s, const LoadSpec& l, int periods) {
  const double omega = math::units::two_pi * l.frequency;
  const SineFit u = fit_sine(s.t, s.displacement, omega);
  const SineFit f = fit_sine(s.t, s.force, omega);
  double lag = (f.phase_rad - u.phase_rad) * 360.0 / math::units::two_pi;
  lag -= 360.0 * std::round(lag / 360.0);
  return {f.amplitude / u.amplitude, lag, periods};
}

template <class Law> BenchResult run_law(const typename Law::Pair& pair, const BenchSpec& spec) {
  const LoadSpec& l = spec.load;
  Contact<Law> contact(pair, spec);
  BenchResult r;
  r.steps = std::lround(l.duration / l.time_step);
  r.stride = (r.steps + kMaxPoints - 1) / kMaxPoints;
  // The fit window: the last whole periods of the second half of the run.
  const int periods = l.history == History::sine
                          ? static_cast<int>(std::floor(l.duration * l.frequency + 1e-9))
                          : 0;
  const int window = periods / 2;
  const double fit_from = (periods - window) / (l.frequency > 0.0 ? l.frequency : 1.0);
  const double fit_to = periods / (l.frequency > 0.0 ? l.frequency : 1.0);
  Series fit;
  // A secant scale for force control: the force over the critical stiffness, else 1 um.
  const double k = critical_stiffness(spec.law, spec.radius_a, spec.radius_b);
  double shear = 0.0, last = 0.0; // every history starts from zero (a step jumps at n = 1)
  for (long n = 1; n <= r.steps; ++n) {
    const double t = n * l.time_step;
    const double now = prescribed(l, t);
    double du_n = 0.0, du_s = 0.0;
    if (l.control == Control::normal_force) {
      const double scale = k > 0.0 ? std::fabs(now - last) / k + 1e-12 : 1e-6;
      const std::optional<double> du = increment_for_force(contact, now, scale);
      if (!du) {
        r.force_control_lost_at_s = t;
        break;
      }
      du_n = *du;
    } else if (l.control == Control::normal_displacement) {
      du_n = now - last;
    } else {
      du_s = now - last;
    }
    last = now;
    shear += du_s;
    const bool was_broken = contact.broken();
    const dem::ContactForce out = contact.advance(du_n, du_s);
    if (!was_broken && contact.broken()) r.bond_broken_at_s = t;
    const double normal_displacement = contact.overlap() - l.initial_overlap;
    const double shear_force = -out.force.x; // the resistance to b's shear displacement
    if (n % r.stride == 0) {
      r.time_s.push_back(t);
      r.normal_displacement_m.push_back(normal_displacement);
      r.normal_force_n.push_back(out.normal);
      r.shear_displacement_m.push_back(shear);
      r.shear_force_n.push_back(shear_force);
    }
    if (window > 0 && t > fit_from + 0.5 * l.time_step && t <= fit_to + 0.5 * l.time_step) {
      const bool in_shear = l.control == Control::shear_displacement;
      fit.t.push_back(t);
      fit.displacement.push_back(in_shear ? shear : normal_displacement);
      fit.force.push_back(in_shear ? shear_force : out.normal);
    }
  }
  if (window > 0 && !r.force_control_lost_at_s) r.steady = steady_state(fit, l, window);
  return r;
}

} // namespace

BenchSpec read_bench_deck(const io::DeckTable& root) {
  BenchSpec spec;
  const io::DeckTable c = root.table("contact");
  spec.law = read_contact_law(c);
  if (spec.law.from_materials)
    throw c.error("young_modulus", fmt::format("law \"{}\" takes its parameters from materials in "
                                               "a DEM deck; the bench needs young_modulus here",
                                               spec.law.info->name));
  spec.radius_a = positive(c, "radius_a", Dimension::Length);
  spec.radius_b = positive(c, "radius_b", Dimension::Length);
  const io::DeckTable t = root.table("load");
  LoadSpec& l = spec.load;
  l.control = control_from(t);
  l.history = history_from(t);
  l.amplitude = t.si_number("amplitude", l.control == Control::normal_force ? Dimension::Force
                                                                            : Dimension::Length);
  if (l.amplitude == 0.0) throw t.error("amplitude", "must not be zero");
  l.duration = positive(t, "duration", Dimension::Time);
  l.time_step = positive(t, "time_step", Dimension::Time);
  if (l.time_step > l.duration)
    throw t.error("time_step",
                  fmt::format("{:g} s is longer than duration {:g} s", l.time_step, l.duration));
  if (l.duration / l.time_step > static_cast<double>(kMaxSteps))
    throw t.error("time_step", fmt::format("{:.3g} steps; at most {} (raise time_step or shorten "
                                           "duration)",
                                           l.duration / l.time_step, kMaxSteps));
  const double stable = max_stable_step(spec.law, spec.radius_a, spec.radius_b, 0.0);
  if (l.time_step > stable)
    throw t.error("time_step", fmt::format("{:g} s is above the {} law's stable step {:g} s",
                                           l.time_step, spec.law.info->name, stable));
  if (l.history == History::sine) {
    l.frequency = positive(t, "frequency", Dimension::Frequency);
    if (l.duration * l.frequency < 2.0 - 1e-9)
      throw t.error("duration", fmt::format("{:g} s holds {:.3g} periods; a sine needs at least 2 "
                                            "for the steady-state fit",
                                            l.duration, l.duration * l.frequency));
    // The amplitude and phase fit needs the sine sampled, not aliased.
    if (l.frequency * l.time_step > 1.0 / kMinStepsPerPeriod)
      throw t.error("time_step",
                    fmt::format("{:g} s gives {:.3g} steps a period of the {:g} Hz sine; at least "
                                "{} are needed (time_step <= {:g} s)",
                                l.time_step, 1.0 / (l.frequency * l.time_step), l.frequency,
                                kMinStepsPerPeriod, 1.0 / (kMinStepsPerPeriod * l.frequency)));
  } else if (t.has("frequency")) {
    throw t.error("frequency", "only for history = \"sine\"");
  }
  l.initial_overlap = t.optional_si_number("initial_overlap", Dimension::Length).value_or(0.0);
  const double smaller = std::min(spec.radius_a, spec.radius_b);
  if (l.initial_overlap >= smaller)
    throw t.error("initial_overlap",
                  fmt::format("{:g} m must be below the smaller radius {:g} m (past it one ball's "
                              "centre lies inside the other)",
                              l.initial_overlap, smaller));
  root.finish();
  return spec;
}

BenchResult run_bench(const BenchSpec& spec) {
  return std::visit(
      [&](const auto& pair) {
        using Law = typename LawFor<std::decay_t<decltype(pair)>>::type;
        return run_law<Law>(pair, spec);
      },
      spec.law.params);
}

} // namespace mixdem::contact

#include "host/lab/emod_calibration.hpp"

#include "host/lab/emod_run.hpp"
#include "math/error.hpp"
#include "math/units.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace mixdem::lab {

namespace {

constexpr double poisson_mastic = 0.5; // eq. (9.7): nu = 0.5 for asphalt mastic

struct Residual {
  double log_modulus = 0.0, phase_deg = 0.0;
};

Residual residual(double e_star, double phase_deg, const contact::DynamicModulus& target) {
  return {std::log(e_star / target.e_star), phase_deg - target.phase_angle_deg};
}

// How far a test is from the tolerances (<= 1: within both).
double miss(const Residual& r, const CalibrationOptions& o) {
  return std::max(std::fabs(r.log_modulus) / std::log1p(o.modulus_tolerance),
                  std::fabs(r.phase_deg) / o.phase_tolerance_deg);
}

// The eight Burger's parameters of a pair by their deck names (const or not).
template <class Pair, class F> void each_parameter(Pair& p, F f) {
  for (auto [e, d] : {std::pair{&p.normal, "normal"}, std::pair{&p.shear, "shear"}}) {
    f(fmt::format("maxwell_{}_stiffness", d), e->maxwell_stiffness);
    f(fmt::format("maxwell_{}_viscosity", d), e->maxwell_viscosity);
    f(fmt::format("kelvin_{}_stiffness", d), e->kelvin_stiffness);
    f(fmt::format("kelvin_{}_viscosity", d), e->kelvin_viscosity);
  }
}

double mean_pebble_radius(const dem::Simulation& s) {
  const dem::ParticleSet p = s.particles();
  double r = 0.0;
  for (double x : p.radius)
    r += x / static_cast<double>(p.size());
  return r;
}

} // namespace

dem::BurgersLaw::Pair scaled_burgers(const dem::BurgersLaw::Pair& p, double a, double b) {
  dem::BurgersLaw::Pair q = p;
  for (dem::BurgersElement* e : {&q.normal, &q.shear}) {
    e->maxwell_stiffness *= a;
    e->kelvin_stiffness *= a;
    e->maxwell_viscosity *= a * b;
    e->kelvin_viscosity *= a * b;
  }
  return q;
}

TemperatureCalibration calibrate_temperature(const dem::Simulation& specimen, const EmodDeck& deck,
                                             double temperature_k,
                                             const std::vector<contact::DynamicModulus>& measured,
                                             const CalibrationOptions& o) {
  TemperatureCalibration c;
  c.temperature_k = temperature_k;
  c.measured = measured;
  const auto at = std::find_if(measured.begin(), measured.end(), [&](const auto& d) {
    return std::fabs(d.frequency_hz - o.frequency_hz) <= 1e-9 * o.frequency_hz;
  });
  if (at == measured.end())
    throw InputError("--frequency",
                     fmt::format("no measurement at {:g} Hz and {:g}F to calibrate against",
                                 o.frequency_hz, math::units::c_to_f(temperature_k - 273.15)));
  c.target = *at;
  c.macro = contact::fit_burgers_seed(measured, o.frequency_hz);
  c.start = contact::micro_parameters(c.macro, 2.0 * mean_pebble_radius(specimen), poisson_mastic);
  c.calibrated = c.start;

  // Jacobian of (ln |E*|, phase) in (ln a, ln b): a scales |E*| alone; b moves along the
  // frequency axis, first as the macro body does (central difference over +-5 % in ln f).
  const double h = 0.05;
  const contact::DynamicModulus up =
      contact::burgers_response(c.macro, o.frequency_hz * std::exp(h));
  const contact::DynamicModulus down =
      contact::burgers_response(c.macro, o.frequency_hz * std::exp(-h));
  double j[2][2] = {{1.0, std::log(up.e_star / down.e_star) / (2.0 * h)},
                    {0.0, (up.phase_angle_deg - down.phase_angle_deg) / (2.0 * h)}};

  EmodDeck d = deck;
  MasticAtTemperature* mastic = nullptr;
  for (MasticAtTemperature& m : d.emod.temperatures)
    if (std::fabs(m.temperature_k - temperature_k) < 0.01) mastic = &m;
  if (!mastic) {
    d.emod.temperatures.push_back({temperature_k, c.start});
    mastic = &d.emod.temperatures.back();
  }
  double x[2] = {0.0, 0.0}; // ln a, ln b
  double best_miss = 0.0;
  Residual last;
  for (int k = 0; k < o.max_tests; ++k) {
    mastic->burgers = scaled_burgers(c.start, std::exp(x[0]), std::exp(x[1]));
    const ConditionResult r =
        run_condition(specimen, d, {temperature_k, o.frequency_hz}, o.progress);
    c.tests.push_back(
        {std::exp(x[0]), std::exp(x[1]), r.analysis.fit.e_star, r.analysis.fit.phase_deg});
    if (o.progress)
      std::fprintf(stderr, "calibrate: test %d, a = %.5g, b = %.5g: %.5g MPa, %.2f deg\n", k + 1,
                   std::exp(x[0]), std::exp(x[1]), r.analysis.fit.e_star * 1e-6,
                   r.analysis.fit.phase_deg);
    const Residual now = residual(r.analysis.fit.e_star, r.analysis.fit.phase_deg, c.target);
    if (k == 0 || miss(now, o) < best_miss) {
      best_miss = miss(now, o);
      c.best = c.tests.size() - 1;
      c.calibrated = mastic->burgers;
    }
    if (miss(now, o) <= 1.0) {
      c.converged = true;
      break;
    }
    if (k > 0) { // Broyden: J += (dr - J dx) dx^T / |dx|^2
      const double dx[2] = {
          std::log(c.tests[k].stiffness_factor / c.tests[k - 1].stiffness_factor),
          std::log(c.tests[k].relaxation_factor / c.tests[k - 1].relaxation_factor)};
      const double dr[2] = {now.log_modulus - last.log_modulus, now.phase_deg - last.phase_deg};
      const double n2 = dx[0] * dx[0] + dx[1] * dx[1];
      for (int i = 0; i < 2; ++i) {
        const double u = dr[i] - (j[i][0] * dx[0] + j[i][1] * dx[1]);
        for (int m = 0; m < 2; ++m)
          j[i][m] += u * dx[m] / n2;
      }
    }
    last = now;
    // Newton step J dx = -r, shortened along its direction until the stiffness factor moves at
    // most x30 per test (|E*| is linear in it) and the relaxation factor x4 (the phase is not, in
    // ln f): clipping one component alone would leave the other's compensation for the full
    // step (on the tiny specimen at 70 F that never converged).
    const double det = j[0][0] * j[1][1] - j[0][1] * j[1][0];
    double step[2] = {-now.log_modulus / j[0][0], 0.0};
    if (std::fabs(det) > 1e-12) {
      step[0] = (-now.log_modulus * j[1][1] + now.phase_deg * j[0][1]) / det;
      step[1] = (-now.phase_deg * j[0][0] + now.log_modulus * j[1][0]) / det;
    }
    const double shrink = std::min({1.0, std::log(30.0) / std::max(std::fabs(step[0]), 1e-300),
                                    std::log(4.0) / std::max(std::fabs(step[1]), 1e-300)});
    x[0] += shrink * step[0];
    x[1] += shrink * step[1];
  }
  return c;
}

std::string calibrated_toml(const std::vector<TemperatureCalibration>& cs, double calibration_hz) {
  std::string t =
      fmt::format("# The mastic's Burger's contact parameters calibrated by `mixdem emod "
                  "calibrate` at {:g} Hz\n# (read by [emod] parameters = \"<this "
                  "file>\"; SI: N/m and N s/m per contact).\n",
                  calibration_hz);
  for (const TemperatureCalibration& c : cs) {
    const CalibrationTest& last = c.tests[c.best];
    t += fmt::format("\n# {:g}F: measured {:.6g} MPa, {:.2f} deg; virtual {:.6g} MPa, {:.2f} deg "
                     "after {} tests{}\n[[emod.temperature]]\ntemperature = \"{:g} F\"\nlaw = "
                     "\"burgers\"\n",
                     std::round(math::units::c_to_f(c.temperature_k - 273.15) * 100.0) / 100.0,
                     c.target.e_star * 1e-6, c.target.phase_angle_deg, last.e_star * 1e-6,
                     last.phase_deg, c.tests.size(), c.converged ? "" : " (not converged)",
                     std::round(math::units::c_to_f(c.temperature_k - 273.15) * 100.0) / 100.0);
    each_parameter(c.calibrated, [&](const std::string& key, double v) {
      t += fmt::format("{} = {:.9g}\n", key, v);
    });
  }
  return t;
}

nlohmann::json calibration_json(const TemperatureCalibration& c) {
  nlohmann::json tests = nlohmann::json::array();
  for (const CalibrationTest& t : c.tests)
    tests.push_back({{"stiffness_factor", t.stiffness_factor},
                     {"relaxation_factor", t.relaxation_factor},
                     {"e_star_mpa", t.e_star * 1e-6},
                     {"phase_angle_deg", t.phase_deg}});
  nlohmann::json macro = nlohmann::json::array();
  for (const contact::DynamicModulus& m : c.measured) {
    const contact::DynamicModulus p = contact::burgers_response(c.macro, m.frequency_hz);
    macro.push_back({{"frequency_hz", m.frequency_hz},
                     {"measured_e_star_mpa", m.e_star * 1e-6},
                     {"measured_phase_angle_deg", m.phase_angle_deg},
                     {"macro_e_star_mpa", p.e_star * 1e-6},
                     {"macro_phase_angle_deg", p.phase_angle_deg}});
  }
  nlohmann::json calibrated = nlohmann::json::object();
  each_parameter(c.calibrated, [&](const std::string& key, double v) { calibrated[key] = v; });
  return {{"temperature_f", math::units::c_to_f(c.temperature_k - 273.15)},
          {"calibration_frequency_hz", c.target.frequency_hz},
          {"best_test", c.best},
          {"calibrated_parameters", calibrated},
          {"measured_e_star_mpa", c.target.e_star * 1e-6},
          {"measured_phase_angle_deg", c.target.phase_angle_deg},
          {"converged", c.converged},
          {"tests", tests},
          {"macro_burgers",
           {{"maxwell_stiffness_mpa", c.macro.maxwell_stiffness * 1e-6},
            {"maxwell_viscosity_mpa_s", c.macro.maxwell_viscosity * 1e-6},
            {"kelvin_stiffness_mpa", c.macro.kelvin_stiffness * 1e-6},
            {"kelvin_viscosity_mpa_s", c.macro.kelvin_viscosity * 1e-6}}},
          {"macro_predictions", macro}};
}

TemperatureCalibration calibration_from_json(const nlohmann::json& row) {
  TemperatureCalibration c;
  c.temperature_k = math::units::f_to_c(row.at("temperature_f").get<double>()) + 273.15;
  c.target = {row.at("calibration_frequency_hz").get<double>(),
              row.at("measured_e_star_mpa").get<double>() * 1e6,
              row.at("measured_phase_angle_deg").get<double>()};
  for (const nlohmann::json& t : row.at("tests"))
    c.tests.push_back(
        {t.at("stiffness_factor").get<double>(), t.at("relaxation_factor").get<double>(),
         t.at("e_star_mpa").get<double>() * 1e6, t.at("phase_angle_deg").get<double>()});
  c.best = row.at("best_test").get<std::size_t>();
  if (c.best >= c.tests.size())
    throw InputError("best_test",
                     fmt::format("{} is not one of the {} tests", c.best, c.tests.size()));
  c.converged = row.at("converged").get<bool>();
  const nlohmann::json& p = row.at("calibrated_parameters");
  each_parameter(c.calibrated,
                 [&](const std::string& key, double& v) { v = p.at(key).get<double>(); });
  return c;
}

} // namespace mixdem::lab

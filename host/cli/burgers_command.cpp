// mixdem burgers fit: the seed's Burger's calibration (9.3) from measured |E*| and phase angle at
// one temperature, macro constants, micro contact parameters (9.7a-d) and predictions.
#include "host/cli/commands_list.hpp"
#include "host/cli/csv_columns.hpp"
#include "host/cli/output.hpp"
#include "host/contact/burgers_fit.hpp"
#include "host/io/atomic_file.hpp"
#include "math/error.hpp"
#include "math/units.hpp"

#include <fmt/format.h>

#include <cmath>
#include <memory>
#include <optional>

namespace mixdem::cli {

namespace {

using math::units::Dimension;
using math::units::pa_to_mpa;

struct FitOptions {
  std::string data;
  std::string method = "seed";
  double calibration_hz = 1.0;
  std::string contact_length;
  double poisson = 0.5;
  bool poisson_given = false;
  std::vector<double> at;
  std::string temperature;
  std::string output;
};

struct Selection {
  std::vector<contact::DynamicModulus> points;
  std::optional<double> temperature_k;
};

std::string temperature_text(double k) {
  return fmt::format("{:g} F ({:g} C)", math::units::c_to_f(math::units::k_to_c(k)),
                     math::units::k_to_c(k));
}

Selection read_points(const FitOptions& o) {
  const CsvColumns t = CsvColumns::load(o.data);
  const auto freq = t.numbers("frequency_hz");
  const auto e = t.required_quantity("e_star", Dimension::Pressure, pressure_units());
  const auto delta = t.numbers("phase_angle_deg");
  const auto temp = t.quantity("temperature", Dimension::Temperature, temperature_units());
  std::optional<double> wanted;
  if (!o.temperature.empty())
    wanted = math::units::parse_quantity(o.temperature, Dimension::Temperature, "--temperature");
  std::vector<double> temperatures;
  if (temp)
    for (double k : *temp)
      if (std::none_of(temperatures.begin(), temperatures.end(),
                       [&](double x) { return std::fabs(x - k) < 0.01; }))
        temperatures.push_back(k);
  if (wanted && !temp)
    throw InputError("--temperature", o.data + " has no temperature_f or temperature_c column");
  if (!wanted && temperatures.size() > 1) {
    std::string list;
    for (double k : temperatures)
      list += (list.empty() ? "" : ", ") + temperature_text(k);
    throw InputError("--temperature",
                     fmt::format("{} holds {} temperatures ({}); pick one, e.g. --temperature 70F",
                                 o.data, temperatures.size(), list));
  }
  Selection s;
  if (!temperatures.empty()) s.temperature_k = wanted ? *wanted : temperatures.front();
  for (std::size_t i = 0; i < t.rows(); ++i)
    if (!temp || std::fabs((*temp)[i] - *s.temperature_k) < 0.01)
      s.points.push_back({freq[i], e[i], delta[i]});
  if (s.points.empty()) {
    std::string list;
    for (double k : temperatures)
      list += (list.empty() ? "" : ", ") + temperature_text(k);
    throw InputError("--temperature", fmt::format("no rows at {} in {} (it holds {})",
                                                  temperature_text(*wanted), o.data, list));
  }
  return s;
}

nlohmann::json macro_json(const contact::MacroBurgers& m) {
  return {{"maxwell_stiffness_mpa", pa_to_mpa(m.maxwell_stiffness)},
          {"maxwell_viscosity_mpa_s", pa_to_mpa(m.maxwell_viscosity)},
          {"kelvin_stiffness_mpa", pa_to_mpa(m.kelvin_stiffness)},
          {"kelvin_viscosity_mpa_s", pa_to_mpa(m.kelvin_viscosity)}};
}

nlohmann::json micro_json(const dem::BurgersLaw::Pair& p, double length, double poisson) {
  nlohmann::json j{{"contact_length_m", length}, {"poisson_ratio", poisson}};
  for (auto [e, d] : {std::pair{&p.normal, "normal"}, std::pair{&p.shear, "shear"}}) {
    j[fmt::format("maxwell_{}_stiffness", d)] = e->maxwell_stiffness;
    j[fmt::format("maxwell_{}_viscosity", d)] = e->maxwell_viscosity;
    j[fmt::format("kelvin_{}_stiffness", d)] = e->kelvin_stiffness;
    j[fmt::format("kelvin_{}_viscosity", d)] = e->kelvin_viscosity;
  }
  return j;
}

int run_fit(const FitOptions& o, const CliContext& ctx) {
  if (o.method != "seed" && o.method != "least-squares")
    throw InputError("--method", fmt::format("'{}' is not seed | least-squares", o.method));
  // The range of the lab tests' frequencies (emod, emod calibrate).
  if (!(o.calibration_hz > 0.0 && o.calibration_hz <= 1000.0))
    throw InputError("--calibration-frequency",
                     fmt::format("must lie in (0, 1000] Hz, got {:g}", o.calibration_hz));
  for (double f : o.at)
    if (!(f > 0.0 && f <= 1000.0))
      throw InputError("--at", fmt::format("frequencies must lie in (0, 1000] Hz, got {:g}", f));
  if (o.poisson_given && o.contact_length.empty())
    throw InputError("--poisson", "applies to the micro parameters of eqs. (9.7a-d), which need "
                                  "--contact-length too");
  std::optional<double> length;
  if (!o.contact_length.empty()) {
    // A bare number is metres; the unit parser reports a malformed or overflowing number.
    const bool bare = o.contact_length.find_first_not_of("0123456789.eE+-") == std::string::npos;
    length = math::units::parse_quantity(o.contact_length + (bare ? " m" : ""), Dimension::Length,
                                         "--contact-length");
  }
  const Selection sel = read_points(o);
  contact::MacroBurgers macro;
  nlohmann::json j;
  std::string text;
  if (o.method == "seed") {
    macro = contact::fit_burgers_seed(sel.points, o.calibration_hz);
    text = fmt::format("Burger's body by the seed's method (eq. 9.9, K_k and C_k from (9.5)-(9.6) "
                       "at {:g} Hz)\n",
                       o.calibration_hz);
  } else {
    const contact::LeastSquaresFit fit =
        contact::fit_burgers_least_squares(sel.points, o.calibration_hz);
    macro = fit.macro;
    j["fit"] = {{"rms_log_modulus", fit.rms_log_modulus},
                {"rms_phase_angle_deg", fit.rms_phase_deg},
                {"converged", fit.converged}};
    text = fmt::format("Burger's body by least squares over {} frequencies (ln|E*| and phase in "
                       "rad, equal weights): RMS ln|E*| {:.4f}, RMS phase {:.2f} deg{}\n",
                       sel.points.size(), fit.rms_log_modulus, fit.rms_phase_deg,
                       fit.converged ? "" : " (not converged)");
  }
  j["method"] = o.method;
  if (sel.temperature_k) j["temperature_c"] = math::units::k_to_c(*sel.temperature_k);
  j["macro"] = macro_json(macro);
  if (sel.temperature_k) text += "Temperature " + temperature_text(*sel.temperature_k) + "\n";
  text += fmt::format("  K_m {:.6g} MPa, C_m {:.6g} MPa s, K_k {:.6g} MPa, C_k {:.6g} MPa s\n",
                      pa_to_mpa(macro.maxwell_stiffness), pa_to_mpa(macro.maxwell_viscosity),
                      pa_to_mpa(macro.kelvin_stiffness), pa_to_mpa(macro.kelvin_viscosity));
  std::string toml;
  if (length) {
    const dem::BurgersLaw::Pair micro = contact::micro_parameters(macro, *length, o.poisson);
    j["micro"] = micro_json(micro, *length, o.poisson);
    toml = contact::micro_toml(micro, *length, o.poisson);
    text +=
        "\nMicro parameters (TOML for [contact] of mixdem contact and DEM law tables):\n" + toml;
  } else {
    j["micro"] = nullptr;
    text += "\n(give --contact-length R_A+R_B for the micro parameters of eqs. 9.7a-d)\n";
  }
  text += fmt::format("\n{:>14} {:>16} {:>16} {:>14} {:>14}\n", "frequency_hz", "measured_mpa",
                      "predicted_mpa", "measured_deg", "predicted_deg");
  for (const contact::DynamicModulus& d : sel.points) {
    const contact::DynamicModulus p = contact::burgers_response(macro, d.frequency_hz);
    text +=
        fmt::format("{:>14g} {:>16.6g} {:>16.6g} {:>14.2f} {:>14.2f}\n", d.frequency_hz,
                    pa_to_mpa(d.e_star), pa_to_mpa(p.e_star), d.phase_angle_deg, p.phase_angle_deg);
  }
  nlohmann::json predicted = nlohmann::json::array();
  std::vector<double> at = o.at;
  if (at.empty())
    for (const contact::DynamicModulus& d : sel.points)
      at.push_back(d.frequency_hz);
  else
    text +=
        fmt::format("\n{:>14} {:>16} {:>14}\n", "frequency_hz", "predicted_mpa", "predicted_deg");
  for (double f : at) {
    const contact::DynamicModulus p = contact::burgers_response(macro, f);
    predicted.push_back({{"frequency_hz", f},
                         {"e_star_mpa", pa_to_mpa(p.e_star)},
                         {"phase_angle_deg", p.phase_angle_deg}});
    if (!o.at.empty())
      text +=
          fmt::format("{:>14g} {:>16.6g} {:>14.2f}\n", f, pa_to_mpa(p.e_star), p.phase_angle_deg);
  }
  j["predicted"] = predicted;
  const std::string out = ctx.json ? json_text(j) : text;
  if (!o.output.empty()) {
    if (toml.empty())
      throw InputError("--output", "needs --contact-length (it writes the micro parameters)");
    io::write_file_atomically(o.output, "[contact]\n" + toml);
  }
  print_all(out);
  return 0;
}

} // namespace

Command register_burgers(Subcommand app) {
  Subcommand sub = app.add_subcommand("burgers", "Burger's contact model tools (seed 9.3)");
  sub.require_subcommand(1);
  Subcommand fit = sub.add_subcommand(
      "fit", "Calibrate the Burger's body to measured |E*| and phase angle at one temperature\n"
             "(seed 9.3) and give the contact parameters of eqs. (9.7a-d)");
  fit.footer("CSV columns: temperature_f or temperature_c (optional), frequency_hz, e_star_mpa "
             "(or _psi, _pa, ...),\nphase_angle_deg.\nExit status: 0, or 2 for bad input or no "
             "solution (nothing written).\n\nExamples:\n"
             "  mixdem burgers fit inputs/mastercurve/table_9_3_estar.csv --temperature 70F\n"
             "  mixdem burgers fit inputs/mastercurve/table_9_3_estar.csv --temperature 40F "
             "--contact-length 4mm --at 10,5,0.5 --json");
  auto o = std::make_shared<FitOptions>();
  fit.add_option("data", o->data, "CSV of measured |E*| and phase angle").required();
  fit.add_option("--method", o->method, "seed (default: eq. 9.9 + 9.5-9.6) or least-squares");
  fit.add_option(
      "--calibration-frequency", o->calibration_hz,
      "Frequency (Hz) whose |E*| and phase give K_k, C_k in the seed method (default 1)");
  fit.add_option("--contact-length", o->contact_length,
                 "L = R_A + R_B for eqs. (9.7a-d), e.g. 4mm (a bare number is m)");
  const Option poisson =
      fit.add_option("--poisson", o->poisson, "Poisson's ratio of eqs. (9.7a-d) (default 0.5)");
  fit.add_option("--at", o->at, "Frequencies (Hz) to predict |E*| and phase at, e.g. 10,5,0.5")
      .delimiter(',');
  fit.add_option("--temperature", o->temperature,
                 "Temperature to pick from a multi-temperature file, e.g. 70F");
  fit.add_option("-o,--output", o->output, "Write the micro parameters as a [contact] TOML table");
  return {sub, [fit, o, poisson](const CliContext& ctx) {
            o->poisson_given = poisson.given();
            if (fit.parsed()) return run_fit(*o, ctx);
            return 2;
          }};
}

} // namespace mixdem::cli

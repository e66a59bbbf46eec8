// `mixdem emod calibrate`: the mastic's Burger's parameters per temperature calibrated on the
// virtual specimen against measured |E*| and phase angle at one frequency (host/lab/
// emod_calibration.hpp), written as [[emod.temperature]] tables; other frequencies are then
// predictions, printed beside the measurements and the macro Burger's body.
#include "host/cli/dem/emod_calibrate.hpp"
#include "host/cli/csv_columns.hpp"
#include "host/cli/dem/quantity_list.hpp"
#include "host/cli/output.hpp"
#include "host/dem/kokkos_session.hpp"
#include "host/io/atomic_file.hpp"
#include "host/io/earlier_run.hpp"
#include "host/lab/emod_calibration.hpp"
#include "host/lab/emod_run.hpp"
#include "host/lab/fahrenheit.hpp"
#include "host/lab/loading_model.hpp"
#include "host/lab/specimen_run.hpp"
#include "math/error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <memory>

namespace mixdem::cli {

namespace {

using math::units::Dimension;

struct CalibrateOptions {
  std::string deck, data, output, temperatures, predict;
  double calibration_hz = 1.0;
  int max_tests = 6;
  bool quiet = false;
};

// The rows of `path` at each temperature (temperature_f or _c, frequency_hz, e_star_<unit>,
// phase_angle_deg).
std::vector<std::vector<contact::DynamicModulus>> measured_at(const std::string& path,
                                                              const std::vector<double>& temps) {
  const CsvColumns t = CsvColumns::load(path);
  const auto temp = t.required_quantity("temperature", Dimension::Temperature, temperature_units());
  const auto freq = t.numbers("frequency_hz");
  const auto e = t.required_quantity("e_star", Dimension::Pressure, pressure_units());
  const auto delta = t.numbers("phase_angle_deg");
  std::vector<std::vector<contact::DynamicModulus>> out;
  for (double k : temps) {
    out.emplace_back();
    for (std::size_t i = 0; i < t.rows(); ++i)
      if (std::fabs(temp[i] - k) < 0.01) out.back().push_back({freq[i], e[i], delta[i]});
    if (out.back().empty())
      throw InputError("--temperature",
                       fmt::format("no measurements at {:g}F in {}", lab::fahrenheit(k), path));
  }
  return out;
}

using Calibrated = std::pair<lab::TemperatureCalibration, nlohmann::json>; // and its json row

// The temperatures an earlier run in `dir` calibrated against the same data at the same
// frequency, less those this run calibrates again: a grid calibrated one temperature at a time
// keeps them in calibration.toml and calibration.json. An unreadable one keeps none.
std::vector<Calibrated> earlier_calibrations(const std::filesystem::path& dir,
                                             const std::string& data, double frequency_hz,
                                             const std::vector<double>& temps) {
  std::vector<Calibrated> out;
  const std::filesystem::path file = dir / "calibration.json";
  if (!std::filesystem::exists(file)) return out;
  std::ifstream in(file);
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  try {
    if (j.is_discarded()) throw std::runtime_error("not JSON");
    if (j.at("calibration_data") != data || j.at("calibration_frequency_hz") != frequency_hz)
      return out; // another calibration: this run replaces it
    for (const nlohmann::json& row : j.at("temperatures")) {
      lab::TemperatureCalibration c = lab::calibration_from_json(row);
      if (std::none_of(temps.begin(), temps.end(),
                       [&](double t) { return std::fabs(t - c.temperature_k) < 0.01; }))
        out.emplace_back(std::move(c), row);
    }
  } catch (const std::exception& e) {
    // Set aside with the rest of the earlier run's files (previous/), not lost: only its
    // temperatures are not kept.
    std::fprintf(stderr,
                 "mixdem: warning: cannot read the earlier calibration '%s' (%s): none of its "
                 "temperatures is kept\n",
                 file.string().c_str(), e.what());
    out.clear();
  }
  return out;
}

int run_calibrate(const CalibrateOptions& o, const CliContext& ctx) {
  const lab::EmodDeck deck = lab::load_emod_deck(o.deck);
  const std::string data = o.data.empty() ? deck.emod.calibration_data : o.data;
  if (data.empty())
    throw InputError("emod.calibration_data",
                     "the deck names no measurements to calibrate against: add [emod] "
                     "calibration_data = \"<csv>\" or give --data");
  if (!(o.calibration_hz > 0.0 && o.calibration_hz <= 1000.0))
    throw InputError("--calibration-frequency",
                     fmt::format("must lie in (0, 1000] Hz, got {:g}", o.calibration_hz));
  if (o.max_tests < 1 || o.max_tests > 50)
    throw InputError("--max-tests", fmt::format("must lie in [1, 50], got {}", o.max_tests));
  std::vector<double> temps;
  if (!o.temperatures.empty())
    temps = quantity_list(o.temperatures, Dimension::Temperature, "--temperature");
  else
    for (const lab::MasticAtTemperature& m : deck.emod.temperatures)
      temps.push_back(m.temperature_k);
  std::vector<double> predict;
  if (!o.predict.empty()) predict = quantity_list(o.predict, Dimension::Frequency, "--predict");
  for (double f : predict)
    if (!(f > 0.0 && f <= 1000.0))
      throw InputError("--predict", fmt::format("must lie in (0, 1000] Hz, got {:g} Hz", f));
  const auto measured = measured_at(data, temps);
  for (const auto& m : measured)
    contact::fit_burgers_seed(m, o.calibration_hz); // refused here, before anything runs

  lab::CalibrationOptions co;
  co.frequency_hz = o.calibration_hz;
  co.max_tests = o.max_tests;
  co.progress = !o.quiet;
  const std::filesystem::path dir = lab::specimen_output_directory(deck.specimen, {o.output});
  const std::filesystem::path parameters = dir / "calibration.toml";
  std::error_code ec;
  if (!deck.emod.parameters_file.empty() &&
      std::filesystem::equivalent(deck.emod.parameters_file, parameters, ec))
    throw InputError("emod.parameters",
                     fmt::format("'{}' is the file this calibration writes; copy it elsewhere or "
                                 "choose another --output",
                                 deck.emod.parameters_file));
  dem::ensure_kokkos_initialized();
  std::vector<Calibrated> done = earlier_calibrations(dir, data, o.calibration_hz, temps);
  const lab::TestSpecimen made = lab::test_specimen(deck.specimen, dir);
  // An earlier calibration's files would pass for this one's if it stops early.
  io::note_set_aside(
      io::set_aside_earlier_run(
          dir,
          [](const std::string& f) { return f == "calibration.toml" || f == "calibration.json"; },
          {}, "output.directory"),
      dir);
  const dem::Simulation& specimen = made.simulation;
  nlohmann::json j;
  j["deck_file"] = deck.specimen.file;
  j["calibration_data"] = data;
  j["calibration_frequency_hz"] = o.calibration_hz;
  j["parameters_file"] = parameters.string();
  j["temperatures"] = nlohmann::json::array();
  std::string text;
  for (const Calibrated& c : done)
    text +=
        fmt::format("{:g}F: kept from an earlier run\n", lab::fahrenheit(c.first.temperature_k));
  for (std::size_t i = 0; i < temps.size(); ++i) {
    const lab::TemperatureCalibration c =
        lab::calibrate_temperature(specimen, deck, temps[i], measured[i], co);
    nlohmann::json row = lab::calibration_json(c);
    text += fmt::format("{:g}F at {:g} Hz: measured {:.5g} MPa, {:.2f} deg\n",
                        lab::fahrenheit(c.temperature_k), o.calibration_hz, c.target.e_star * 1e-6,
                        c.target.phase_angle_deg);
    for (const lab::CalibrationTest& t : c.tests)
      text += fmt::format("  a = {:<10.5g} b = {:<10.5g} virtual {:.5g} MPa, {:.2f} deg\n",
                          t.stiffness_factor, t.relaxation_factor, t.e_star * 1e-6, t.phase_deg);
    text += c.converged ? "  calibrated\n" : "  NOT converged: the closest test is kept\n";
    // Predictions: the calibrated specimen at other frequencies, beside the measurements and the
    // macro Burger's body (eq. 9.5-9.6 with the seed fit).
    lab::EmodDeck calibrated = deck;
    bool found = false;
    for (lab::MasticAtTemperature& m : calibrated.emod.temperatures)
      if (std::fabs(m.temperature_k - c.temperature_k) < 0.01) {
        m.burgers = c.calibrated;
        found = true;
      }
    if (!found) calibrated.emod.temperatures.push_back({c.temperature_k, c.calibrated});
    row["predictions"] = nlohmann::json::array();
    for (double f : predict) {
      const lab::ConditionResult r =
          lab::run_condition(specimen, calibrated, {c.temperature_k, f}, co.progress);
      const contact::DynamicModulus macro = contact::burgers_response(c.macro, f);
      nlohmann::json p{{"frequency_hz", f},
                       {"e_star_mpa", r.analysis.fit.e_star * 1e-6},
                       {"phase_angle_deg", r.analysis.fit.phase_deg},
                       {"macro_e_star_mpa", macro.e_star * 1e-6},
                       {"macro_phase_angle_deg", macro.phase_angle_deg}};
      text += fmt::format("  predicted {:g} Hz: virtual {:.5g} MPa, {:.2f} deg; macro Burger's "
                          "{:.5g} MPa, {:.2f} deg",
                          f, r.analysis.fit.e_star * 1e-6, r.analysis.fit.phase_deg,
                          macro.e_star * 1e-6, macro.phase_angle_deg);
      for (const contact::DynamicModulus& m : c.measured)
        if (std::fabs(m.frequency_hz - f) <= 1e-9 * f) {
          p["measured_e_star_mpa"] = m.e_star * 1e-6;
          p["measured_phase_angle_deg"] = m.phase_angle_deg;
          text +=
              fmt::format("; measured {:.5g} MPa, {:.2f} deg", m.e_star * 1e-6, m.phase_angle_deg);
        }
      text += "\n";
      row["predictions"].push_back(p);
    }
    done.emplace_back(c, row);
    // Written after each temperature, in temperature order: a stopped run keeps what it
    // calibrated, and the next one what both did.
    std::sort(done.begin(), done.end(), [](const Calibrated& a, const Calibrated& b) {
      return a.first.temperature_k < b.first.temperature_k;
    });
    std::vector<lab::TemperatureCalibration> tables;
    j["temperatures"] = nlohmann::json::array();
    for (const Calibrated& d : done) {
      tables.push_back(d.first);
      j["temperatures"].push_back(d.second);
    }
    io::write_file_atomically((dir / "calibration.toml").string(),
                              lab::calibrated_toml(tables, o.calibration_hz));
    io::write_file_atomically((dir / "calibration.json").string(), j.dump(2) + "\n");
  }
  text += fmt::format("parameters in {} (read them with [emod] parameters = \"<path>\")\n",
                      (dir / "calibration.toml").string());
  print_result(ctx.json, j, text);
  return 0;
}

} // namespace

Command register_emod_calibrate(Subcommand emod) {
  Subcommand sub = emod.add_subcommand(
      "calibrate",
      "Calibrate the mastic's Burger's parameters on the virtual specimen: at each temperature, "
      "start from the seed's fit (mixdem burgers fit, eq. 9.7) and adjust the stiffness and "
      "relaxation-time factors by virtual tests (Newton / Broyden) until |E*| is within 3 % and "
      "the phase within 1 degree of the measurement at the calibration frequency; writes "
      "<output>/calibration.toml ([[emod.temperature]] tables) and calibration.json.\n"
      "Example: mixdem emod calibrate inputs/dem/emod_c1_small.toml --temperature 70F");
  auto o = std::make_shared<CalibrateOptions>();
  sub.add_option("deck", o->deck, "Emod deck (TOML)").required();
  sub.add_option("--data", o->data,
                 "CSV of measured |E*| and phase angle (default: the deck's [emod] "
                 "calibration_data)");
  sub.add_option("--calibration-frequency", o->calibration_hz,
                 "Frequency (Hz) of the calibration point at each temperature (default 1)");
  sub.add_option("--temperature", o->temperatures,
                 "Temperatures with their unit, comma-separated (default: the deck's)");
  sub.add_option("--predict", o->predict,
                 "Frequencies to predict after calibrating, with their unit, e.g. 25Hz,0.1Hz");
  sub.add_option("--max-tests", o->max_tests, "Virtual tests per temperature at most (6)");
  sub.add_option("--output", o->output, "Output folder (default: the deck's [output])");
  sub.add_flag("--quiet", o->quiet, "No progress lines on stderr");
  return {sub, [o](const CliContext& ctx) { return run_calibrate(*o, ctx); }};
}

} // namespace mixdem::cli

#include "host/lab/emod_master_curve.hpp"

#include "host/io/line_plot.hpp"
#include "math/units.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>

namespace mixdem::lab {

std::optional<EmodMasterCurves> emod_master_curves(const nlohmann::json& results,
                                                   const std::filesystem::path& plot_stem) {
  std::vector<mix::ModulusPoint> points;
  std::vector<double> phases;
  std::map<double, int> temperatures;
  for (const nlohmann::json& r : results) {
    const double k = math::units::f_to_c(r["temperature_f"].get<double>()) + 273.15;
    points.push_back({k, r["frequency_hz"].get<double>(), r["e_star_mpa"].get<double>() * 1e6});
    phases.push_back(r["phase_angle_deg"].get<double>());
    ++temperatures[std::round(k * 100.0)];
  }
  if (points.size() < 7 || temperatures.size() < 2) return std::nullopt;
  EmodMasterCurves out;
  out.fit = mix::fit_mixture_master_curve(points);
  const mix::MixtureFit& fit = out.fit;
  out.points = nlohmann::json::array();
  io::LinePlot modulus;
  modulus.title = "|E*| master curve (virtual specimen)";
  modulus.x_label = "reduced frequency (Hz)";
  modulus.y_label = "|E*| (MPa)";
  modulus.log_x = modulus.log_y = true;
  io::LinePlot phase = modulus;
  phase.title = "Phase angle at the |E*| shift factors";
  phase.log_y = false;
  phase.y_label = "phase angle (deg)";
  std::map<double, std::size_t> series_of; // temperature -> series index
  double lo = 1e300, hi = -1e300;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const mix::ModulusPoint& p = points[i];
    const double log_fr =
        mix::log_reduced_frequency(fit.curve.shift, p.temperature_k, p.frequency_hz);
    lo = std::min(lo, log_fr);
    hi = std::max(hi, log_fr);
    const double key = std::round(p.temperature_k * 100.0);
    if (!series_of.count(key)) {
      series_of[key] = modulus.series.size();
      io::PlotSeries s;
      s.label = fmt::format("{:g} F", std::round(math::units::c_to_f(p.temperature_k - 273.15)));
      s.points = true;
      modulus.series.push_back(s);
      phase.series.push_back(s);
    }
    const std::size_t s = series_of[key];
    modulus.series[s].x.push_back(std::pow(10.0, log_fr));
    modulus.series[s].y.push_back(p.modulus_pa * 1e-6);
    phase.series[s].x.push_back(std::pow(10.0, log_fr));
    phase.series[s].y.push_back(phases[i]);
    out.points.push_back(
        {{"temperature_f", math::units::c_to_f(p.temperature_k - 273.15)},
         {"frequency_hz", p.frequency_hz},
         {"reduced_frequency_hz", std::pow(10.0, log_fr)},
         {"e_star_mpa", p.modulus_pa * 1e-6},
         {"sigmoid_e_star_mpa", mix::evaluate(fit.curve, p.temperature_k, p.frequency_hz) * 1e-6},
         {"phase_angle_deg", phases[i]}});
  }
  io::PlotSeries curve;
  curve.label = "sigmoid";
  const double tr = fit.curve.shift.reference_temperature_k;
  for (int k = 0; k <= 40; ++k) {
    const double log_fr = lo - 0.5 + (hi - lo + 1.0) * k / 40.0;
    curve.x.push_back(std::pow(10.0, log_fr));
    curve.y.push_back(mix::evaluate(fit.curve, tr, std::pow(10.0, log_fr)) * 1e-6);
  }
  modulus.series.push_back(curve);
  io::write_line_plot(modulus, plot_stem.string() + "_modulus");
  io::write_line_plot(phase, plot_stem.string() + "_phase");
  out.plots = {plot_stem.string() + "_modulus.svg", plot_stem.string() + "_phase.svg"};
  return out;
}

} // namespace mixdem::lab

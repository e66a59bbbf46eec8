#include "host/sweep/response_plots.hpp"

#include "host/io/line_plot.hpp"
#include "math/error.hpp"
#include "math/units.hpp"

#include <algorithm>
#include <cctype>
#include <numeric>
#include <utility>

namespace mixdem::sweep {

namespace fs = std::filesystem;

namespace {
// File names from column names: letters, digits, '.', '-' and '_' kept, the rest '_'.
std::string file_part(const std::string& s) {
  std::string out = s;
  for (char& c : out)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '-' && c != '_') c = '_';
  return out;
}

fs::path plot_folder(const fs::path& output) {
  std::error_code ec;
  fs::create_directories(output / "plots", ec);
  if (ec) throw InputError("--output", "cannot create '" + (output / "plots").string() + "'");
  return output / "plots";
}

// A gradation axis given as offsets is plotted against the passing it asks for.
double base_passing(const SweepDeck& deck, const Axis& a) {
  if (!a.gradation || !a.gradation->offsets) return 0.0;
  const toml::node* n = find_key(deck.base, a.key)->as_array()->get(a.gradation->sieve);
  if (auto i = n->value_exact<std::int64_t>()) return static_cast<double>(*i);
  return n->value_or(0.0);
}

// Measured points in order of x.
io::PlotSeries sorted_points(const std::string& label, std::vector<std::pair<double, double>> xy) {
  std::sort(xy.begin(), xy.end());
  io::PlotSeries s{label, {}, {}, true};
  for (const auto& [x, y] : xy) {
    s.x.push_back(x);
    s.y.push_back(y);
  }
  return s;
}

// One at a time, axis k's plot holds the base point and the cases that vary k alone.
bool on_axis_line(const SweepDeck& deck, std::size_t index, std::size_t k) {
  if (deck.plan != Plan::one_at_a_time) return true;
  const std::optional<std::size_t> varied = one_at_a_time_axis(deck.axes, index);
  return !varied || *varied == k;
}

std::string axis_label(const Axis& a) {
  if (a.gradation) return "passing " + a.name.substr(a.name.find('_') + 1) + " mm (%)";
  return a.name;
}
} // namespace

std::vector<fs::path> plot_case_responses(const SweepDeck& deck,
                                          const std::vector<CaseRecord>& records,
                                          const fs::path& output) {
  std::vector<fs::path> stems;
  const fs::path dir = plot_folder(output);
  for (std::size_t k = 0; k < deck.axes.size(); ++k) {
    const Axis& a = deck.axes[k];
    if (!a.levels.empty() && a.levels.front().text) continue; // choices: no numeric axis
    for (std::size_t m = 0; m < deck.metrics.size(); ++m) {
      std::vector<std::pair<double, double>> xy;
      for (const CaseRecord& r : records)
        if (r.status == CaseStatus::ok && m < r.metrics.size() && r.metrics[m] &&
            on_axis_line(deck, r.index, k))
          xy.emplace_back(r.axes[k].number, *r.metrics[m]);
      if (xy.empty()) continue;
      const io::PlotSeries s = sorted_points(deck.metrics[m].name, std::move(xy));
      io::LinePlot plot{deck.metrics[m].name + " against " + a.name,
                        axis_label(a),
                        deck.metrics[m].name,
                        a.range && a.range->log,
                        false,
                        {s}};
      stems.push_back(dir / file_part(deck.metrics[m].name + "_vs_" + a.name));
      io::write_line_plot(plot, stems.back());
    }
  }
  // The AI group is a choice axis (clumps.group), so the bed's clump AI, when the sweep reports
  // it, is the abscissa: each other figure against it (seed 9.3's angularity trends).
  const auto ai = std::find_if(deck.metrics.begin(), deck.metrics.end(),
                               [](const Metric& m) { return m.name == angularity_metric; });
  if (ai == deck.metrics.end()) return stems;
  const std::size_t x = static_cast<std::size_t>(ai - deck.metrics.begin());
  for (std::size_t m = 0; m < deck.metrics.size(); ++m) {
    if (m == x) continue;
    std::vector<std::pair<double, double>> xy;
    for (const CaseRecord& r : records)
      if (r.status == CaseStatus::ok && r.metrics.size() == deck.metrics.size() && r.metrics[x] &&
          r.metrics[m])
        xy.emplace_back(*r.metrics[x], *r.metrics[m]);
    if (xy.empty()) continue;
    const io::PlotSeries s = sorted_points(deck.metrics[m].name, std::move(xy));
    stems.push_back(dir / file_part(deck.metrics[m].name + "_vs_" + angularity_metric));
    io::write_line_plot({deck.metrics[m].name + " against clump angularity",
                         "clump angularity index (mean of the bed's clumps)",
                         deck.metrics[m].name,
                         false,
                         false,
                         {s}},
                        stems.back());
  }
  return stems;
}

std::vector<fs::path> plot_design_responses(const SweepDeck& deck, const DesignSweepResult& result,
                                            const fs::path& output) {
  std::vector<fs::path> stems;
  if (result.responses.empty()) return stems;
  const fs::path dir = plot_folder(output);
  for (std::size_t k = 0; k < result.responses.size(); ++k) {
    const Axis& a = deck.axes[k];
    const AxisResponse& r = result.responses[k];
    const double shift = base_passing(deck, a);
    io::PlotSeries mean{"mean", {}, {}, false}, low{"least", {}, {}, false},
        high{"greatest", {}, {}, false};
    for (std::size_t l = 0; l < r.level.size(); ++l) {
      if (r.count[l] == 0) continue;
      const double x = shift + r.level[l];
      mean.x.push_back(x);
      low.x.push_back(x);
      high.x.push_back(x);
      mean.y.push_back(math::units::pa_to_mpa(r.e_star_sum[l] / static_cast<double>(r.count[l])));
      low.y.push_back(math::units::pa_to_mpa(r.e_star_min[l]));
      high.y.push_back(math::units::pa_to_mpa(r.e_star_max[l]));
    }
    if (mean.x.empty()) continue;
    io::LinePlot plot{"|E*| against " + a.name + " (all other axes' cases)",
                      axis_label(a),
                      "|E*| (MPa)",
                      a.range && a.range->log,
                      false,
                      {mean, low, high}};
    stems.push_back(dir / file_part("e_star_vs_" + a.name));
    io::write_line_plot(plot, stems.back());
  }
  return stems;
}

} // namespace mixdem::sweep

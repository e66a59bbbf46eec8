#include "host/dem/angularity_summary.hpp"

#include "host/io/line_plot.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace mixdem::dem {

namespace {

constexpr const char* figures[] = {"sphere_porosity", "core_porosity", "body_coordination_number",
                                   "mean_contact_force_n"};

nlohmann::json statistics(const std::vector<double>& v) {
  if (v.empty()) return nullptr;
  double sum = 0.0;
  for (double x : v)
    sum += x;
  const double mean = sum / static_cast<double>(v.size());
  double ss = 0.0;
  for (double x : v)
    ss += (x - mean) * (x - mean);
  const double sd = v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1)) : 0.0;
  return {{"mean", mean},
          {"std", sd},
          {"min", *std::min_element(v.begin(), v.end())},
          {"max", *std::max_element(v.begin(), v.end())}};
}

// The porosity the plot shows: interior spheres when every run measured them.
const char* plotted_porosity(const nlohmann::json& summary) {
  for (const auto& g : summary)
    if (g["sphere_porosity"].is_null()) return "core_porosity";
  return "sphere_porosity";
}

} // namespace

nlohmann::json summarise_angularity_groups(const nlohmann::json& runs) {
  nlohmann::json out = nlohmann::json::array();
  std::vector<std::string> order;
  for (const auto& r : runs)
    if (std::find(order.begin(), order.end(), r["group"]) == order.end())
      order.push_back(r["group"]);
  for (const std::string& group : order) {
    nlohmann::json g{{"group", group}, {"runs", 0}};
    std::vector<double> values[std::size(figures)];
    double ai = 0.0;
    for (const auto& r : runs) {
      if (r["group"] != group) continue;
      g["runs"] = g["runs"].get<int>() + 1;
      ai += r["clump_angularity_index"].get<double>();
      for (std::size_t k = 0; k < std::size(figures); ++k)
        if (r[figures[k]].is_number()) values[k].push_back(r[figures[k]].get<double>());
    }
    g["clump_angularity_index"] = ai / g["runs"].get<int>();
    for (std::size_t k = 0; k < std::size(figures); ++k)
      g[figures[k]] = statistics(values[k]);
    out.push_back(g);
  }
  return out;
}

std::string angularity_summary_table(const nlohmann::json& summary) {
  const auto cell = [](const nlohmann::json& s, const char* format) {
    if (s.is_null()) return std::string("-");
    return fmt::format(fmt::runtime(format), s["mean"].get<double>(), s["std"].get<double>());
  };
  std::string t =
      fmt::format("{:<10} {:>5} {:>9} {:>17} {:>17} {:>15} {:>21}\n", "AI group", "runs",
                  "clump AI", "sphere n", "core n", "CN per clump", "mean contact force");
  for (const auto& g : summary)
    t += fmt::format("{:<10} {:>5} {:>9.0f} {:>17} {:>17} {:>15} {:>21}\n",
                     g["group"].get<std::string>(), g["runs"].get<int>(),
                     g["clump_angularity_index"].get<double>(),
                     cell(g["sphere_porosity"], "{:.4f} +- {:.4f}"),
                     cell(g["core_porosity"], "{:.4f} +- {:.4f}"),
                     cell(g["body_coordination_number"], "{:.2f} +- {:.2f}"),
                     cell(g["mean_contact_force_n"], "{:.3g} +- {:.2g} N"));
  return t + "mean +- sample standard deviation over the placement seeds\n";
}

void write_angularity_plot(const nlohmann::json& runs, const nlohmann::json& summary,
                           const std::filesystem::path& stem) {
  const char* key = plotted_porosity(summary);
  io::PlotSeries points{"runs (one per seed)", {}, {}, true};
  for (const auto& r : runs)
    if (r[key].is_number()) {
      points.x.push_back(r["clump_angularity_index"].get<double>());
      points.y.push_back(r[key].get<double>());
    }
  io::PlotSeries means{"group mean", {}, {}, false};
  for (const auto& g : summary) {
    means.x.push_back(g["clump_angularity_index"].get<double>());
    means.y.push_back(g[key]["mean"].get<double>());
  }
  const std::string what = key == std::string("sphere_porosity")
                               ? "porosity in interior measurement spheres"
                               : "core porosity (point lattice)";
  io::write_line_plot({"Packing against angularity (one AI group per bed)",
                       "clump angularity index (group mean)",
                       what,
                       false,
                       false,
                       {points, means}},
                      stem);
}

} // namespace mixdem::dem

// mixdem compaction: compactability metrics of a gyratory densification curve (seed 2.5.6).
#include "host/cli/commands_list.hpp"
#include "host/cli/csv_columns.hpp"
#include "host/cli/output.hpp"
#include "math/error.hpp"
#include "math/units.hpp"
#include "mixdesign/gyratory_compaction.hpp"

#include <fmt/format.h>

#include <memory>
#include <optional>

namespace mixdem::cli {

namespace {
using math::units::Dimension;

struct CompactionOptions {
  std::string file;
  double n_initial = 8, n_design = 100;
  std::optional<double> final_gmm;
  std::string resolution = "0.1 mm";
  bool csv = false;
};

template <class T> nlohmann::json opt(const std::optional<T>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

int run(const CompactionOptions& o, const CliContext& ctx) {
  const CsvColumns t = CsvColumns::load(o.file);
  const std::vector<double> n = t.numbers("gyration");
  const std::optional<std::vector<double>> h =
      t.quantity("height", Dimension::Length, {"mm", "m", "in"});
  mix::DensificationCurve curve;
  if (t.has("percent_gmm")) {
    curve = {n, t.numbers("percent_gmm")};
  } else if (h) {
    if (!o.final_gmm)
      throw InputError("--final-gmm",
                       "a table of heights needs the measured %Gmm at the last gyration");
    curve = mix::densification_from_heights(n, *h, *o.final_gmm);
  } else {
    throw InputError(o.file, "no percent_gmm or height_mm / height_m / height_in column");
  }
  const mix::CompactionMetrics m = mix::compaction_metrics(curve, {o.n_initial, o.n_design});
  std::optional<double> lock;
  if (h)
    lock = mix::locking_point(
        n, *h, math::units::parse_quantity(o.resolution, Dimension::Length, "--resolution"));

  if (ctx.json) {
    print_all(json_text({{"n_initial", o.n_initial},
                         {"n_design", o.n_design},
                         {"percent_gmm_initial", m.percent_gmm_initial},
                         {"percent_gmm_design", m.percent_gmm_design},
                         {"compaction_slope", m.compaction_slope},
                         {"gyrations_to_92", opt(m.gyrations_to_92)},
                         {"cei", opt(m.compaction_energy_index)},
                         {"tdi", opt(m.traffic_densification_index)},
                         {"tdi_extrapolated", m.tdi_extrapolated},
                         {"locking_point", opt(lock)}}));
    return 0;
  }
  if (o.csv) {
    std::string s = "gyration,percent_gmm\n";
    for (std::size_t i = 0; i < curve.gyrations.size(); ++i)
      s += fmt::format("{:g},{:.4f}\n", curve.gyrations[i], curve.percent_gmm[i]);
    print_all(s);
    return 0;
  }
  auto show = [](const std::optional<double>& v, const char* fmt_spec, const char* none) {
    return v ? fmt::format(fmt::runtime(fmt_spec), *v) : std::string(none);
  };
  print_all(fmt::format(
      "Gyratory compaction, {} ({} points)\n"
      "  %Gmm @ Nini = {:g}       {:.2f}\n"
      "  %Gmm @ Ndes = {:g}     {:.2f}\n"
      "  compaction slope (2.21)  {:.3f} %Gmm per log cycle\n"
      "  N @ 92 %Gmm              {}\n"
      "  CEI (8 gyr. to 92 %)     {}\n"
      "  TDI (92 to 98 %)         {}{}\n"
      "  locking point            {}\n",
      o.file, curve.gyrations.size(), o.n_initial, m.percent_gmm_initial, o.n_design,
      m.percent_gmm_design, m.compaction_slope, show(m.gyrations_to_92, "{:.1f}", "not reached"),
      show(m.compaction_energy_index, "{:.1f}", "n/a"),
      show(m.traffic_densification_index, "{:.0f}", "n/a"),
      m.tdi_extrapolated ? " (98 % beyond the data: log-linear extrapolation)" : "",
      h ? show(lock, "gyration {:.0f}", "not reached") : std::string("n/a (needs heights)")));
  return 0;
}
} // namespace

Command register_compaction(Subcommand app) {
  Subcommand sub = app.add_subcommand(
      "compaction",
      "Compactability from a gyratory densification curve: %Gmm at Nini and Ndes, compaction "
      "slope\n"
      "(2.21), N at 92 %Gmm, CEI and TDI (Bahia et al. 1998) and the locking point.\n"
      "CSV columns: gyration and percent_gmm, or gyration and height_mm|height_m|height_in (then\n"
      "--final-gmm gives %Gmm at the last gyration; heights also give the locking point).\n"
      "Examples:\n"
      "  mixdem compaction inputs/compaction/synthetic_sgc_heights.csv --final-gmm 96.5\n"
      "  mixdem compaction inputs/compaction/synthetic_sgc_heights.csv --final-gmm 96.5 --json");
  auto o = std::make_shared<CompactionOptions>();
  sub.add_option("file", o->file, "Densification curve (CSV)").required();
  sub.add_option("--nini", o->n_initial, "Initial gyrations N_ini (default 8)");
  sub.add_option("--ndes", o->n_design, "Design gyrations N_des (default 100)");
  sub.add_option("--final-gmm", o->final_gmm, "%Gmm at the last gyration (for height tables)");
  sub.add_option("--resolution", o->resolution,
                 "Height resolution for the locking point (default '0.1 mm')");
  sub.add_flag("--csv", o->csv, "CSV: the %Gmm curve");
  return {sub, [o](const CliContext& ctx) { return run(*o, ctx); }};
}

} // namespace mixdem::cli

// `mixdem fit-fv`: back-calculate an f_v table from a database of mix designs (seed 5.2.4.1).
#include "host/cli/commands_list.hpp"
#include "host/cli/mix_json.hpp"
#include "host/cli/output.hpp"
#include "host/io/atomic_file.hpp"
#include "math/error.hpp"
#include "mixdesign/fv_backcalc.hpp"
#include "mixdesign/gradation.hpp"
#include "mixdesign/mix_database.hpp"

#include <fmt/format.h>

#include <memory>

namespace mixdem::cli {

namespace {
struct FitFvOptions {
  std::string database;
  std::vector<std::string> ties;
  std::string output;
  std::string name = "fitted";
  std::string type;
  double nmps_mm = 0.0;
  double max_porosity = mix::FvFitOptions{}.max_porosity;
  std::optional<Option> nmps;
};

std::vector<double> parse_tie(const std::string& text) {
  // "19,12.5,9.5": reuse the sieve parser of --passing by giving each sieve a dummy value.
  std::string list;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    list += (list.empty() ? "" : ",") + text.substr(start, comma - start) + "=0";
    start = comma + 1;
  }
  return mix::parse_passing_list(list, "--tie").openings_mm();
}

bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}
} // namespace

Command register_fit_fv(Subcommand app) {
  Subcommand sub = app.add_subcommand(
      "fit-fv", "Back-calculate f_v per sieve from mix designs with measured VMA (least squares on "
                "eq. 5.12, bounds -1 and p1/(1-p1))");
  sub.footer(
      "The database is CSV: a header 'mix,vma_percent,19,12.5,...' (sieves in mm) and one mix per "
      "row,\nall of one NMPS and gradation type. The table is written in the format `mixdem vma "
      "--fv-file` reads.\n\nExamples:\n"
      "  mixdem fit-fv --database inputs/fv_fit/synthetic_coarse_mixes.csv --tie 19,12.5,9.5 -o "
      "table.toml\n"
      "  mixdem fit-fv --database mixes.csv --nmps 19 --type coarse -o coarse19.toml --json");
  auto opts = std::make_shared<FitFvOptions>();
  sub.add_option("--database", opts->database, "CSV of mixes: mix,vma_percent,<sieves...>")
      .required();
  sub.add_option("--tie", opts->ties,
                 "Sieves sharing one f_v, e.g. 19,12.5,9.5 (Table 5-3); repeat for more groups");
  sub.add_option("-o,--output", opts->output, "Write the fitted table here (.toml or .csv)");
  sub.add_option("--name", opts->name, "Name stored in the table (default 'fitted')");
  opts->nmps = sub.add_option("--nmps", opts->nmps_mm, "NMPS (mm) to record in the table");
  sub.add_option("--type", opts->type, "Gradation type to record: coarse, medium or fine");
  sub.add_option("--max-porosity", opts->max_porosity,
                 "p1 of the upper bound p1/(1-p1), eq. (5.9) (default 0.4764, simple cubic "
                 "packing, Table 5-7)");
  return {
      sub, [opts](const CliContext& ctx) {
        mix::FvFitOptions o;
        for (const std::string& t : opts->ties)
          o.ties.push_back(parse_tie(t));
        o.name = opts->name;
        o.max_porosity = opts->max_porosity;
        if (opts->nmps->given()) o.nmps_mm = opts->nmps_mm;
        if (!opts->type.empty()) o.gradation_type = mix::parse_gradation_type(opts->type, "--type");
        if (!opts->output.empty() && !ends_with(opts->output, ".toml") &&
            !ends_with(opts->output, ".csv"))
          throw InputError("--output", fmt::format("'{}' must end in .toml or .csv", opts->output));
        const mix::FvFit fit = mix::fit_fv_table(mix::load_mix_database(opts->database), o);

        std::string out;
        if (ctx.json) {
          nlohmann::json j = to_json(fit);
          j["output"] =
              opts->output.empty() ? nlohmann::json(nullptr) : nlohmann::json(opts->output);
          out = json_text(j);
        } else {
          out = fmt::format(
              "f_v back-calculated from {} mixes ({} values, bounds {:g} .. {:.4f})\n",
              fit.statistics.n, fit.statistics.parameters, fit.lower_bound, fit.upper_bound);
          out += fmt::format("{:>20} {:>9}\n", "sieves (mm)", "f_v");
          for (const mix::FvGroupResult& g : fit.groups) {
            std::string names;
            for (double d : g.sieves_mm)
              names += (names.empty() ? "" : ",") + mix::format_opening(d);
            out += fmt::format("{:>20} {:>9.4f}{}\n", names, g.fv,
                               g.at_lower_bound   ? "  (at bound -1, eq. 5.10)"
                               : g.at_upper_bound ? "  (at bound p1/(1-p1), eq. 5.9)"
                                                  : "");
          }
          out += fmt::format("R2 = {:.4f}, RMSE = {:.4f} % VMA, Se/Sy = {:.4f}, bias = {:+.4f}{}\n",
                             fit.statistics.r2, fit.statistics.rmse, fit.statistics.se_sy,
                             fit.statistics.bias, fit.converged ? "" : " (did not converge)");
          out += fmt::format("{:>12} {:>10} {:>10} {:>9}\n", "mix", "measured", "predicted",
                             "residual");
          for (const mix::FvResidual& r : fit.residuals)
            out += fmt::format("{:>12} {:>10.2f} {:>10.2f} {:>+9.3f}\n", r.mix, r.measured,
                               r.predicted, r.residual);
          if (!opts->output.empty()) out += "Table written to " + opts->output + "\n";
        }
        if (!opts->output.empty())
          io::write_file_atomically(opts->output, ends_with(opts->output, ".csv")
                                                      ? mix::to_csv(fit.table)
                                                      : mix::to_toml(fit.table));
        print_all(out);
        return 0;
      }};
}

} // namespace mixdem::cli

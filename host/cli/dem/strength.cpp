// `mixdem strength`: the uniaxial compression strength test on a virtual specimen (seed 9.7) at
// the deck's temperatures x platen speeds or the subset given by --temperature / --rate.
#include "host/cli/commands_list.hpp"
#include "host/cli/dem/quantity_list.hpp"
#include "host/cli/output.hpp"
#include "host/dem/kokkos_session.hpp"
#include "host/lab/strength_run.hpp"
#include "math/units.hpp"

#include <memory>

namespace mixdem::cli {

namespace {
struct StrengthOptions {
  std::string deck;
  std::string output;
  std::string temperatures;
  std::string rates;
};
} // namespace

Command register_strength(Subcommand app) {
  Subcommand sub = app.add_subcommand(
      "strength",
      "Strength test on a virtual specimen (made first, or read from <output>/specimen): "
      "uniaxial compression at constant platen speed until the load falls to 50 % of its peak; "
      "peak force and stress, strain at peak, the inertial number; results.csv, results.json, "
      "stress-strain curves (CSV, SVG, PNG). Completed conditions are kept and skipped.\n"
      "Example: mixdem strength inputs/dem/strength_c1_small.toml --temperature 130F "
      "--rate 10,100");
  auto opts = std::make_shared<StrengthOptions>();
  sub.add_option("deck", opts->deck, "Strength deck (TOML)").required();
  sub.add_option("--output", opts->output, "Output folder (default: the deck's [output])");
  sub.add_option("--temperature", opts->temperatures,
                 "Temperatures with their unit, comma-separated (default: every one of the deck)");
  sub.add_option("--rate", opts->rates,
                 "Platen speeds in mm/min, comma-separated (default: the deck's)");
  return {sub, [opts](const CliContext& ctx) {
            const lab::StrengthDeck deck = lab::load_strength_deck(opts->deck);
            std::vector<double> temps, rates = deck.strength.rates_mm_min;
            if (!opts->temperatures.empty())
              temps = quantity_list(opts->temperatures, math::units::Dimension::Temperature,
                                    "--temperature");
            else
              for (const lab::MasticBond& m : deck.strength.temperatures)
                temps.push_back(m.temperature_k);
            if (!opts->rates.empty())
              rates = quantity_list(opts->rates, math::units::Dimension::Dimensionless, "--rate");
            lab::StrengthRunOptions o;
            o.output_directory = opts->output;
            for (double t : temps)
              for (double v : rates)
                o.conditions.push_back({t, v});
            dem::ensure_kokkos_initialized();
            const lab::StrengthRun r = lab::run_strength(deck, o);
            print_result(ctx.json, r.results, r.report);
            return 0;
          }};
}

} // namespace mixdem::cli

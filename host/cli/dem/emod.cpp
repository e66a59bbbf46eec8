// `mixdem emod`: the dynamic modulus test on a virtual specimen (seed 9.5), |E*| and phase angle
// at the deck's temperatures x frequencies or the subset given by --temperature / --frequency.
#include "host/cli/commands_list.hpp"
#include "host/cli/dem/emod_calibrate.hpp"
#include "host/cli/dem/quantity_list.hpp"
#include "host/cli/master_curve_json.hpp"
#include "host/cli/output.hpp"
#include "host/dem/kokkos_session.hpp"
#include "host/io/atomic_file.hpp"
#include "host/lab/emod_master_curve.hpp"
#include "host/lab/emod_run.hpp"
#include "host/lab/specimen_run.hpp"
#include "math/error.hpp"
#include "math/units.hpp"

#include <fmt/format.h>

#include <memory>

namespace mixdem::cli {

namespace {

struct EmodOptions {
  std::string deck;
  std::string output;
  std::string temperatures;
  std::string frequencies;
  bool quiet = false;
};

} // namespace

Command register_emod(Subcommand app) {
  Subcommand sub = app.add_subcommand(
      "emod", "Dynamic modulus test on a virtual specimen (made first, or read from "
              "<output>/specimen): sinusoidal platen loading, |E*| and phase angle by a sinusoid "
              "+ drift fit and by eq. 9.10; results.csv, results.json, stress and strain "
              "histories (HDF5), hysteresis plots. Completed conditions are kept and skipped.\n"
              "Example: mixdem emod inputs/dem/emod_c1_small.toml --temperature 70F "
              "--frequency 10Hz");
  auto opts = std::make_shared<EmodOptions>();
  sub.add_option("deck", opts->deck, "Emod deck (TOML)");
  sub.add_option("--output", opts->output, "Output folder (default: the deck's [output])");
  sub.add_option("--temperature", opts->temperatures,
                 "Temperatures with their unit, comma-separated (default: every calibrated one)");
  sub.add_option("--frequency", opts->frequencies,
                 "Frequencies with their unit, comma-separated (default: the deck's)");
  sub.add_flag("--quiet", opts->quiet, "No progress lines on stderr");
  const Command calibrate = register_emod_calibrate(sub);
  return {sub, [opts, calibrate](const CliContext& ctx) {
            if (calibrate.app.parsed()) return calibrate.run(ctx);
            if (opts->deck.empty())
              throw InputError("deck", "the emod deck is required: mixdem emod deck.toml");
            const lab::EmodDeck deck = lab::load_emod_deck(opts->deck);
            std::vector<double> temps, freqs = deck.emod.frequencies_hz;
            if (!opts->temperatures.empty())
              temps = quantity_list(opts->temperatures, math::units::Dimension::Temperature,
                                    "--temperature");
            else
              for (const lab::MasticAtTemperature& m : deck.emod.temperatures)
                temps.push_back(m.temperature_k);
            if (!opts->frequencies.empty())
              freqs = quantity_list(opts->frequencies, math::units::Dimension::Frequency,
                                    "--frequency");
            for (double f : freqs)
              if (!(f > 0.0 && f <= 1000.0))
                throw InputError("--frequency",
                                 fmt::format("must lie in (0, 1000] Hz, got {:g} Hz", f));
            lab::EmodRunOptions o;
            o.output_directory = opts->output;
            o.progress = !opts->quiet;
            for (double t : temps)
              for (double f : freqs)
                o.conditions.push_back({t, f});
            dem::ensure_kokkos_initialized();
            lab::EmodResult r = lab::run_emod(deck, o);
            // Master curves over every completed condition (this run's and earlier ones).
            const std::filesystem::path dir =
                lab::specimen_output_directory(deck.specimen, {opts->output});
            const auto curves = lab::emod_master_curves(r.results["results"], dir / "master_curve");
            r.results["master_curve"] = nullptr;
            if (!curves) {
              r.report += "master curves: need 7 or more conditions over two temperatures\n";
            } else {
              r.results["master_curve"] = {{"fit", mixture_fit_json(curves->fit)},
                                           {"points", curves->points},
                                           {"plots", curves->plots}};
              io::write_file_atomically((dir / "master_curve.json").string(),
                                        r.results["master_curve"].dump(2) + "\n");
              r.report += fmt::format("master curves in {} (sigmoid + shift, log R2 {:.4f})\n",
                                      (dir / "master_curve.json").string(), curves->fit.log_r2);
            }
            print_result(ctx.json, r.results, r.report);
            return 0;
          }};
}

} // namespace mixdem::cli

// `mixdem specimen`: a virtual AMPT specimen of clumps and mastic compacted to the target air
// voids (seed 9.4), saved as checkpoint + snapshot (HDF5, XDMF) for the lab tests.
#include "host/cli/commands_list.hpp"
#include "host/cli/output.hpp"
#include "host/dem/kokkos_session.hpp"
#include "host/lab/emod_deck.hpp"
#include "host/lab/specimen_run.hpp"

#include <memory>

namespace mixdem::cli {

namespace {
struct SpecimenOptions {
  std::string deck;
  std::string output;
  bool quiet = false;
};
} // namespace

Command register_specimen(Subcommand app) {
  Subcommand sub = app.add_subcommand(
      "specimen", "Make a virtual specimen: clumps from the angularity library sized by the "
                  "gradation, compacted between platens to the target air voids (measured by "
                  "the engine); writes checkpoint.h5, final.h5 + final.xdmf and results.json.\n"
                  "Example: mixdem specimen inputs/dem/emod_c1_small.toml");
  auto opts = std::make_shared<SpecimenOptions>();
  sub.add_option("deck", opts->deck, "Specimen or emod deck (TOML)").required();
  sub.add_option("--output", opts->output, "Output folder (default: the deck's [output])");
  sub.add_flag("--quiet", opts->quiet, "No progress lines on stderr");
  return {sub, [opts](const CliContext& ctx) {
            const lab::SpecimenDeck deck = lab::load_any_specimen_deck(opts->deck);
            dem::ensure_kokkos_initialized();
            lab::SpecimenRunOptions o;
            o.output_directory = opts->output;
            o.progress = !opts->quiet;
            const lab::SpecimenResult r = lab::run_specimen(deck, o);
            print_result(ctx.json, r.results, r.report);
            return 0;
          }};
}

} // namespace mixdem::cli

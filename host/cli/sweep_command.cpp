// `mixdem sweep deck.toml --output DIR`: a sweep of cases over a base deck (host/sweep/), in one
// process or dealt over MPI ranks under mpirun, or the vectorised mix-design sweep.
#include "host/cli/commands_list.hpp"
#include "host/cli/design_deck.hpp"
#include "host/cli/output.hpp"
#include "host/sweep/design_sweep.hpp"
#include "host/sweep/level_summary.hpp"
#include "host/sweep/response_plots.hpp"
#include "host/sweep/sweep_exit.hpp"
#include "host/sweep/sweep_run.hpp"
#include "math/error.hpp"
#if defined(MIXDEM_WITH_MPI)
#include "host/sweep/mpi_workers.hpp"
#endif

#include <fmt/format.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <thread>

namespace mixdem::cli {

namespace {
struct SweepCliOptions {
  std::string deck;
  std::string output;
  int jobs = 1;
  int threads_per_rank = 0;
  bool retry_failed = false;
  bool quiet = false;
};

std::vector<std::string> deck_commands() {
#if defined(MIXDEM_WITH_DEM)
  return {"design", "optimize", "volumetrics", "rut",  "contact",
          "pack",   "fv-dem",   "specimen",    "emod", "strength"};
#else
  return {"design", "optimize", "volumetrics", "rut", "contact"};
#endif
}

// The ranks mpirun / srun started, from their environment (Open MPI, MPICH/PMI, Slurm).
int launcher_ranks() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"})
    if (const char* s = std::getenv(v)) return std::atoi(s);
  return 1;
}

void check_options(const SweepCliOptions& o) {
  // Each job is a child process: a typo's 100000 would fork that many at once.
  if (o.jobs < 1 || o.jobs > 1024)
    throw InputError("--jobs", fmt::format("must be between 1 and 1024, got {}", o.jobs));
  if (o.threads_per_rank < 0)
    throw InputError(
        "--threads-per-rank",
        fmt::format("must be >= 1 (0: as OMP_NUM_THREADS), got {}", o.threads_per_rank));
#if !defined(MIXDEM_WITH_MPI)
  if (launcher_ranks() > 1)
    throw InputError("mpirun",
                     fmt::format("this mixdem was built without MPI "
                                 "(MIXDEM_ENABLE_MPI); its {} ranks would each run the "
                                 "whole sweep. Run it without mpirun, or rebuild with MPI",
                                 launcher_ranks()));
#endif
}

std::string executable() {
  return std::filesystem::read_symlink("/proc/self/exe").string();
}

// Plots come after the table: a machine without gnuplot still gets every result, and a warning.
template <class F> void plots_or_warning(const sweep::SweepDeck& deck, F&& plot) {
  if (!deck.plots) return;
  try {
    plot();
  } catch (const InputError& e) {
    std::fprintf(stderr, "mixdem: warning: response plots not written: %s\n", e.what());
  }
}

nlohmann::json summary_json(const sweep::SweepSummary& s, const std::filesystem::path& dir) {
  return {{"cases", s.cases},
          {"ok", s.ok},
          {"failed", s.failed},
          {"invalid", s.invalid},
          {"skipped", s.skipped},
          {"run", s.run},
          {"interrupted", s.interrupted},
          {"results_csv", (dir / "results.csv").string()},
          {"results_h5", (dir / "results.h5").string()}};
}

int run_cases(const SweepCliOptions& o, const sweep::SweepDeck& deck, sweep::Workers& workers,
              const CliContext& ctx) {
  const sweep::SweepOptions options{o.output, executable(), o.threads_per_rank, o.retry_failed,
                                    !o.quiet};
  sweep::PreparedSweep prepared = sweep::prepare_sweep(deck, options);
  const sweep::SweepSummary s = sweep::run_sweep(deck, options, prepared, workers);
  sweep::write_level_summary(deck, s.table, o.output);
  plots_or_warning(deck, [&] { sweep::plot_case_responses(deck, s.table, o.output); });
  if (ctx.json)
    print_all(json_text(summary_json(s, o.output)));
  else
    print_all(fmt::format("sweep: {} cases: {} ok, {} failed, {} invalid ({} completed before, {} "
                          "run now){} -> {}\n",
                          s.cases, s.ok, s.failed, s.invalid, s.skipped, s.run,
                          s.interrupted ? "; interrupted, rerun to continue" : "",
                          (std::filesystem::path(o.output) / "results.csv").string()));
  const std::string failed = sweep::failed_cases_line(s);
  if (!failed.empty()) std::fprintf(stderr, "mixdem: warning: sweep: %s\n", failed.c_str());
  return sweep::sweep_exit_status(s);
}

int run_vectorised(const SweepCliOptions& o, const sweep::SweepDeck& deck, const CliContext& ctx) {
  const DesignDeck base = load_design_deck(deck.base_file.string());
  const unsigned threads = o.threads_per_rank > 0
                               ? static_cast<unsigned>(o.threads_per_rank)
                               : std::max(1u, std::thread::hardware_concurrency());
  const sweep::DesignSweepResult r = sweep::run_design_sweep(deck, base.design, threads);
  std::error_code ec;
  std::filesystem::create_directories(o.output, ec);
  if (ec) throw InputError("--output", "cannot create '" + o.output + "': " + ec.message());
  sweep::write_design_sweep(deck, r, o.output);
  plots_or_warning(deck, [&] { sweep::plot_design_responses(deck, r, o.output); });
  const double rate = r.seconds > 0 ? 60.0 * static_cast<double>(r.cases) / r.seconds : 0.0;
  if (ctx.json)
    print_all(
        json_text({{"cases", r.cases},
                   {"valid", r.valid},
                   {"in_vma_range", r.in_vma_range},
                   {"pareto_cases", r.pareto.size()},
                   {"seconds", r.seconds},
                   {"cases_per_minute", rate},
                   {"threads", threads},
                   {"pareto_csv", (std::filesystem::path(o.output) / "pareto.csv").string()}}));
  else
    print_all(fmt::format("sweep (vectorised): {} cases, {} valid, {} with VMA {}-{} %, {} on the "
                          "Pareto set (lowest Pb, highest |E*|); {:.2f} s on {} threads ({:.3g} "
                          "cases/min) -> {}\n",
                          r.cases, r.valid, r.in_vma_range, r.vma_min, r.vma_max, r.pareto.size(),
                          r.seconds, threads, rate,
                          (std::filesystem::path(o.output) / "pareto.csv").string()));
  return 0;
}

int run(const SweepCliOptions& o, const CliContext& ctx) {
  check_options(o);
#if defined(MIXDEM_WITH_MPI)
  if (launcher_ranks() > 1) {
    sweep::MpiSession mpi;
    if (mpi.rank() > 0) {
      sweep::serve_cases(executable());
      return 0;
    }
    sweep::MpiWorkers workers(mpi, 1); // built first: its end releases the ranks on any error
    const sweep::SweepDeck deck = sweep::load_sweep_deck(o.deck, deck_commands());
    if (deck.engine == sweep::Engine::vectorised) return run_vectorised(o, deck, ctx);
    return run_cases(o, deck, workers, ctx);
  }
#endif
  const sweep::SweepDeck deck = sweep::load_sweep_deck(o.deck, deck_commands());
  if (deck.engine == sweep::Engine::vectorised) return run_vectorised(o, deck, ctx);
  sweep::LocalWorkers workers(static_cast<std::size_t>(o.jobs));
  return run_cases(o, deck, workers, ctx);
}
} // namespace

Command register_sweep(Subcommand app) {
  Subcommand sub = app.add_subcommand(
      "sweep", "Run a base deck (design, optimize, pack) over axes of its keys: lists, linear/log "
               "ranges,\nfull factorial or Latin hypercube, gradation axes moving one sieve; or a "
               "vectorised\nmix-design sweep of millions of gradations with its Pareto set");
  sub.footer(
      "Each case runs `mixdem <command> deck.toml --json` as a child process in DIR/cases/case-N/; "
      "the\nfigures named in [sweep.metrics] are gathered into DIR/results.csv and "
      "DIR/results.h5.\nA rerun skips completed cases; failing cases are recorded and do not stop "
      "the sweep;\nCtrl-C stops cleanly (exit 130). Under `mpirun -np N` (MPI builds) rank 0 deals "
      "cases to\nwhichever rank is free.\nExit status: 0 when some case gave results (failed "
      "ones counted, and named on stderr),\n2 for an invalid sweep deck (nothing runs) or when "
      "every case was refused as bad input,\n3 when no case gave results for another reason, "
      "128+signal when stopped.\n\n"
      "Examples:\n  mixdem sweep inputs/sweeps/design_gradation.toml --output sweep-gradation\n"
      "  mpirun -np 4 mixdem sweep inputs/sweeps/packing_friction.toml --output runs "
      "--threads-per-rank 2\n  mixdem sweep inputs/sweeps/design_vectorised.toml --output big");
  auto opts = std::make_shared<SweepCliOptions>();
  sub.add_option("deck", opts->deck, "Sweep deck (TOML), e.g. inputs/sweeps/design_gradation.toml")
      .required();
  sub.add_option("--output", opts->output, "Folder of the case folders and results.csv").required();
  sub.add_option("--jobs", opts->jobs, "Cases run at once without MPI (default 1)");
  sub.add_option("--threads-per-rank", opts->threads_per_rank,
                 "OMP_NUM_THREADS of each case (Kokkos threads); the vectorised engine's threads");
  sub.add_flag("--retry-failed", opts->retry_failed, "Run failed cases again on a restart");
  sub.add_flag("--quiet", opts->quiet, "No progress line on stderr");
  return {sub, [opts](const CliContext& ctx) { return run(*opts, ctx); }};
}

} // namespace mixdem::cli

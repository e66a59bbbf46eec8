// The fv-dem pipeline (seed Figure 5-8, `mixdem fv-dem`) end to end in process, with where its
// time goes: per stage the packing run's own seconds (`stage_<k>_s`, from the stage's
// results.json) and what the pipeline adds around them (`other_s`: generating each stage above the
// bed, measuring it, writing the tables; plots off). Every iteration starts from an empty output
// folder, so no stage is skipped as finished.
//
//   OMP_NUM_THREADS=1 OMP_PROC_BIND=false build/release/bench/fv_dem_bench
//   OMP_NUM_THREADS=1 build/release/bench/fv_dem_bench --benchmark_filter=Quick   # minutes
//
// BM_FvDemTiny runs inputs/dem/fv_tiny.toml (two stages, seconds); BM_FvDemQuick the quick G1
// deck inputs/dem/fv_g1_quick.toml once (docs/fv-dem.md gives its stages and their times).
#if defined(MIXDEM_WITH_DEM)
#include "bench/kokkos_context.hpp"
#include "host/dem/fv_pipeline.hpp"

#include <Kokkos_Core.hpp>
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;

void run_deck(benchmark::State& state, const char* deck_file) {
  const mixdem::dem::FvDeck deck =
      mixdem::dem::load_fv_deck((fs::path(MIXDEM_SOURCE_DIR) / deck_file).string());
  const fs::path out = fs::temp_directory_path() / "mixdem_fv_dem_bench";
  mixdem::dem::FvRunOptions o;
  o.output_directory = out.string();
  o.progress = false;
  o.plots = false;
  double total = 0.0;
  std::vector<double> stage_s(deck.stages.size(), 0.0);
  for (auto _ : state) {
    state.PauseTiming();
    fs::remove_all(out);
    state.ResumeTiming();
    const auto start = std::chrono::steady_clock::now();
    const mixdem::dem::FvResult r = mixdem::dem::run_fv_pipeline(deck, o);
    total += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (!r.complete) {
      state.SkipWithError("a stage stopped at run.max_wall_time");
      break;
    }
    for (std::size_t k = 0; k < stage_s.size(); ++k)
      stage_s[k] += r.results["stages"][k]["run_s"].get<double>();
  }
  fs::remove_all(out);
  const double n = static_cast<double>(std::max<benchmark::IterationCount>(state.iterations(), 1));
  double staged = 0.0;
  for (std::size_t k = 0; k < stage_s.size(); ++k) {
    state.counters["stage_" + std::to_string(k + 1) + "_s"] = stage_s[k] / n;
    staged += stage_s[k];
  }
  state.counters["other_s"] = (total - staged) / n;
  state.counters["stages"] = static_cast<double>(stage_s.size());
}

void BM_FvDemTiny(benchmark::State& state) {
  run_deck(state, "inputs/dem/fv_tiny.toml");
}
void BM_FvDemQuick(benchmark::State& state) {
  run_deck(state, "inputs/dem/fv_g1_quick.toml");
}

} // namespace

BENCHMARK(BM_FvDemTiny)->Unit(benchmark::kSecond)->UseRealTime();
BENCHMARK(BM_FvDemQuick)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

MIXDEM_KOKKOS_BENCHMARK_MAIN()
#else
#include <benchmark/benchmark.h>
BENCHMARK_MAIN();
#endif

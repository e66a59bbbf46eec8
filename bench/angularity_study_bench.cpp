// The angularity packing study's cost (inputs/dem/packing_angularity.toml), per run and where it
// goes: one group's bed of 100 clumps (~1400 pebbles) through `run_pack` for a fixed 4000 cycles
// (the study's runs stop at the equilibrium criterion or their wall-clock cap; the figure of merit
// gives their time from their cycle counts), split into setup (library, placement), cycling and
// output (measurements, snapshots, checkpoint); and the union volume of one library clump in a
// measurement sphere (host/dem/pebble_union.hpp), the measurement's unit of work.
//
//   OMP_NUM_THREADS=2 OMP_PROC_BIND=false build/release/bench/angularity_study_bench
#if defined(MIXDEM_WITH_DEM)
#include "bench/kokkos_context.hpp"
#include "host/dem/pack_run.hpp"
#include "host/dem/pebble_union.hpp"
#include "host/shape/library.hpp"

#include <Kokkos_Core.hpp>
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace mixdem::dem {
namespace {

const std::string kDeck = std::string(MIXDEM_SOURCE_DIR) + "/inputs/dem/packing_angularity.toml";

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  if (at == std::string::npos) throw std::runtime_error("the study deck has no '" + from + "'");
  return text.replace(at, from.size(), to);
}

void BM_AngularityStudyRun(benchmark::State& state) {
  std::ifstream f(kDeck);
  std::stringstream s;
  s << f.rdbuf();
  std::string text = replaced(s.str(), "each_group = true", "");
  text = replaced(text, "study_seeds = [11, 12, 13]", "");
  text = replaced(text, "max_cycles = 60000", "max_cycles = 4000");
  const PackDeck deck = parse_pack_deck(text, kDeck);
  const auto dir = std::filesystem::temp_directory_path() /
                   ("mixdem_angularity_bench_" + std::to_string(getpid()));
  PackRunOptions o;
  o.output_directory = dir.string();
  o.progress = false;
  nlohmann::json j;
  for (auto _ : state) {
    std::filesystem::remove_all(dir);
    j = run_pack(deck, o).results;
  }
  std::filesystem::remove_all(dir);
  const nlohmann::json& t = j["timings"];
  state.counters["pebbles"] = j["balls"].get<double>();
  state.counters["cycles"] = j["cycles"].get<double>();
  state.counters["pebble_steps_per_s"] = j["particle_steps_per_s"].get<double>();
  state.counters["setup_s"] = t["setup_s"].get<double>();
  state.counters["cycling_s"] = t["run_s"].get<double>();
  state.counters["output_s"] = t["output_s"].get<double>();
}
BENCHMARK(BM_AngularityStudyRun)->Unit(benchmark::kSecond)->Iterations(1);

void BM_PebbleUnionOfOneClump(benchmark::State& state) {
  const auto library =
      shape::read_library(std::string(MIXDEM_SOURCE_DIR) + "/inputs/clumps/library.toml");
  std::vector<Pebble> pebbles;
  for (const shape::Pebble& p : library.front().clump.clump.pebbles)
    pebbles.push_back({p.centre, p.radius});
  double v = 0.0;
  for (auto _ : state) // a sphere through the clump's centre of mass, cutting it
    benchmark::DoNotOptimize(v = pebble_union_in_sphere(pebbles, {0.002, 0.0, 0.0}, 0.004));
  state.counters["pebbles"] = static_cast<double>(pebbles.size());
}
BENCHMARK(BM_PebbleUnionOfOneClump)->Unit(benchmark::kMillisecond);

} // namespace
} // namespace mixdem::dem

MIXDEM_KOKKOS_BENCHMARK_MAIN()
#else
#include <benchmark/benchmark.h>
BENCHMARK_MAIN();
#endif

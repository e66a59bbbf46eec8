// One dynamic modulus condition on a virtual specimen (Google Benchmark, same conventions as
// dem_bench.cpp): `mixdem emod`'s run_condition at 70 F, 10 Hz with the deck's automatic time
// scale, against the rate of the same specimen under its compaction law (Hertz-Mindlin, local
// damping, the packing runs' law) over 500 cycles. Figures of merit: particle_steps_per_s of
// each (pebbles x cycles / s) and the condition's wall time.
//
//   OMP_NUM_THREADS=2 OMP_PROC_BIND=false build/release/bench/emod_bench
//
// The deck: MIXDEM_BENCH_EMOD_DECK (default inputs/dem/emod_c1_small.toml); the specimen is read
// from <deck's output>/specimen when it is there (made first by `mixdem emod` or `mixdem
// specimen`), else the benchmark makes it (minutes for the small C-1 specimen). Results:
// docs/virtual-lab.md, "Cost".
#if defined(MIXDEM_WITH_DEM)
#include "bench/kokkos_context.hpp"
#include "host/lab/emod_run.hpp"
#include "host/lab/loading_model.hpp"
#include "host/lab/specimen_run.hpp"

#include <Kokkos_Core.hpp>
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <string>

namespace mixdem::lab {
namespace {

EmodDeck bench_deck() {
  const char* deck = std::getenv("MIXDEM_BENCH_EMOD_DECK");
  return load_emod_deck(deck ? deck : MIXDEM_SOURCE_DIR "/inputs/dem/emod_c1_small.toml");
}

void BM_EmodCondition(benchmark::State& state) {
  const EmodDeck deck = bench_deck();
  const TestSpecimen made =
      test_specimen(deck.specimen, specimen_output_directory(deck.specimen, {}));
  const dem::Simulation& specimen = made.simulation;
  const double kelvin_70f = (70.0 - 32.0) / 1.8 + 273.15;
  ConditionResult r;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    r = run_condition(specimen, deck, {kelvin_70f, 10.0});
    state.SetIterationTime(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  state.counters["particle_steps_per_s"] = r.particle_steps_per_s;
  state.counters["pebbles"] = static_cast<double>(specimen.particles().size());
  state.counters["steps"] = static_cast<double>(r.steps);
  state.counters["time_scale"] = r.time_scale;
  state.counters["e_star_mpa"] = r.analysis.fit.e_star * 1e-6;
}
BENCHMARK(BM_EmodCondition)->UseManualTime()->Unit(benchmark::kSecond)->Iterations(1);

// The same specimen under its compaction law: the Hertz-Mindlin packing rate beside the test's.
void BM_SpecimenHertzCycles(benchmark::State& state) {
  const EmodDeck deck = bench_deck();
  const std::filesystem::path dir = specimen_output_directory(deck.specimen, {});
  dem::Simulation sim = test_specimen(deck.specimen, dir).simulation;
  constexpr long cycles = 500;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    sim.cycle(cycles);
    state.SetIterationTime(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  }
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(static_cast<double>(sim.particles().size()) * cycles,
                         benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_SpecimenHertzCycles)->UseManualTime()->Unit(benchmark::kSecond)->Iterations(2);

} // namespace
} // namespace mixdem::lab

MIXDEM_KOKKOS_BENCHMARK_MAIN()
#else
#include <benchmark/benchmark.h>
BENCHMARK_MAIN();
#endif

// Chapter-10 model benchmarks, the two figures: a monotonic IDT of 10^4 increments
// (target < 0.1 s) and 10^5 repeated-load cycles (target < 1 min), both with Table 10-2's G-1
// parameters (inputs/rutting/g1.toml).
#include "bench/bench_context.hpp"
#include "host/constitutive/lab_test.hpp"
#include "host/constitutive/table_10_2.hpp"

#include <benchmark/benchmark.h>

namespace {
using namespace mixdem::constitutive;

void IdtG1(benchmark::State& state) {
  const Model model(table_10_2(SeedMixture::g1));
  LabTest t;
  t.strain_rate = 50e-3 / 60 / 0.1;
  t.duration_s = 3;
  t.increments = static_cast<int>(state.range(0));
  long steps = 0;
  for (auto _ : state) {
    const TestCurve c = run_lab_test(model, t);
    steps += c.steps;
    benchmark::DoNotOptimize(c.peak_stress_pa);
  }
  state.counters["increments_per_s"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
}
BENCHMARK(IdtG1)->Arg(10000)->Unit(benchmark::kMillisecond);

// 100 kPa confinement, 700 kPa haversine pulses of 0.1 s every 1 s (the flow number test's
// loading), 20 increments per cycle.
void RepeatedG1(benchmark::State& state) {
  ModelParameters p = table_10_2(SeedMixture::g1);
  p.damage.w1_axis = DamageAxis::loading; // a compression test: w1 on the loading axis
  const Model model(p);
  LabTest t;
  t.kind = TestKind::repeated;
  t.confining_pa = 1e5;
  t.deviator_pa = 7e5;
  t.cycles = static_cast<int>(state.range(0));
  long cycles = 0;
  for (auto _ : state) {
    const TestCurve c = run_lab_test(model, t);
    cycles += t.cycles;
    benchmark::DoNotOptimize(c.permanent_strain.back());
  }
  state.counters["cycles_per_s"] =
      benchmark::Counter(static_cast<double>(cycles), benchmark::Counter::kIsRate);
}
BENCHMARK(RepeatedG1)->Arg(100000)->Iterations(1)->Unit(benchmark::kSecond);

} // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  mixdem::bench::add_build_context();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

// VMA prediction throughput, eq. (5.12): the optimizer and DEM sweeps evaluate it millions of
// times, so the predictor's hot path (VmaPredictor::vma_fraction) must not allocate.
// Target (issue 3): >= 5 million gradations/s on one core.
#include "bench/bench_context.hpp"
#include "mixdesign/fv_table.hpp"
#include "mixdesign/gradation.hpp"
#include "mixdesign/vma_predictor.hpp"

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

namespace {

using namespace mixdem::mix;

// Gradations around the appendix-C trial blend (Table C-4): every fraction scaled by [0.5, 1.5].
std::vector<double> gradations(std::size_t count, const Gradation& base) {
  std::mt19937 rng(7);
  const std::vector<double> r0 = base.retained_percent();
  const std::size_t n = base.size();
  std::vector<double> out;
  out.reserve(count * n);
  std::vector<double> r(n + 1);
  for (std::size_t m = 0; m < count; ++m) {
    double total = 0;
    for (std::size_t i = 0; i <= n; ++i) {
      r[i] =
          (i < n ? r0[i] : base.pan_percent()) * (0.5 + static_cast<double>(rng()) / 4294967296.0);
      total += r[i];
    }
    double passing = 100;
    for (std::size_t i = 0; i < n; ++i) {
      passing -= 100 * r[i] / total;
      out.push_back(passing > 0 ? passing : 0);
    }
  }
  return out;
}

void BM_VmaPrediction(benchmark::State& state) {
  const Gradation base = parse_passing_list(
      "19=100,12.5=96,9.5=85,4.75=45,2.36=29,1.18=19,0.6=14,0.3=10,0.15=7,0.075=5.9");
  const VmaPredictor predictor(builtin_fv_table("coarse-regression"), base);
  const std::size_t count = static_cast<std::size_t>(state.range(0));
  const std::size_t n = base.size();
  const std::vector<double> data = gradations(count, base);
  for (auto _ : state) {
    double sum = 0;
    for (std::size_t m = 0; m < count; ++m)
      sum += predictor.vma_fraction(data.data() + m * n);
    benchmark::DoNotOptimize(sum);
  }
  state.counters["gradations/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * static_cast<double>(count),
                         benchmark::Counter::kIsRate);
  state.counters["sieves"] = static_cast<double>(n);
}
BENCHMARK(BM_VmaPrediction)->Arg(1024)->Arg(65536);

} // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  mixdem::bench::add_build_context();
  benchmark::AddCustomContext("predictor",
                              "VmaPredictor::vma_fraction, f_v table coarse-regression");
  benchmark::AddCustomContext("threads", "1 (single core)");
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

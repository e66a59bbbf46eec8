#pragma once
// bench_context.hpp's context plus, for programs that run Kokkos kernels, the execution space,
// its thread count and the Kokkos version.
#include "bench/bench_context.hpp"

#include <Kokkos_Core.hpp>
#include <benchmark/benchmark.h>

#include <string>

namespace mixdem::bench {

// Call after Kokkos is initialised.
inline void add_kokkos_context() {
  add_build_context();
  benchmark::AddCustomContext("kokkos_execution_space", Kokkos::DefaultExecutionSpace::name());
  benchmark::AddCustomContext("kokkos_concurrency",
                              std::to_string(Kokkos::DefaultExecutionSpace().concurrency()));
  benchmark::AddCustomContext("kokkos_version", std::to_string(KOKKOS_VERSION));
}

// The rest of a Kokkos benchmark program's main, once Kokkos is up: parse the Google Benchmark
// flags, record the context, run.
inline int run_kokkos_benchmarks(int& argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  add_kokkos_context();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

} // namespace mixdem::bench

// The main() of a Kokkos benchmark program: Kokkos up for the program's lifetime, then the
// benchmarks with their context.
#define MIXDEM_KOKKOS_BENCHMARK_MAIN()                                                             \
  int main(int argc, char** argv) {                                                                \
    Kokkos::ScopeGuard kokkos(argc, argv);                                                         \
    return mixdem::bench::run_kokkos_benchmarks(argc, argv);                                       \
  }

#pragma once
// The context every benchmark program records next to its numbers (bench/README.md): the MixDEM
// version and build type, and for programs that run Kokkos kernels the execution space, its
// thread count and the Kokkos version, so a figure in a results file says what produced it.
#include "mixdem_version.hpp"

#include <benchmark/benchmark.h>

#if defined(MIXDEM_WITH_DEM)
#include <Kokkos_Core.hpp>

#include <string>
#endif

namespace mixdem::bench {

inline void add_build_context() {
  benchmark::AddCustomContext("mixdem_version", mixdem::version_string);
  benchmark::AddCustomContext("build_type", mixdem::build_type);
}

#if defined(MIXDEM_WITH_DEM)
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
#endif

} // namespace mixdem::bench

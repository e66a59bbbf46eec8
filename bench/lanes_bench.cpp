// Contacts per second of the pair pass's lane loop (kokkos_kernels/contact/pair_lanes.hpp) for
// each compiled variant of it, on one core: a batch of 64 Hertz-Mindlin contacts between balls
// of 2-12 mm radius, overlaps 1e-7 to 1e-4 m, random velocities, spins and shear histories (some
// sliding), the balls' data in L1. The baseline variant runs one contact at a time (GCC does not
// vectorize its gathers without AVX2); the ratio of the two is what AVX2 lanes buy before memory
// enters (current figures: bench/summary.sh).
// The same batch for the other laws (Burger's, contact bond, parallel bond, displacement
// softening; their histories start at creation, bonds intact) says what each law's algebra
// costs in the lane loop against Hertz-Mindlin's (BM_LawLanes/<law>).
//
//   build/release/bench/lanes_bench
#if defined(MIXDEM_WITH_DEM)
#include "bench/kokkos_context.hpp"
#include "kokkos_kernels/contact/burgers_law.hpp"
#include "kokkos_kernels/contact/contact_bond_law.hpp"
#include "kokkos_kernels/contact/displacement_softening_law.hpp"
#include "kokkos_kernels/contact/hertz_mindlin_law.hpp"
#include "kokkos_kernels/contact/pair_lanes.hpp"
#include "kokkos_kernels/contact/parallel_bond_law.hpp"

#include <Kokkos_Core.hpp>
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <type_traits>

namespace mixdem::dem {
namespace {

template <class Law> struct Batch {
  using Lanes = PairLanes<Law::state_size>;
  using Table = Kokkos::View<typename Law::Pair**, ExecSpace>;
  BallViews balls;
  StateView state;
  Table table;
  Lanes lanes;
};

// The parameters each law runs with: seed 5.3's aggregate for Hertz-Mindlin, the issue's
// Burger's example, bonds strong enough to stay intact.
template <class Law> typename Law::Pair bench_pair() {
  typename Law::Pair p;
  if constexpr (std::is_same_v<Law, HertzMindlinLaw>) {
    MaterialParams m;
    m.young_modulus = 30e9;
    m.poisson_ratio = 0.25;
    m.shear_modulus = 30e9 / 2.5;
    m.friction = 0.5;
    p = HertzMindlinLaw::pair(m, m, false);
  } else if constexpr (std::is_same_v<Law, BurgersLaw>) {
    p.normal = {1.0e6, 2.0e4, 5.0e5, 1.0e4};
    p.shear = {6.7e5, 1.3e4, 3.3e5, 6.7e3};
    p.friction = 0.5;
  } else if constexpr (std::is_same_v<Law, ParallelBondLaw>) {
    p = {1e7, 4e6, 0.5, 1e13, 4e12, 1.0, 1e12, 1e12, kAfterBreakFrictional};
  } else if constexpr (std::is_same_v<Law, ContactBondLaw>) {
    p = {1e7, 4e6, 1e9, 1e9, 0.5, kAfterBreakFrictional};
  } else {
    p = {1e7, 4e6, 1e9, 1e9, 0.5, 1.0, kAfterBreakFrictional};
  }
  return p;
}

// kLanes + 1 balls on a line, each touching the next.
template <class Law> Batch<Law> make_batch() {
  Batch<Law> batch;
  const int balls = kLanes + 1;
  batch.balls = allocate_balls(balls);
  batch.state = StateView("lanes_bench::state", kLanes, Law::state_size);
  auto x = Kokkos::create_mirror_view(batch.balls.position);
  auto v = Kokkos::create_mirror_view(batch.balls.velocity);
  auto w = Kokkos::create_mirror_view(batch.balls.angular_velocity);
  auto radius = Kokkos::create_mirror_view(batch.balls.radius);
  auto mass = Kokkos::create_mirror_view(batch.balls.inertial_mass);
  auto state = Kokkos::create_mirror_view(batch.state);
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  double along = 0.0;
  for (int i = 0; i < balls; ++i) {
    radius(i) = 0.007 + 0.005 * unit(gen);
    if (i > 0) along += radius(i - 1) + radius(i) - std::pow(10.0, -5.5 + 1.5 * unit(gen));
    x(i, 0) = along;
    x(i, 1) = 1e-6 * unit(gen);
    x(i, 2) = 1e-6 * unit(gen);
    for (int k = 0; k < 3; ++k) {
      v(i, k) = 0.05 * unit(gen);
      w(i, k) = 20.0 * unit(gen);
    }
    mass(i) = 2650.0 * 4.18879 * radius(i) * radius(i) * radius(i);
  }
  for (int l = 0; l < kLanes; ++l) {
    // Hertz-Mindlin's shear histories at random (some sliding); the others from creation.
    for (int s = 0; s < Law::state_size; ++s)
      state(l, s) = std::is_same_v<Law, HertzMindlinLaw> ? 0.3 * unit(gen) : 0.0;
    const int a = l, b = l + 1;
    batch.lanes.a[l] = a;
    batch.lanes.b[l] = b;
    batch.lanes.owned[l] = l;
    batch.lanes.dx[l] = x(b, 0) - x(a, 0);
    batch.lanes.dy[l] = x(b, 1) - x(a, 1);
    batch.lanes.dz[l] = x(b, 2) - x(a, 2);
    batch.lanes.dist2[l] = batch.lanes.dx[l] * batch.lanes.dx[l] +
                           batch.lanes.dy[l] * batch.lanes.dy[l] +
                           batch.lanes.dz[l] * batch.lanes.dz[l];
    batch.lanes.ra[l] = radius(a);
    batch.lanes.rb[l] = radius(b);
  }
  batch.lanes.count = kLanes;
  Kokkos::deep_copy(batch.balls.position, x);
  Kokkos::deep_copy(batch.balls.velocity, v);
  Kokkos::deep_copy(batch.balls.angular_velocity, w);
  Kokkos::deep_copy(batch.balls.radius, radius);
  Kokkos::deep_copy(batch.balls.inertial_mass, mass);
  Kokkos::deep_copy(batch.state, state);
  batch.table = typename Batch<Law>::Table("lanes_bench::table", 1, 1);
  auto table = Kokkos::create_mirror_view(batch.table);
  table(0, 0) = bench_pair<Law>();
  Kokkos::deep_copy(batch.table, table);
  return batch;
}

template <class Law = HertzMindlinLaw, class Run>
void run_batches(benchmark::State& st, const Run& run) {
  Batch<Law> batch = make_batch<Law>();
  EvaluateLanes<Law, typename Batch<Law>::Lanes, typename Batch<Law>::Table> body{
      batch.lanes, batch.balls, batch.state, batch.table, 1e-6};
  for (auto _ : st) {
    run(body);
    benchmark::DoNotOptimize(batch.lanes.fx);
  }
  st.counters["contacts_per_s"] = benchmark::Counter(static_cast<double>(st.iterations()) * kLanes,
                                                     benchmark::Counter::kIsRate);
}

#if defined(MIXDEM_AVX2_LANES)
void BM_ContactLanesBaseline(benchmark::State& st) {
  run_batches(st, [](auto& body) { run_lanes_baseline(body); });
}
BENCHMARK(BM_ContactLanesBaseline);

void BM_ContactLanesAvx2(benchmark::State& st) {
  if (!cpu_has_avx2()) {
    st.SkipWithError("this CPU has no AVX2");
    return;
  }
  run_batches(st, [](auto& body) { run_lanes_avx2(body); });
}
BENCHMARK(BM_ContactLanesAvx2);
#else
void BM_ContactLanes(benchmark::State& st) {
  run_batches(st, [](auto& body) { run_lanes(body); });
}
BENCHMARK(BM_ContactLanes);
#endif

// Each law through the dispatching lane loop (AVX2 where the CPU has it).
template <class Law> void BM_LawLanes(benchmark::State& st) {
  run_batches<Law>(st, [](auto& body) { run_lanes(body); });
}
BENCHMARK(BM_LawLanes<HertzMindlinLaw>)->Name("BM_LawLanes/hertz_mindlin");
BENCHMARK(BM_LawLanes<BurgersLaw>)->Name("BM_LawLanes/burgers");
BENCHMARK(BM_LawLanes<ContactBondLaw>)->Name("BM_LawLanes/contact_bond");
BENCHMARK(BM_LawLanes<ParallelBondLaw>)->Name("BM_LawLanes/parallel_bond");
BENCHMARK(BM_LawLanes<DisplacementSofteningLaw>)->Name("BM_LawLanes/displacement_softening");

} // namespace
} // namespace mixdem::dem

MIXDEM_KOKKOS_BENCHMARK_MAIN()
#else
#include <benchmark/benchmark.h>
BENCHMARK_MAIN();
#endif

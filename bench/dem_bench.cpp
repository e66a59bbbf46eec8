// DEM engine benchmarks (Google Benchmark, kokkos/core/perf_test style): fence, manual iteration
// time, figure of merit particle-steps/s, Kokkos configuration in the context.
//
//   build/release/bench/dem_bench --benchmark_filter=HertzBed
//   OMP_NUM_THREADS=2 OMP_PROC_BIND=false build/release/bench/dem_bench
//
// The bed: ball radii 0.59-9.5 mm (diameters 1.18-19 mm, the seed's packing model 3 range, size
// ratio 16) in a 0.3 m square box, placed by random sequential addition (largest first) at 40 %
// solids. Unsettled it has few contacts; the settled bed is that packing grown in place until it
// jams (bench/dense_bed.hpp: no gravity settle, which at E 30 GPa needs hours), cached as a
// particle CSV:
//   MIXDEM_BENCH_SETTLE=bed.csv build/release/bench/dem_bench   (writes the cache, minutes)
//   MIXDEM_BENCH_BED=bed.csv build/release/bench/dem_bench      (benchmarks on it)
// The benchmark itself runs the settled bed with the real constants: Hertz-Mindlin, E 30 GPa,
// mu 0.5, walls 300 GPa, gravity, local damping 0.7, dt 0.2 x Rayleigh time. Without a cache
// it falls back to the unsettled packing (few contacts: its counters say so).
//
// BM_RestingLattice gives the scaling and bytes per ball of bench/summary.sh's table;
// BM_NeighborBuild the build time per ball against size ratio (flat within 3x over a ratio of 50);
// BM_Accumulate* the full list against half list + ScatterView (docs/decisions.md).
#if defined(MIXDEM_WITH_DEM)
#include "bench/dense_bed.hpp"
#include "bench/kokkos_context.hpp"
#include "host/dem/particle_csv.hpp"
#include "host/dem/simulation.hpp"
#include "kokkos_kernels/neighbor/geometry_upload.hpp"
#include "kokkos_kernels/neighbor/neighbor_list.hpp"

#include <Kokkos_Core.hpp>
#include <Kokkos_ScatterView.hpp>
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <string>
#include <vector>

namespace mixdem::dem {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Packing {
  std::vector<math::Vec3> x;
  std::vector<double> r;
  double height = 0.0;
};

// Random sequential addition, largest first, into a box side x side x height chosen for the
// target solid fraction; a hash grid of fine cells holds every ball in all cells it touches.
Packing random_packing(int target, double r_min, double r_max, double fraction, unsigned seed) {
  std::mt19937_64 gen(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<double> radii(target);
  // Number density ~ r^-3 between r_min and r_max: equal solid volume per size octave, like a
  // dense graded aggregate.
  for (double& r : radii)
    r = r_min * std::pow(r_max / r_min, u(gen));
  // log-uniform in r gives equal counts per octave; reweight toward fines by rejection.
  for (double& r : radii)
    while (u(gen) > std::pow(r_min / r, 2.0))
      r = r_min * std::pow(r_max / r_min, u(gen));
  std::sort(radii.begin(), radii.end(), std::greater<>());
  double volume = 0.0;
  for (double r : radii)
    volume += 4.0 / 3.0 * kPi * r * r * r;
  const double side = 0.3;
  Packing p;
  p.height = volume / fraction / (side * side);
  const double cell = 2.0 * r_min;
  const int nx = static_cast<int>(side / cell) + 1, nz = static_cast<int>(p.height / cell) + 1;
  std::vector<std::vector<int>> grid(static_cast<std::size_t>(nx) * nx * nz);
  auto index = [&](int a, int b, int c) { return (static_cast<std::size_t>(c) * nx + b) * nx + a; };
  for (double r : radii) {
    for (int attempt = 0; attempt < 200; ++attempt) {
      const math::Vec3 x{r + (side - 2 * r) * u(gen), r + (side - 2 * r) * u(gen),
                         r + (p.height - 2 * r) * u(gen)};
      int lo[3], hi[3];
      for (int k = 0; k < 3; ++k) {
        lo[k] = std::max(0, static_cast<int>((x[k] - r) / cell));
        hi[k] = std::min(k == 2 ? nz - 1 : nx - 1, static_cast<int>((x[k] + r) / cell));
      }
      bool free = true;
      for (int c = lo[2]; c <= hi[2] && free; ++c)
        for (int b = lo[1]; b <= hi[1] && free; ++b)
          for (int a = lo[0]; a <= hi[0] && free; ++a)
            for (int j : grid[index(a, b, c)])
              if (math::norm(p.x[j] - x) < r + p.r[j]) {
                free = false;
                break;
              }
      if (!free) continue;
      const int id = static_cast<int>(p.r.size());
      p.x.push_back(x);
      p.r.push_back(r);
      for (int c = lo[2]; c <= hi[2]; ++c)
        for (int b = lo[1]; b <= hi[1]; ++b)
          for (int a = lo[0]; a <= hi[0]; ++a)
            grid[index(a, b, c)].push_back(id);
      break;
    }
  }
  return p;
}

Model box_model(double height, double young_modulus) {
  Model m;
  m.law = ContactLaw::HertzMindlin;
  Material rock;
  rock.young_modulus = young_modulus;
  Material wall;
  wall.young_modulus = 10.0 * young_modulus;
  m.materials = {rock, wall};
  m.local_damping = 0.7;
  m.domain_min = {-0.01, -0.01, -0.01};
  m.domain_max = {0.31, 0.31, height + 0.05};
  const double side = 0.3;
  Wall floor;
  floor.normal = {0, 0, 1};
  floor.material = 1;
  m.walls.push_back(floor);
  for (int k = 0; k < 2; ++k)
    for (int s = 0; s < 2; ++s) {
      Wall w;
      w.point[k] = s == 0 ? 0.0 : side;
      w.normal[k] = s == 0 ? 1.0 : -1.0;
      w.material = 1;
      m.walls.push_back(w);
    }
  return m;
}

ParticleSet unsettled_bed(int target, double* height) {
  const Packing pack = random_packing(target, 0.00059, 0.0095, 0.40, 7u);
  *height = pack.height;
  ParticleSet p;
  for (std::size_t i = 0; i < pack.r.size(); ++i)
    p.add(static_cast<std::int64_t>(i), pack.x[i], pack.r[i]);
  return p;
}

// A bed from a particle CSV (host/dem/particle_csv.hpp: the one MIXDEM_BENCH_SETTLE writes, or
// the particles.csv of a `mixdem pack` run); `height` is its top.
ParticleSet read_bed(const std::string& path, double* height) {
  const ParticleSet p = read_particle_csv(path);
  *height = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i)
    *height = std::max(*height, p.position[i].z + p.radius[i]);
  return p;
}

// Grows the 80000-ball packing until it jams (bench/dense_bed.hpp) and writes the cache. Fewer
// balls in the same box would leave a bed thinner than the largest balls.
int settle(const std::string& path) {
  double height = 0.0;
  const ParticleSet start = unsettled_bed(80000, &height);
  const ParticleSet bed = grow_until_jammed(box_model(height, 30e9), start, height, GrowthPlan{});
  write_particle_csv(path, bed, "dem_bench MIXDEM_BENCH_SETTLE: the jammed bed of BM_LawBed");
  return 0;
}

// Times `cycles` cycles per iteration and sets the counters every cycle benchmark reports.
void time_cycles(benchmark::State& state, Simulation& sim, int cycles) {
  const long builds_before = sim.neighbor_builds();
  long total = 0;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    sim.cycle(cycles); // fences
    state.SetIterationTime(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    total += cycles;
  }
  const double n = static_cast<double>(sim.particles().size());
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(n * cycles, benchmark::Counter::kIsIterationInvariantRate);
  state.counters["balls"] = n;
  state.counters["contacts_per_ball"] = contacts_per_ball(sim);
  state.counters["rebuilds_per_1000_cycles"] =
      1000.0 * (sim.neighbor_builds() - builds_before) / static_cast<double>(total);
}

void BM_HertzBed(benchmark::State& state) {
  double height = 0.0;
  const char* cache = std::getenv("MIXDEM_BENCH_BED");
  const ParticleSet particles =
      cache ? read_bed(cache, &height) : unsettled_bed(static_cast<int>(state.range(0)), &height);
  Simulation sim(box_model(height, 30e9), particles);
  sim.cycle(200); // let the initial overlaps relax into a contact network
  time_cycles(state, sim, 20);
}
BENCHMARK(BM_HertzBed)->Arg(80000)->UseManualTime()->Unit(benchmark::kMillisecond);

// The contact-law framework's cost (issue: Burger's bed >= 0.7x, bonded bed >= 0.6x the
// Hertz-Mindlin rate): the bed of BM_HertzBed with every ball-ball pair under one law, the walls
// Hertz-Mindlin, all runs at the Hertz run's step so that each law sees the same contacts.
// Arg: 0 Hertz-Mindlin (the model's law), 1 Burger's (Table 9-1 scale constants), 2 contact bond
// made at every pair within 0.1 mm (bonded bed), 3 Hertz-Mindlin through the mixed pass (rock
// pairs Hertz by a pair law, a second ball material named so the pass is the mixed one), 4
// parallel bond made at every pair within 0.1 mm. Only the settled bed (MIXDEM_BENCH_BED) has
// contacts for laws 0, 1 and 3 to evaluate.
void BM_LawBed(benchmark::State& state) {
  double height = 0.0;
  const char* cache = std::getenv("MIXDEM_BENCH_BED");
  const ParticleSet particles = cache ? read_bed(cache, &height) : unsettled_bed(80000, &height);
  Model model = box_model(height, 30e9);
  const double dt = Simulation(model, particles).time_step();
  model.time_step = dt;
  PairLaw pair;
  pair.material_a = pair.material_b = 0;
  const int kind = static_cast<int>(state.range(0));
  if (kind == 1) {
    BurgersLaw::Pair b;
    b.normal = {1.0e6, 2.0e4, 5.0e5, 1.0e4};
    b.shear = {4.0e5, 8.0e3, 2.0e5, 4.0e3};
    b.friction = 0.5;
    pair.law = ContactLaw::Burgers;
    pair.parameters = b;
  } else if (kind == 2) {
    ContactBondLaw::Pair c;
    c.normal_stiffness = 1e6;
    c.shear_stiffness = 5e5;
    c.normal_strength = c.shear_strength = 1e3;
    c.friction = 0.5;
    pair.law = ContactLaw::ContactBond;
    pair.parameters = c;
    pair.bonding_gap = 1e-4;
  } else if (kind == 4) {
    ParallelBondLaw::Pair c;
    c.normal_stiffness = 1e6;
    c.shear_stiffness = 5e5;
    c.friction = 0.5;
    c.bond_normal_stiffness = c.bond_shear_stiffness = 1e9; // Pa/m: k A of the order of K^n
    c.bond_tensile_strength = c.bond_shear_strength = 1e7;
    pair.law = ContactLaw::ParallelBond;
    pair.parameters = c;
    pair.bonding_gap = 1e-4;
  } else if (kind == 3) {
    pair.law = ContactLaw::HertzMindlin;
    model.materials.push_back(model.materials[0]);
    PairLaw linear; // makes the model mix laws
    linear.material_a = linear.material_b = 2;
    linear.law = ContactLaw::Linear;
    model.pair_laws.push_back(linear);
    ParticleSet with_second = particles;
    with_second.material.back() = 2; // one ball of the second material: the mixed pass
    model.pair_laws.push_back(pair);
    model.time_step.reset(); // the linear pair's step is shorter than the Hertz one
    model.time_step = Simulation(model, with_second).time_step();
    Simulation sim(model, with_second);
    sim.cycle(200);
    time_cycles(state, sim, 20);
    return;
  }
  if (kind != 0) model.pair_laws.push_back(pair);
  Simulation sim(model, particles);
  sim.cycle(200);
  time_cycles(state, sim, 20);
  state.counters["bonds"] = static_cast<double>(sim.bond_counts().intact);
}
BENCHMARK(BM_LawBed)->ArgName("law")->DenseRange(0, 4)->UseManualTime()->Unit(
    benchmark::kMillisecond);

// Scaling: a simple cubic column of equal balls (d 11.5 mm, touching) resting on the floor of a
// box whose side walls hold it, n per side across and as many layers as make the ball count, with
// the bed benchmark's constants. Particle-steps/s should stay flat from 1e4 to 1e6 balls;
// memory per ball is the growth of the resident set over building and running the simulation
// (device Views, neighbour list, contact history; this is host memory on OpenMP).
long resident_bytes() {
  std::ifstream statm("/proc/self/statm");
  long pages = 0, resident = 0;
  statm >> pages >> resident;
  return resident * 4096;
}

void BM_RestingLattice(benchmark::State& state) {
  const long target = state.range(0);
  const double d = 0.0115;
  const int side = static_cast<int>(std::lround(std::cbrt(static_cast<double>(target))));
  const int layers = static_cast<int>((target + side * side - 1) / (side * side));
  ParticleSet particles;
  for (int z = 0; z < layers; ++z)
    for (int y = 0; y < side; ++y)
      for (int x = 0; x < side; ++x)
        particles.add(static_cast<std::int64_t>(particles.size()),
                      {(x + 0.5) * d, (y + 0.5) * d, (z + 0.5) * d}, 0.5 * d);
  Model model = box_model(layers * d, 30e9);
  const double width = side * d;
  model.domain_max = {width + 0.01, width + 0.01, layers * d + 0.05};
  for (Wall& w : model.walls)
    for (int k = 0; k < 2; ++k)
      if (w.point[k] > 0.0) w.point[k] = width;
  const long rss_before = resident_bytes();
  Simulation sim(model, particles);
  sim.cycle(200);
  const long rss_after = resident_bytes();
  time_cycles(state, sim, target >= 1000000 ? 10 : 50);
  state.counters["bytes_per_ball"] =
      static_cast<double>(rss_after - rss_before) / static_cast<double>(particles.size());
}
BENCHMARK(BM_RestingLattice)
    ->Arg(10000)
    ->Arg(100000)
    ->Arg(1000000)
    ->UseManualTime()
    ->Iterations(3)
    ->Unit(benchmark::kMillisecond);

// Neighbour-list build time per ball against size ratio, same solid fraction and ball count.
void BM_NeighborBuild(benchmark::State& state) {
  const double ratio = static_cast<double>(state.range(0));
  const Packing pack = random_packing(40000, 0.0095 / ratio, 0.0095, 0.35, 3u);
  const int n = static_cast<int>(pack.r.size());
  const double skin = 0.3 * 0.0095 / ratio;
  const double lower[3] = {0, 0, 0}, upper[3] = {0.3, 0.3, pack.height};
  const bool periodic[3] = {false, false, false};
  const LevelPlan plan = plan_levels(pack.r, lower, upper, periodic, skin);
  std::vector<int> tags(n);
  for (int i = 0; i < n; ++i)
    tags[i] = i;
  const BallViews b = upload_geometry(pack.x, pack.r, plan.level_of_ball, tags);
  NeighborBuilder builder(plan, PeriodicBox{});
  NeighborList list;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    builder.build(b, list, 3);
    Kokkos::fence();
    state.SetIterationTime(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  state.counters["ns_per_ball"] = benchmark::Counter(
      1e-9 * n, benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.counters["neighbors_per_ball"] = static_cast<double>(list.entries()) / n;
  state.counters["levels"] = plan.geometry.levels;
}
BENCHMARK(BM_NeighborBuild)
    ->Arg(1)
    ->Arg(4)
    ->Arg(16)
    ->Arg(50)
    ->UseManualTime()
    ->Unit(benchmark::kMillisecond);

// Force accumulation without races, the two ways: a full list where each ball sums only its own
// contacts, against a half list (each pair once) whose forces go to both balls through a
// ScatterView (duplicated per thread on OpenMP, atomic on GPUs). Both evaluate the Hertz normal
// force on a packing whose radii are grown 3 % so pairs overlap.
// The engine uses the full list; the numbers are in the comment at the top of
// kokkos_kernels/neighbor/neighbor_list.hpp.
struct AccumulationSetup {
  BallViews balls;
  NeighborList full;
  IndexView half_offsets, half_neighbors;
};

AccumulationSetup accumulation_setup() {
  const Packing pack = random_packing(80000, 0.00059, 0.0095, 0.40, 11u);
  const int n = static_cast<int>(pack.r.size());
  std::vector<double> grown(pack.r);
  for (double& r : grown)
    r *= 1.03;
  const double lower[3] = {0, 0, 0}, upper[3] = {0.3, 0.3, pack.height};
  const bool periodic[3] = {false, false, false};
  const LevelPlan plan = plan_levels(grown, lower, upper, periodic, 0.3 * 0.00059);
  AccumulationSetup s;
  std::vector<int> tags(n);
  for (int i = 0; i < n; ++i)
    tags[i] = i;
  s.balls = upload_geometry(pack.x, grown, plan.level_of_ball, tags);
  const BallViews& b = s.balls;
  NeighborBuilder(plan, PeriodicBox{}).build(b, s.full, 3);
  auto off = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s.full.offsets);
  auto nb = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), s.full.neighbors);
  std::vector<int> ho(n + 1, 0), hn;
  for (int i = 0; i < n; ++i) {
    for (int e = off(i); e < off(i + 1); ++e)
      if (nb(e) > i) hn.push_back(nb(e));
    ho[i + 1] = static_cast<int>(hn.size());
  }
  s.half_offsets = IndexView("half_offsets", n + 1);
  s.half_neighbors = IndexView("half_neighbors", hn.size());
  Kokkos::deep_copy(s.half_offsets, Kokkos::View<int*, Kokkos::HostSpace, Kokkos::MemoryUnmanaged>(
                                        ho.data(), ho.size()));
  Kokkos::deep_copy(
      s.half_neighbors,
      Kokkos::View<int*, Kokkos::HostSpace, Kokkos::MemoryUnmanaged>(hn.data(), hn.size()));
  return s;
}

MIXDEM_HOST_DEVICE math::Vec3 hertz_normal(const math::Vec3& d, double ri, double rj) {
  const double dist = math::norm(d);
  const double overlap = ri + rj - dist;
  if (overlap <= 0.0) return {};
  const double r = 2.0 * ri * rj / (ri + rj);
  return (-1.6e10 * std::sqrt(r * overlap) * overlap / dist) * d; // on i, away from j
}

void BM_AccumulateFullList(benchmark::State& state) {
  static const AccumulationSetup s = accumulation_setup();
  const BallViews b = s.balls;
  const NeighborList list = s.full;
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    Kokkos::parallel_for(
        "mixdem::bench::full_list", StaticRange(0, b.size()), KOKKOS_LAMBDA(int i) {
          const math::Vec3 xi = load3(b.position, i);
          math::Vec3 f{};
          for (int e = list.offsets(i); e < list.offsets(i + 1); ++e) {
            const int j = list.neighbors(e);
            f += hertz_normal(load3(b.position, j) - xi, b.radius(i), b.radius(j));
          }
          store3(b.force, i, f);
        });
    Kokkos::fence();
    state.SetIterationTime(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  state.counters["balls_per_s"] =
      benchmark::Counter(b.size(), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_AccumulateFullList)->UseManualTime()->Unit(benchmark::kMillisecond);

void BM_AccumulateHalfListScatterView(benchmark::State& state) {
  static const AccumulationSetup s = accumulation_setup();
  const BallViews b = s.balls;
  const IndexView offsets = s.half_offsets, neighbors = s.half_neighbors;
  // The force View's own layout (LayoutRight on OpenMP, LayoutLeft on CUDA).
  Kokkos::Experimental::ScatterView<double* [3], Vec3View::array_layout, ExecSpace> scatter(
      b.force);
  for (auto _ : state) {
    const auto t0 = std::chrono::steady_clock::now();
    scatter.reset();
    Kokkos::parallel_for(
        "mixdem::bench::half_list", StaticRange(0, b.size()), KOKKOS_LAMBDA(int i) {
          auto access = scatter.access();
          const math::Vec3 xi = load3(b.position, i);
          math::Vec3 f{};
          for (int e = offsets(i); e < offsets(i + 1); ++e) {
            const int j = neighbors(e);
            const math::Vec3 fij =
                hertz_normal(load3(b.position, j) - xi, b.radius(i), b.radius(j));
            f += fij;
            for (int k = 0; k < 3; ++k)
              access(j, k) -= fij[k];
          }
          for (int k = 0; k < 3; ++k)
            access(i, k) += f[k];
        });
    Vec3View force = b.force;
    Kokkos::Experimental::contribute(force, scatter);
    Kokkos::fence();
    state.SetIterationTime(
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  state.counters["balls_per_s"] =
      benchmark::Counter(b.size(), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_AccumulateHalfListScatterView)->UseManualTime()->Unit(benchmark::kMillisecond);

} // namespace
} // namespace mixdem::dem

int main(int argc, char** argv) {
  Kokkos::ScopeGuard kokkos(argc, argv);
  if (const char* path = std::getenv("MIXDEM_BENCH_SETTLE")) return mixdem::dem::settle(path);
  return mixdem::bench::run_kokkos_benchmarks(argc, argv);
}
#else
#include <benchmark/benchmark.h>
BENCHMARK_MAIN();
#endif

#pragma once
// Each contact evaluated once: the full list holds every pair under both balls, and the entry
// of the ball with the lower tag (entity a, the canonical orientation) owns the pair. The
// pair pass evaluates owned entries only and writes the result to the pair's slot; the gather
// pass then walks every ball's full segment in its fixed (tag) order and reads the slots, so
// each ball still sums only its own force, in the same order on any thread count.
//
// slot(e) >= 0: entry e owns slot(e); slot(e) < 0: entry e reads slot -1 - slot(e), owned by its
// mirror entry in the neighbour's segment. Segments are sorted by tag, so the owned entries of a
// ball are the end of its segment and the mirror is found by binary search.
#include "kokkos_kernels/neighbor/neighbor_list.hpp"

#include <algorithm>
#include <vector>

namespace mixdem::dem {

// What the pair pass leaves for the gather pass, per touching pair: the force on b, the torque
// arm product n x F (ball k's moment is -(r_k - U^n / 2) n x F for both balls), U^n / 2, and the
// contact's translational stiffness (ContactForce::stiffness).
// Whether the pair touches sits apart in pair_touching (1 byte per pair instead of a 64-byte
// slot line per gap): perf on a falling model-3 bed put 25 % of the gather on that load.
enum PairResultField : int {
  kForceX = 0,
  kTorqueX = 3,
  kHalfOverlap = 6,
  kStiffness = 7,
  kPairResultFields = 8
};
using PairResultView = decltype(NeighborList::pair_result); // (pairs, kPairResultFields)

// The staged cycle. With the two passes over all balls, every pair result is written in the pair
// pass and read back twice in the gather pass after the whole list has gone by: from memory once
// the results outgrow the cache (1e6 balls: 250 MB of slots; perf put a third of the gather on
// that load, and 1e6 balls ran at 66 % of the 1e4 rate). In the spatial order a ball's partners
// lie within a band of indices around it, so the cycle runs in stages (default_stage_balls()):
// the pairs owned by the next stage of balls, then the gather of every ball whose partners are all
// paired, a band behind. Results then live for a band only and sit in a ring of slots indexed slot
// & ring_mask, sized for the widest band of live pairs (the whole list when the bands are wide, as
// before). Each pair and each ball is computed exactly as in two whole passes, so the results do
// not change; only the order of the work does.
//
// Every stage costs two launches, i.e. two barriers of the thread team, and a barrier costs a time
// slice whenever another process holds one of the cores: on the loaded 2-core machine the
// 82839-ball model-3 bed in 11 stages ran at 0.7-1.2 M particle-steps/s on 2 threads
// against 2.1-2.6 M in one stage (bench/README.md, "DEM cycle"). So the cycle is staged only when
// the results of a whole pass would not stay in cache (kStagedCycleBytes of slots, a 1e6-ball bed).
//
// A stage ends in a barrier at which every thread waits for the slowest one's last chunk, so a
// stage holds kStageBallsPerThread balls per thread. Resting 1e6-ball lattice (bench/README.md,
// "Fifth session"): 8192 balls per stage on 2 threads 7.9-8.1 M particle-steps/s, 32768 10.0-10.2
// M; on 1 thread 8192 and 16384 run alike (5.6-5.8 M), 32768 5 % slower (a longer ring of results).
constexpr int kStageBallsPerThread = 16384;
inline int default_stage_balls() {
  const long balls = static_cast<long>(kStageBallsPerThread) * ExecSpace().concurrency();
  return balls < (1L << 30) ? static_cast<int>(balls) : (1 << 30);
}
constexpr long kStagedCycleBytes = 32L << 20;

inline void allocate_pair_results(NeighborList& list, int length) {
  list.pair_result = PairResultView(
      Kokkos::view_alloc("mixdem::NeighborList::pair_result", Kokkos::WithoutInitializing), length);
  list.pair_touching =
      Kokkos::View<char*, ExecSpace>("mixdem::NeighborList::pair_touching", length);
}

// The threshold and stage length are parameters for the tests (tests/kernels/pair_schedule_test).
inline void schedule_stages(NeighborList& list, const IndexView& first, int pairs,
                            long staged_bytes, int stage_balls) {
  const int n = static_cast<int>(list.offsets.extent(0)) - 1;
  if (static_cast<long>(pairs) * kPairResultFields * static_cast<long>(sizeof(double)) <=
      staged_bytes) {
    list.stages =
        Kokkos::View<int* [2], Kokkos::HostSpace>("mixdem::NeighborList::stages", n > 0 ? 1 : 0);
    if (n > 0) list.stages(0, 0) = list.stages(0, 1) = n;
    list.ring_mask = -1;
    allocate_pair_results(list, pairs);
    return;
  }
  const int blocks = (n + kDynamicChunk - 1) / kDynamicChunk;
  const IndexView offsets = list.offsets, neighbors = list.neighbors, slot = list.slot;
  // Lowest and highest owner of the pairs each block gathers: the ball itself, or the partner of
  // an entry it does not own.
  Kokkos::View<int* [2], ExecSpace> band("mixdem::pair_slots::band", blocks);
  Kokkos::parallel_for(
      "mixdem::pair_slots::band", StaticRange(0, blocks), KOKKOS_LAMBDA(int k) {
        const int begin = k * kDynamicChunk;
        const int end = begin + kDynamicChunk < n ? begin + kDynamicChunk : n;
        int lo = begin, hi = end - 1;
        for (int e = offsets(begin); e < offsets(end); ++e) {
          if (slot(e) >= 0) continue;
          const int j = neighbors(e);
          lo = j < lo ? j : lo;
          hi = j > hi ? j : hi;
        }
        band(k, 0) = lo;
        band(k, 1) = hi;
      });
  auto band_h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), band);
  auto first_h = Kokkos::create_mirror_view_and_copy(Kokkos::HostSpace(), first);
  // need[k]: the pairs owned by balls up to need[k] must be done before block k (or any later
  // one, as blocks are gathered in order) is gathered; low[k]: the lowest owner whose slots block
  // k or a later one reads.
  std::vector<int> need(blocks), low(blocks + 1, n);
  for (int k = 0; k < blocks; ++k)
    need[k] = k > 0 ? std::max(need[k - 1], band_h(k, 1)) : band_h(k, 1);
  for (int k = blocks - 1; k >= 0; --k)
    low[k] = std::min(low[k + 1], band_h(k, 0));
  std::vector<int> stage_end;
  long window = 0;
  for (int paired = 0, gathered = 0; gathered < blocks;) {
    const int lowest = low[gathered];
    paired = std::min(n, paired + stage_balls);
    while (gathered < blocks && need[gathered] < paired)
      ++gathered;
    window = std::max(window, static_cast<long>(first_h(paired) - first_h(lowest)));
    stage_end.push_back(paired);
    stage_end.push_back(std::min(n, gathered * kDynamicChunk));
  }
  list.stages = Kokkos::View<int* [2], Kokkos::HostSpace>("mixdem::NeighborList::stages",
                                                          stage_end.size() / 2);
  for (std::size_t s = 0; s < stage_end.size() / 2; ++s) {
    list.stages(s, 0) = stage_end[2 * s];
    list.stages(s, 1) = stage_end[2 * s + 1];
  }
  long ring = 1;
  while (ring < window)
    ring *= 2;
  list.ring_mask = ring < pairs ? static_cast<int>(ring - 1) : -1;
  allocate_pair_results(list, ring < pairs ? static_cast<int>(ring) : pairs);
}

inline void assign_pair_slots(NeighborList& list, const IndexView& tag,
                              long staged_bytes = kStagedCycleBytes,
                              int stage_balls = default_stage_balls()) {
  const int n = static_cast<int>(list.offsets.extent(0)) - 1;
  const IndexView offsets = list.offsets, neighbors = list.neighbors;
  IndexView owned("mixdem::pair_slots::owned", n);
  Kokkos::parallel_for(
      "mixdem::pair_slots::count", StaticRange(0, n), KOKKOS_LAMBDA(int i) {
        int c = 0;
        for (int e = offsets(i); e < offsets(i + 1); ++e)
          c += tag(neighbors(e)) > tag(i) ? 1 : 0;
        owned(i) = c;
      });
  IndexView first("mixdem::pair_slots::first", n + 1);
  const int pairs = exclusive_scan("mixdem::pair_slots::scan", owned, first);
  list.slot =
      IndexView(Kokkos::view_alloc("mixdem::NeighborList::slot", Kokkos::WithoutInitializing),
                list.entries());
  const IndexView slot = list.slot;
  Kokkos::parallel_for(
      "mixdem::pair_slots::assign", StaticRange(0, n), KOKKOS_LAMBDA(int i) {
        const int owned_start = offsets(i + 1) - owned(i);
        for (int e = offsets(i); e < offsets(i + 1); ++e) {
          if (e >= owned_start) {
            slot(e) = first(i) + (e - owned_start);
            continue;
          }
          const int j = neighbors(e);
          int lo = offsets(j + 1) - owned(j), hi = offsets(j + 1);
          while (lo < hi) {
            const int mid = (lo + hi) / 2;
            if (tag(neighbors(mid)) < tag(i))
              lo = mid + 1;
            else
              hi = mid;
          }
          slot(e) = -1 - (first(j) + (lo - (offsets(j + 1) - owned(j))));
        }
      });
  schedule_stages(list, first, pairs, staged_bytes, stage_balls);
}

} // namespace mixdem::dem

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

namespace mixdem::dem {

// What the pair pass leaves for the gather pass, per touching pair: the force on b, the torque
// arm product n x F (ball k's moment is -(r_k - U^n / 2) n x F for both balls), U^n / 2, and |F|.
// Whether the pair touches sits apart in pair_touching (1 byte per pair instead of a 64-byte
// slot line per gap): perf on a falling model-3 bed put 25 % of the gather on that load.
enum PairResultField : int {
  kForceX = 0,
  kTorqueX = 3,
  kHalfOverlap = 6,
  kMagnitude = 7,
  kPairResultFields = 8
};
using PairResultView = decltype(NeighborList::pair_result); // (pairs, kPairResultFields)

inline void assign_pair_slots(NeighborList& list, const IndexView& tag) {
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
  list.pair_result = PairResultView(
      Kokkos::view_alloc("mixdem::NeighborList::pair_result", Kokkos::WithoutInitializing), pairs);
  list.pair_touching = Kokkos::View<char*, ExecSpace>("mixdem::NeighborList::pair_touching", pairs);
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
}

} // namespace mixdem::dem

#pragma once
// Spatial reordering for cache locality: balls sorted by the cell of the finest grid level they
// lie in, cells in Morton (Z-curve) order of their coordinates, ties by tag, so balls that
// interact sit close in memory. In x-fastest cell order a ball's neighbours one cell layer up
// were a whole layer of the bed away (~1800 balls in model 3, more than a core's L2 holds of the
// pair pass's data); along the Z-curve most are within a few dozen (bench/README.md, "Eighth
// session"). Returns old_of_new: the new ball i is the old ball old_of_new(i).
#include "kokkos_kernels/neighbor/neighbor_list.hpp"

#include <algorithm>
#include <cstdint>
#include <utility>
#include <vector>

namespace mixdem::dem {

// Bits of a cell coordinate (< 2^21) spread to every third bit.
inline std::uint64_t spread_bits(std::uint64_t v) {
  v &= 0x1fffff;
  v = (v | v << 32) & 0x1f00000000ffffULL;
  v = (v | v << 16) & 0x1f0000ff0000ffULL;
  v = (v | v << 8) & 0x100f00f00f00f00fULL;
  v = (v | v << 4) & 0x10c30c30c30c30c3ULL;
  v = (v | v << 2) & 0x1249249249249249ULL;
  return v;
}

inline std::uint64_t morton_code(int x, int y, int z) {
  return spread_bits(static_cast<std::uint64_t>(x)) |
         spread_bits(static_cast<std::uint64_t>(y)) << 1 |
         spread_bits(static_cast<std::uint64_t>(z)) << 2;
}

// Host, once per grid: each cell's position in Morton order, indexed by its x-fastest index.
inline IndexView morton_cell_rank(const GridLevel& g) {
  const int nx = g.cells[0], ny = g.cells[1], nz = g.cells[2];
  std::vector<std::pair<std::uint64_t, int>> order;
  order.reserve(static_cast<std::size_t>(nx) * ny * nz);
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x)
        order.push_back({morton_code(x, y, z), (z * ny + y) * nx + x});
  std::sort(order.begin(), order.end());
  IndexView rank("mixdem::spatial_order::cell_rank", order.size());
  auto host = Kokkos::create_mirror_view(rank);
  for (std::size_t k = 0; k < order.size(); ++k)
    host(order[k].second) = static_cast<int>(k);
  Kokkos::deep_copy(rank, host);
  return rank;
}

// `cell_rank`: morton_cell_rank of the finest level.
inline IndexView spatial_order(const GridSearch& finest, const IndexView& cell_rank,
                               const BallViews& balls) {
  const int n = balls.size();
  const int cells = static_cast<int>(cell_rank.extent(0));
  IndexView key("mixdem::spatial_order::key", n);
  IndexView count("mixdem::spatial_order::count", cells);
  const auto position = balls.position;
  Kokkos::parallel_for(
      "mixdem::spatial_order::locate", StaticRange(0, n), KOKKOS_LAMBDA(int i) {
        key(i) = cell_rank(finest.cell_of(load3(position, i), 0));
        Kokkos::atomic_fetch_add(&count(key(i)), 1);
      });
  IndexView start("mixdem::spatial_order::start", cells + 1);
  exclusive_scan("mixdem::spatial_order::scan", count, start);
  Kokkos::deep_copy(count, 0);
  IndexView order("mixdem::spatial_order::old_of_new", n);
  Kokkos::parallel_for(
      "mixdem::spatial_order::fill", StaticRange(0, n), KOKKOS_LAMBDA(int i) {
        order(start(key(i)) + Kokkos::atomic_fetch_add(&count(key(i)), 1)) = i;
      });
  // Old indices are in tag order only right after construction, so sort by tag explicitly.
  const auto tag = balls.tag;
  Kokkos::parallel_for(
      "mixdem::spatial_order::sort", StaticRange(0, cells), KOKKOS_LAMBDA(int c) {
        for (int a = start(c) + 1; a < start(c + 1); ++a) {
          const int v = order(a);
          int b = a - 1;
          while (b >= start(c) && tag(order(b)) > tag(v)) {
            order(b + 1) = order(b);
            --b;
          }
          order(b + 1) = v;
        }
      });
  return order;
}

// new(i) = old(old_of_new(i)) for a View of rank 1 or 2.
template <class V> V permuted(const V& old, const IndexView& old_of_new) {
  V out(Kokkos::view_alloc(old.label(), Kokkos::WithoutInitializing), old.layout());
  const int n = static_cast<int>(old_of_new.extent(0));
  Kokkos::parallel_for(
      "mixdem::spatial_order::permute", StaticRange(0, n), KOKKOS_LAMBDA(int i) {
        if constexpr (V::rank == 1) {
          out(i) = old(old_of_new(i));
        } else {
          for (int k = 0; k < static_cast<int>(old.extent(1)); ++k)
            out(i, k) = old(old_of_new(i), k);
        }
      });
  return out;
}

} // namespace mixdem::dem

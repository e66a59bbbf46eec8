#include "host/shape/sphere_fill.hpp"

#include "math/error.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <queue>

namespace mixdem::shape {

namespace {

struct Candidate {
  double gain; // upper bound until refreshed at the current step
  int step;    // step at which `gain` was exact
  std::size_t voxel;
  bool operator<(const Candidate& o) const {
    return gain != o.gain ? gain < o.gain : voxel > o.voxel; // ties: lowest index first
  }
};

// The hull seen along one grid axis (axis_projection) and the cells the pebbles cover.
struct Projection {
  int a = 0, b = 0, na = 0, nb = 0;
  std::vector<std::uint8_t> inside, covered;
  long cells = 0;
};

Projection project(const VoxelGrid& g, int a, int b) {
  const int n[3] = {g.nx, g.ny, g.nz};
  Projection p{a, b, n[a], n[b], axis_projection(g, a, b), {}, 0};
  p.covered.assign(p.inside.size(), 0);
  p.cells = static_cast<long>(std::count(p.inside.begin(), p.inside.end(), std::uint8_t{1}));
  return p;
}

// Uncovered inside cells whose centres lie within r of cell (u, v); optionally marks them.
long visit_disc(Projection& p, int u, int v, double r, bool mark) {
  const int m = static_cast<int>(std::floor(r));
  long gain = 0;
  for (int y = std::max(0, v - m); y <= std::min(p.nb - 1, v + m); ++y)
    for (int x = std::max(0, u - m); x <= std::min(p.na - 1, u + m); ++x) {
      const double dx = x - u, dy = y - v;
      if (dx * dx + dy * dy > r * r) continue;
      const std::size_t c = static_cast<std::size_t>(y) * p.na + x;
      if (!p.inside[c] || p.covered[c]) continue;
      ++gain;
      if (mark) p.covered[c] = 1;
    }
  return gain;
}

} // namespace

FillResult fill_with_spheres(const VoxelGrid& g, const FillOptions& options) {
  const long solid = g.count();
  if (solid == 0) throw InputError("views", "the visual hull is empty; nothing to fill");
  if (options.spheres < 1 && !options.volume_tolerance)
    throw InputError("spheres", "must be at least 1");
  const int limit = options.volume_tolerance ? options.max_spheres : options.spheres;
  const std::vector<double> d2 = squared_distance_to_outside(g);
  std::vector<std::uint8_t> covered(g.inside.size(), 0);
  auto radius_of = [&](std::size_t n) { return std::sqrt(d2[n]) - 0.5; }; // voxels
  if (!(options.silhouette_weight >= 0.0) || !std::isfinite(options.silhouette_weight))
    throw InputError("silhouette_weight", "must be a finite number >= 0");
  const bool views = options.silhouette_weight > 0.0;
  std::array<Projection, 3> projections;
  if (views) projections = {project(g, 0, 1), project(g, 1, 2), project(g, 2, 0)};
  long cells = 0;
  for (const Projection& p : projections)
    cells += p.cells;
  // Silhouette term in units of solid voxels, so that w = 0 leaves the volume counts as they are.
  const double per_cell = views ? options.silhouette_weight * solid / cells : 0.0;

  // Uncovered solid voxels within the sphere of voxel n; optionally marks them covered.
  auto visit = [&](std::size_t n, bool mark) {
    const int i = static_cast<int>(n % g.nx), j = static_cast<int>((n / g.nx) % g.ny),
              k = static_cast<int>(n / (static_cast<std::size_t>(g.nx) * g.ny));
    const double r = radius_of(n), r2 = r * r;
    const int m = static_cast<int>(std::floor(r));
    long gain = 0;
    for (int c = std::max(0, k - m); c <= std::min(g.nz - 1, k + m); ++c)
      for (int b = std::max(0, j - m); b <= std::min(g.ny - 1, j + m); ++b)
        for (int a = std::max(0, i - m); a <= std::min(g.nx - 1, i + m); ++a) {
          const double di = a - i, dj = b - j, dk = c - k;
          if (di * di + dj * dj + dk * dk > r2) continue;
          const std::size_t q = g.index(a, b, c);
          if (!g.inside[q] || covered[q]) continue;
          ++gain;
          if (mark) covered[q] = 1;
        }
    return gain;
  };
  auto view_gain = [&](std::size_t n, bool mark) {
    if (!views) return 0.0;
    const int ijk[3] = {static_cast<int>(n % g.nx), static_cast<int>((n / g.nx) % g.ny),
                        static_cast<int>(n / (static_cast<std::size_t>(g.nx) * g.ny))};
    long disc_cells = 0;
    for (Projection& p : projections)
      disc_cells += visit_disc(p, ijk[p.a], ijk[p.b], radius_of(n), mark);
    return per_cell * static_cast<double>(disc_cells);
  };

  // Initial gains are exact: an inscribed ball holds only solid voxels, all uncovered at first,
  // and its disc in each view only cells of the projection (the voxels of its columns within r
  // lie in the ball). Balls of equal radius hold equally many lattice points, so gains are cached
  // per radius.
  std::priority_queue<Candidate> queue;
  std::vector<std::pair<double, double>> initial_gains; // squared radius, gain
  for (std::size_t n = 0; n < g.inside.size(); ++n)
    if (g.inside[n]) {
      const double r2 = d2[n];
      auto it = std::find_if(initial_gains.begin(), initial_gains.end(),
                             [&](const auto& e) { return e.first == r2; });
      if (it == initial_gains.end()) {
        initial_gains.emplace_back(r2, static_cast<double>(visit(n, false)) + view_gain(n, false));
        it = initial_gains.end() - 1;
      }
      queue.push({it->second, 0, n});
    }
  FillResult result;
  long uncovered = solid;
  for (int step = 0; step < limit && !queue.empty(); ++step) {
    if (options.volume_tolerance &&
        static_cast<double>(uncovered) / solid <= *options.volume_tolerance)
      break;
    while (true) {
      Candidate top = queue.top();
      queue.pop();
      if (top.step == step) {
        if (top.gain <= 0) {
          queue = {};
          break;
        }
        uncovered -= visit(top.voxel, true);
        view_gain(top.voxel, true);
        const math::Vec3 c = g.centre(
            static_cast<int>(top.voxel % g.nx), static_cast<int>((top.voxel / g.nx) % g.ny),
            static_cast<int>(top.voxel / (static_cast<std::size_t>(g.nx) * g.ny)));
        result.pebbles.push_back({c, radius_of(top.voxel) * g.h});
        break;
      }
      top.gain = static_cast<double>(visit(top.voxel, false)) + view_gain(top.voxel, false);
      top.step = step;
      queue.push(top);
    }
  }
  result.uncovered_fraction = static_cast<double>(uncovered) / solid;
  return result;
}

} // namespace mixdem::shape

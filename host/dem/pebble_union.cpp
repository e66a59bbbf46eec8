#include "host/dem/pebble_union.hpp"

#include "host/dem/sphere_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <utility>

namespace mixdem::dem {

namespace {

std::size_t find_root(std::vector<std::size_t>& parent, std::size_t i) {
  while (parent[i] != i)
    i = parent[i] = parent[parent[i]];
  return i;
}

// Half chord of a sphere along z through (x, y), or a negative value where the ray misses it.
double half_chord(const math::Vec3& c, double r, double x, double y) {
  const double q = r * r - (x - c.x) * (x - c.x) - (y - c.y) * (y - c.y);
  return q > 0.0 ? std::sqrt(q) : -1.0;
}

// Integral over x-y of (sum of the cluster's chords - length of their union), all clipped to
// the sphere's chord: the volume the summed lenses count more than once.
double overlap_excess(const std::vector<Pebble>& cluster, const math::Vec3& centre, double radius,
                      int rays) {
  double lo[2] = {centre.x - radius, centre.y - radius},
         hi[2] = {centre.x + radius, centre.y + radius};
  double box_lo[2] = {INFINITY, INFINITY}, box_hi[2] = {-INFINITY, -INFINITY};
  for (const Pebble& p : cluster)
    for (int a = 0; a < 2; ++a) {
      box_lo[a] = std::min(box_lo[a], p.centre[a] - p.radius);
      box_hi[a] = std::max(box_hi[a], p.centre[a] + p.radius);
    }
  for (int a = 0; a < 2; ++a) {
    lo[a] = std::max(lo[a], box_lo[a]);
    hi[a] = std::min(hi[a], box_hi[a]);
    if (!(hi[a] > lo[a])) return 0.0;
  }
  const double hx = (hi[0] - lo[0]) / rays, hy = (hi[1] - lo[1]) / rays;
  std::vector<std::pair<double, double>> chords;
  double excess = 0.0;
  for (int i = 0; i < rays; ++i)
    for (int j = 0; j < rays; ++j) {
      const double x = lo[0] + (i + 0.5) * hx, y = lo[1] + (j + 0.5) * hy;
      const double hs = half_chord(centre, radius, x, y);
      if (hs <= 0.0) continue;
      chords.clear();
      double sum = 0.0;
      for (const Pebble& p : cluster) {
        const double h = half_chord(p.centre, p.radius, x, y);
        if (h <= 0.0) continue;
        const double a = std::max(p.centre.z - h, centre.z - hs);
        const double b = std::min(p.centre.z + h, centre.z + hs);
        if (b <= a) continue;
        chords.emplace_back(a, b);
        sum += b - a;
      }
      if (chords.size() < 2) continue;
      std::sort(chords.begin(), chords.end());
      double merged = 0.0, start = chords[0].first, end = chords[0].second;
      for (std::size_t k = 1; k < chords.size(); ++k) {
        if (chords[k].first > end) {
          merged += end - start;
          start = chords[k].first;
        }
        end = std::max(end, chords[k].second);
      }
      merged += end - start;
      excess += sum - merged;
    }
  return excess * hx * hy;
}

} // namespace

double pebble_union_in_sphere(const std::vector<Pebble>& pebbles, const math::Vec3& centre,
                              double radius, int rays) {
  std::vector<Pebble> touching;
  double lenses = 0.0;
  for (const Pebble& p : pebbles) {
    const double v = lens_volume(radius, p.radius, math::norm(p.centre - centre));
    if (v <= 0.0) continue;
    touching.push_back(p);
    lenses += v;
  }
  // Clusters of pebbles that overlap one another (a lone pebble's lens is exact).
  const std::size_t n = touching.size();
  std::vector<std::size_t> parent(n);
  std::iota(parent.begin(), parent.end(), std::size_t{0});
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j)
      if (math::norm(touching[i].centre - touching[j].centre) <
          touching[i].radius + touching[j].radius)
        parent[find_root(parent, i)] = find_root(parent, j);
  double excess = 0.0;
  for (std::size_t root = 0; root < n; ++root) {
    if (find_root(parent, root) != root) continue;
    std::vector<Pebble> cluster;
    for (std::size_t i = 0; i < n; ++i)
      if (find_root(parent, i) == root) cluster.push_back(touching[i]);
    if (cluster.size() > 1) excess += overlap_excess(cluster, centre, radius, rays);
  }
  return lenses - excess;
}

} // namespace mixdem::dem

#include "host/shape/angularity_refine.hpp"

#include "math/error.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace mixdem::shape {

namespace {

// The hull seen along grid axes (a, b) (axis_projection).
struct HullView {
  int a = 0, b = 0, na = 0, nb = 0;
  std::vector<std::uint8_t> inside;
};

HullView hull_view(const VoxelGrid& g, int a, int b) {
  const int n[3] = {g.nx, g.ny, g.nz};
  return {a, b, n[a], n[b], axis_projection(g, a, b)};
}

// IoU of the pebbles' discs with the hull's projection, on the projection's cells.
double view_overlap(const VoxelGrid& g, const HullView& v, const std::vector<Pebble>& pebbles) {
  long both = 0, either = 0;
  for (int q = 0; q < v.nb; ++q)
    for (int p = 0; p < v.na; ++p) {
      const double u = g.origin[v.a] + (p + 0.5) * g.h, w = g.origin[v.b] + (q + 0.5) * g.h;
      bool covered = false;
      for (const Pebble& s : pebbles) {
        const double du = u - s.centre[v.a], dw = w - s.centre[v.b];
        if (du * du + dw * dw < s.radius * s.radius) {
          covered = true;
          break;
        }
      }
      const bool in = v.inside[static_cast<std::size_t>(q) * v.na + p];
      both += in && covered;
      either += in || covered;
    }
  return either > 0 ? static_cast<double>(both) / either : 0.0;
}

// Inscribed pebbles at hull voxels on a lattice of about refine_centres points (as the fill's:
// the distance to the outside less half a voxel), full and small, none under refine_min_radius
// of the largest.
std::vector<Pebble> candidates(const VoxelGrid& g) {
  const std::vector<double> d2 = squared_distance_to_outside(g);
  const double stride = std::max(1.0, std::cbrt(static_cast<double>(g.count()) / refine_centres));
  const int s = static_cast<int>(std::lround(stride));
  const double largest = (std::sqrt(*std::max_element(d2.begin(), d2.end())) - 0.5) * g.h;
  std::vector<Pebble> out;
  for (int k = 0; k < g.nz; k += s)
    for (int j = 0; j < g.ny; j += s)
      for (int i = 0; i < g.nx; i += s) {
        const std::size_t n = g.index(i, j, k);
        const double r = (std::sqrt(d2[n]) - 0.5) * g.h;
        if (!g.inside[n]) continue;
        for (const double f : {1.0, refine_small_radius})
          if (f * r >= refine_min_radius * largest) out.push_back({g.centre(i, j, k), f * r});
      }
  return out;
}

} // namespace

std::vector<Pebble>
refine_for_angularity(const VoxelGrid& hull, std::vector<Pebble> pebbles, double target,
                      const std::function<double(const std::vector<Pebble>&)>& clump_angularity) {
  if (!(target > 0.0)) throw InputError("angularity", "the refinement needs a positive target AI");
  const std::array<HullView, 3> views{hull_view(hull, 0, 1), hull_view(hull, 1, 2),
                                      hull_view(hull, 2, 0)};
  const auto mean_iou = [&](const std::vector<Pebble>& p) {
    double iou = 0.0;
    for (const HullView& v : views)
      iou += view_overlap(hull, v, p) / 3.0;
    return iou;
  };
  const double floor = mean_iou(pebbles) - refine_max_iou_loss;
  // J, or infinity for a clump that gives up more outline than refine_max_iou_loss.
  const auto objective = [&](const std::vector<Pebble>& p) {
    const double iou = mean_iou(p);
    if (iou < floor) return std::numeric_limits<double>::infinity();
    return std::abs(clump_angularity(p) - target) / target + (1.0 - iou);
  };
  const std::vector<Pebble> pool = candidates(hull);
  double best = objective(pebbles);
  for (int pass = 0; pass < refine_passes; ++pass) {
    bool improved = false;
    for (std::size_t k = 0; k < pebbles.size(); ++k) {
      const Pebble kept = pebbles[k];
      Pebble chosen = kept;
      for (const Pebble& c : pool) {
        pebbles[k] = c;
        const double j = objective(pebbles);
        if (j < best) {
          best = j;
          chosen = c;
          improved = true;
        }
      }
      pebbles[k] = chosen;
    }
    if (!improved) break;
  }
  return pebbles;
}

} // namespace mixdem::shape

#include "host/shape/clump_maker.hpp"

#include "host/shape/angularity_refine.hpp"
#include "math/error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mixdem::shape {

namespace {

// One view of the pebbles: axes (a, b) horizontal and vertical.
Silhouette project(const std::vector<Pebble>& pebbles, int a, int b, double pixel,
                   const char* name) {
  const Box3 box = bounding_box(pebbles);
  const int margin = 3;
  const int w = static_cast<int>(std::ceil((box.hi[a] - box.lo[a]) / pixel)) + 2 * margin;
  const int h = static_cast<int>(std::ceil((box.hi[b] - box.lo[b]) / pixel)) + 2 * margin;
  std::vector<std::uint8_t> grey(static_cast<std::size_t>(w) * h, 255);
  for (int r = 0; r < h; ++r)
    for (int c = 0; c < w; ++c) {
      const double u = box.lo[a] + (c - margin + 0.5) * pixel;
      const double v = box.lo[b] + (h - 1 - r - margin + 0.5) * pixel; // rows run down
      for (const Pebble& p : pebbles) {
        const double du = u - p.centre[a], dv = v - p.centre[b];
        if (du * du + dv * dv < p.radius * p.radius) {
          grey[r * w + c] = 0;
          break;
        }
      }
    }
  return silhouette_from_grey(grey, w, h, name);
}

std::array<ViewAngularity, 3> angularity_of(const ThreeViews& v) {
  return {view_angularity(v.front), view_angularity(v.side), view_angularity(v.top)};
}

} // namespace

ThreeViews project_pebbles(const std::vector<Pebble>& pebbles, double pixel) {
  return {project(pebbles, 0, 1, pixel, "clump front projection"),
          project(pebbles, 1, 2, pixel, "clump side projection"),
          project(pebbles, 2, 0, pixel, "clump top projection")};
}

ThreeViews read_views(const std::string& front, const std::string& side, const std::string& top) {
  ThreeViews v{read_silhouette(front), read_silhouette(side), read_silhouette(top)};
  check_consistent_scale(v);
  return v;
}

ClumpReport make_clump(const ThreeViews& views, const MakeOptions& options) {
  if (!(options.sieve_size > 0.0) || !std::isfinite(options.sieve_size))
    throw InputError("size", "the sieve size must be positive");
  check_consistent_scale(views);
  ClumpReport report;
  report.particle_views = angularity_of(views);
  report.particle_angularity = particle_angularity(report.particle_views);
  const math::Vec3 e = particle_extents(views);
  report.particle_flat_elongated = flat_elongated_ratio(e.x, e.y, e.z);

  const VoxelGrid hull = voxel_hull(views, options.resolution);
  // The fill that keeps angularity: the smallest silhouette weight of the ladder whose clump AI
  // is within the tolerance of the particle's, else the closest one (see the header).
  FillResult fill;
  double best = std::numeric_limits<double>::infinity();
  for (const double w : options.keep_angularity ? silhouette_weights : std::vector<double>{0.0}) {
    FillOptions f = options.fill;
    f.silhouette_weight = w;
    FillResult trial = fill_with_spheres(hull, f);
    if (trial.pebbles.empty()) throw InputError("views", "no sphere fits inside the visual hull");
    const std::array<ViewAngularity, 3> seen = angularity_of(project_pebbles(trial.pebbles, 1.0));
    const double miss = std::abs(particle_angularity(seen) - report.particle_angularity);
    if (miss < best) {
      best = miss;
      fill = std::move(trial);
      report.silhouette_weight = w;
      report.clump_views = seen;
    }
    if (miss <= options.angularity_tolerance * report.particle_angularity) break;
  }
  // Out of tolerance at every weight: the second placement (angularity_refine.hpp). A particle
  // of AI 0 (a sphere) has no relative miss to lower.
  const double tolerance = options.angularity_tolerance * report.particle_angularity;
  if (options.keep_angularity && best > tolerance && report.particle_angularity > 0.0) {
    const auto clump_ai = [](const std::vector<Pebble>& p) {
      return particle_angularity(angularity_of(project_pebbles(p, 1.0)));
    };
    std::vector<Pebble> refined =
        refine_for_angularity(hull, fill.pebbles, report.particle_angularity, clump_ai);
    const std::array<ViewAngularity, 3> seen = angularity_of(project_pebbles(refined, 1.0));
    const double miss = std::abs(particle_angularity(seen) - report.particle_angularity);
    if (miss < best) {
      best = miss;
      fill.pebbles = std::move(refined);
      report.clump_views = seen;
      report.refined = true;
    }
  }
  report.clump_angularity = particle_angularity(report.clump_views);
  report.angularity_reached = best <= tolerance;
  // Scale from the particle's own extents (see the header), then turn into the principal frame.
  const double scale =
      options.sieve_size / std::max(std::min(e.x, e.y), std::min(std::max(e.x, e.y), e.z));
  const MassProperties raw = union_mass_properties(fill.pebbles, 1.0);
  const std::vector<Pebble> local = in_principal_frame(fill.pebbles, raw);
  report.metres_per_pixel = scale;
  report.clump.pebbles = transformed(local, math::Mat3::identity(), {}, scale);
  report.properties = union_mass_properties(report.clump.pebbles, 1.0);
  report.hull_volume = static_cast<double>(hull.count()) * std::pow(hull.h * scale, 3);
  report.volume_error =
      std::abs(report.properties.volume - report.hull_volume) / report.hull_volume;
  report.symmetric_volume_error = symmetric_volume_error(hull, fill.pebbles);
  report.view_iou = view_iou(views, fill.pebbles);
  const Box3 box = bounding_box(fill.pebbles); // along the view axes, as the particle's extents
  const math::Vec3 dims = box.hi - box.lo;
  report.clump_flat_elongated = flat_elongated_ratio(dims.x, dims.y, dims.z);
  return report;
}

} // namespace mixdem::shape

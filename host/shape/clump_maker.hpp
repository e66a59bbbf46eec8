#pragma once
// From three silhouettes to a clump template scaled to a sieve size:
//   views -> scale check -> AI and flat & elongated ratio of the particle (angularity.hpp)
//   -> visual hull (visual_hull.hpp) -> greedy sphere fill (sphere_fill.hpp)
//   -> principal frame (mass_properties.hpp) -> scale so that the particle's intermediate
//   dimension equals the sieve size -> the clump's own three projections, their AI and IoU.
// Sizing: a particle passes a square sieve opening when its intermediate dimension fits, so the
// intermediate of the particle's three extents along the view axes (particle_extents, the
// dimensions the UIAIA measures on its three views, and those of the F&E ratio) is set to
// `sieve_size` (our convention; the seed gives sizes by sieve, 9.2.2, without saying which
// dimension). It is taken from the silhouettes, not from the clump's principal frame: a particle
// with two equal principal moments (a square cross-section) turns freely in that frame, and its
// extents there would be measured along an arbitrary diagonal.
#include "host/shape/angularity.hpp"
#include "host/shape/clump_fidelity.hpp"
#include "host/shape/clump_template.hpp"
#include "host/shape/mass_properties.hpp"
#include "host/shape/sphere_fill.hpp"
#include "host/shape/visual_hull.hpp"

#include <array>
#include <string>
#include <vector>

namespace mixdem::shape {

// Keeping angularity: the fill (sphere_fill.hpp) is run with the silhouette weights of
// `silhouette_weights` in turn, volume first; the first whose clump AI (the clump's own three
// projections at the input's pixel size) is within `angularity_tolerance` of the particle's AI is
// kept, else the one closest to it. A clump still out of tolerance then gets the second
// placement of angularity_refine.hpp, kept when it comes closer (refined = true);
// angularity_reached is false when neither reaches the tolerance.
inline const std::vector<double> silhouette_weights{0.0, 0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 32.0};

struct MakeOptions {
  FillOptions fill; // its silhouette_weight is chosen as above when keep_angularity
  bool keep_angularity = true;
  double angularity_tolerance = 0.15; // relative to the particle's AI
  double sieve_size = 0.0;            // m, > 0
  int resolution = 40;                // hull voxels along the longest extent
};

struct ClumpReport {
  ClumpTemplate clump;                            // principal frame, metres
  MassProperties properties;                      // of the scaled clump, unit density (kg = m^3)
  double hull_volume = 0.0;                       // m^3, after scaling
  double volume_error = 0.0;                      // |V_clump - V_hull| / V_hull
  double symmetric_volume_error = 0.0;            // clump_fidelity.hpp
  std::array<double, 3> view_iou{};               // front, side, top (clump_fidelity.hpp)
  std::array<ViewAngularity, 3> particle_views{}; // front, side, top of the input
  double particle_angularity = 0.0;
  double particle_flat_elongated = 0.0;
  std::array<ViewAngularity, 3> clump_views{}; // projections of the clump on the same planes
  double clump_angularity = 0.0;
  double silhouette_weight = 0.0; // of the fill kept (the start of the refinement, if refined)
  bool refined = false;           // the second placement (angularity_refine.hpp) was kept
  bool angularity_reached = true; // clump AI within angularity_tolerance of the particle's
  double clump_flat_elongated = 0.0;
  double metres_per_pixel = 0.0;
};

ThreeViews read_views(const std::string& front, const std::string& side, const std::string& top);

ClumpReport make_clump(const ThreeViews& views, const MakeOptions& options);

// Orthographic projections of pebbles on the front (x-y), side (y-z) and top (z-x) planes,
// drawn with `pixel` edge length and a 3-pixel margin, in the view convention of visual_hull.hpp.
ThreeViews project_pebbles(const std::vector<Pebble>& pebbles, double pixel);

} // namespace mixdem::shape

#pragma once
// A second placement for clumps whose angularity the greedy fill misses: when no silhouette
// weight of the fill (sphere_fill.hpp) brings the clump's AI within tolerance of the particle's
// (few pebbles on an angular particle: the largest inscribed spheres round its corners off, or
// leave bumps between them), the closest fill is improved by swap local search. Each pass tries,
// for every pebble in turn, every candidate pebble in its place and keeps the swap that lowers
//   J = |AI_clump - AI_particle| / AI_particle + (1 - mean IoU of the three views),
// the IoU taken between the discs and the hull's own axis projections at voxel resolution (the
// silhouettes as the hull sees them). Candidates: hull voxel centres on a lattice of about
// `refine_centres` points, each with its inscribed radius and `refine_small_radius` times it, so
// a small pebble can sit in a corner (none under refine_min_radius of the largest); every candidate
// lies inside the hull, as the fill's. A swap that lowers the mean IoU more than
// `refine_max_iou_loss` below the start's is refused: a small disc drawn with few pixels has the
// AI of its pixel staircase, and without that bound one pebble of a particle reached the
// particle's AI as a disc covering a tenth of its views. Passes stop when no swap lowers J, or
// after `refine_passes`. Deterministic (fixed order).
#include "host/shape/clump_template.hpp"
#include "host/shape/visual_hull.hpp"

#include <functional>
#include <vector>

namespace mixdem::shape {

inline constexpr int refine_centres = 200;
inline constexpr double refine_small_radius = 0.6;
inline constexpr int refine_passes = 3;
inline constexpr double refine_max_iou_loss = 0.05;
// Of the largest inscribed radius: smaller discs are drawn with so few pixels that their outline's
// AI is that of the pixel staircase (a 1-pebble cube reached the cube's AI with a 2.5-pixel disc).
inline constexpr double refine_min_radius = 0.25;

// `clump_angularity` gives the AI of pebbles in the hull's frame (pixels), as make_clump measures
// it; `target` > 0 is the particle's AI.
std::vector<Pebble>
refine_for_angularity(const VoxelGrid& hull, std::vector<Pebble> pebbles, double target,
                      const std::function<double(const std::vector<Pebble>&)>& clump_angularity);

} // namespace mixdem::shape

#pragma once
// Three orthogonal silhouettes of one particle and their visual hull on a voxel grid.
//
// View convention (seed 9.2.2, UIAIA): front = x-y plane, side = y-z plane, top = z-x plane; in
// each image the first-named axis runs along the columns (left to right) and the second along the
// rows, pointing up the image (bottom to top). Each view thus looks down the remaining axis from
// its positive side, and the three frames are right-handed alike. Pixel units throughout; the
// shared axes (x: front columns / top rows, y: front rows / side columns, z: side rows / top
// columns) must have the same particle extent within max(2 px, 5 %), else the views do not share
// one scale.
#include "host/shape/silhouette.hpp"
#include "math/vec3.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace mixdem::shape {

struct ThreeViews {
  Silhouette front, side, top;
};

// InputError naming both files when a shared axis disagrees.
void check_consistent_scale(const ThreeViews& v);

// Particle extents along x, y, z (pixels): the mean of the two views that show each axis.
math::Vec3 particle_extents(const ThreeViews& v);

// Inside test of the hull at a point of the particle box [0, X] x [0, Y] x [0, Z] (pixels).
bool in_visual_hull(const ThreeViews& v, const math::Vec3& extents, const math::Vec3& p);

struct VoxelGrid {
  int nx = 0, ny = 0, nz = 0;
  double h = 0.0;    // voxel edge, pixels
  math::Vec3 origin; // corner of voxel (0, 0, 0)
  std::vector<std::uint8_t> inside;
  std::size_t index(int i, int j, int k) const {
    return (static_cast<std::size_t>(k) * ny + j) * nx + i;
  }
  math::Vec3 centre(int i, int j, int k) const {
    return origin + math::Vec3{(i + 0.5) * h, (j + 0.5) * h, (k + 0.5) * h};
  }
  long count() const;
};

// Voxelised hull with `resolution` voxels along the particle's longest extent, plus one empty
// voxel layer around it (so every hull voxel has an outside neighbour within the grid).
// `resolution` lies in [min_resolution, max_resolution]: the grid holds about resolution^3 voxels
// (8 million at 200) with a distance per voxel, so the bound keeps a typo from exhausting memory.
constexpr int min_resolution = 4, max_resolution = 200;
VoxelGrid voxel_hull(const ThreeViews& v, int resolution);

// The hull seen along one grid axis: cell (p, q) of grid axes (a, b), at index q * n_a + p, is 1
// when any voxel of its column is inside.
std::vector<std::uint8_t> axis_projection(const VoxelGrid& g, int a, int b);

// Exact squared Euclidean distance (in voxels^2) from each voxel centre to the nearest outside
// voxel centre (0 outside); separable lower-envelope transform of Felzenszwalb & Huttenlocher,
// "Distance transforms of sampled functions", Theory of Computing 8 (2012).
std::vector<double> squared_distance_to_outside(const VoxelGrid& g);

} // namespace mixdem::shape

#include "host/shape/visual_hull.hpp"

#include "math/error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace mixdem::shape {

namespace {

void check_axis(char axis, int a, const Silhouette& va, const char* na, int b, const Silhouette& vb,
                const char* nb) {
  const double tol = std::max(2.0, 0.05 * std::max(a, b));
  if (std::abs(a - b) > tol)
    throw InputError(vb.file, std::string("views of inconsistent scale: the particle's ") + axis +
                                  " extent is " + std::to_string(a) + " px in the " + na +
                                  " view (" + va.file + ") but " + std::to_string(b) +
                                  " px in the " + nb + " view (" + vb.file +
                                  "); shared axes must match within max(2 px, 5 %)");
}

// Pixel of a view at fractions (fh, fv) of the particle box along its horizontal and vertical
// axes; vertical fractions run up the image.
bool sample(const Silhouette& s, double fh, double fv) {
  const int c = static_cast<int>(std::floor(s.col_min + fh * s.extent_cols()));
  const int r = static_cast<int>(std::floor(s.row_max + 1 - fv * s.extent_rows()));
  return s.at(c, r);
}

// 1-D squared distance transform of f (Felzenszwalb & Huttenlocher 2012, algorithm DT(f)). Inside
// voxels carry a large finite value instead of infinity; every line has outside voxels at its ends
// (the padding layer), so the envelope there is decided by the zeros and the large values never
// win.
void transform_1d(const std::vector<double>& f, std::vector<double>& d, std::vector<int>& v,
                  std::vector<double>& z) {
  const int n = static_cast<int>(f.size());
  constexpr double inf = std::numeric_limits<double>::infinity();
  int k = 0;
  v[0] = 0;
  z[0] = -inf;
  z[1] = inf;
  for (int q = 1; q < n; ++q) {
    double s = ((f[q] + 1.0 * q * q) - (f[v[k]] + 1.0 * v[k] * v[k])) / (2.0 * q - 2.0 * v[k]);
    while (s <= z[k]) {
      --k;
      s = ((f[q] + 1.0 * q * q) - (f[v[k]] + 1.0 * v[k] * v[k])) / (2.0 * q - 2.0 * v[k]);
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = inf;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q)
      ++k;
    const double dq = q - v[k];
    d[q] = dq * dq + f[v[k]];
  }
}

} // namespace

void check_consistent_scale(const ThreeViews& v) {
  check_axis('x', v.front.extent_cols(), v.front, "front", v.top.extent_rows(), v.top, "top");
  check_axis('y', v.front.extent_rows(), v.front, "front", v.side.extent_cols(), v.side, "side");
  check_axis('z', v.side.extent_rows(), v.side, "side", v.top.extent_cols(), v.top, "top");
}

math::Vec3 particle_extents(const ThreeViews& v) {
  return {0.5 * (v.front.extent_cols() + v.top.extent_rows()),
          0.5 * (v.front.extent_rows() + v.side.extent_cols()),
          0.5 * (v.side.extent_rows() + v.top.extent_cols())};
}

bool in_visual_hull(const ThreeViews& v, const math::Vec3& e, const math::Vec3& p) {
  const double fx = p.x / e.x, fy = p.y / e.y, fz = p.z / e.z;
  if (fx < 0 || fy < 0 || fz < 0 || fx >= 1 || fy >= 1 || fz >= 1) return false;
  return sample(v.front, fx, fy) && sample(v.side, fy, fz) && sample(v.top, fz, fx);
}

long VoxelGrid::count() const {
  return static_cast<long>(std::count(inside.begin(), inside.end(), std::uint8_t{1}));
}

std::vector<std::uint8_t> axis_projection(const VoxelGrid& g, int a, int b) {
  const int n[3] = {g.nx, g.ny, g.nz};
  std::vector<std::uint8_t> cells(static_cast<std::size_t>(n[a]) * n[b], 0);
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i)
        if (g.inside[g.index(i, j, k)]) {
          const int ijk[3] = {i, j, k};
          cells[static_cast<std::size_t>(ijk[b]) * n[a] + ijk[a]] = 1;
        }
  return cells;
}

VoxelGrid voxel_hull(const ThreeViews& v, int resolution) {
  if (resolution < min_resolution || resolution > max_resolution)
    throw InputError("resolution", "must lie in [" + std::to_string(min_resolution) + ", " +
                                       std::to_string(max_resolution) + "] voxels, got " +
                                       std::to_string(resolution));
  const math::Vec3 e = particle_extents(v);
  VoxelGrid g;
  g.h = std::max({e.x, e.y, e.z}) / resolution;
  g.nx = static_cast<int>(std::ceil(e.x / g.h)) + 2;
  g.ny = static_cast<int>(std::ceil(e.y / g.h)) + 2;
  g.nz = static_cast<int>(std::ceil(e.z / g.h)) + 2;
  g.origin = {-g.h, -g.h, -g.h};
  g.inside.assign(static_cast<std::size_t>(g.nx) * g.ny * g.nz, 0);
  for (int k = 0; k < g.nz; ++k)
    for (int j = 0; j < g.ny; ++j)
      for (int i = 0; i < g.nx; ++i)
        g.inside[g.index(i, j, k)] = in_visual_hull(v, e, g.centre(i, j, k)) ? 1 : 0;
  return g;
}

std::vector<double> squared_distance_to_outside(const VoxelGrid& g) {
  constexpr double far = 1e20; // "no outside voxel seen yet", see transform_1d
  std::vector<double> d(g.inside.size());
  for (std::size_t n = 0; n < d.size(); ++n)
    d[n] = g.inside[n] ? far : 0.0;
  const int len = std::max({g.nx, g.ny, g.nz});
  std::vector<double> f(len), out(len), z(len + 1);
  std::vector<int> v(len);
  auto pass = [&](int n, int count_a, int count_b, auto idx) {
    f.resize(n);
    out.resize(n);
    for (int a = 0; a < count_a; ++a)
      for (int b = 0; b < count_b; ++b) {
        for (int q = 0; q < n; ++q)
          f[q] = d[idx(q, a, b)];
        transform_1d(f, out, v, z);
        for (int q = 0; q < n; ++q)
          d[idx(q, a, b)] = out[q];
      }
  };
  pass(g.nx, g.ny, g.nz, [&](int q, int a, int b) { return g.index(q, a, b); });
  pass(g.ny, g.nx, g.nz, [&](int q, int a, int b) { return g.index(a, q, b); });
  pass(g.nz, g.nx, g.ny, [&](int q, int a, int b) { return g.index(a, b, q); });
  return d;
}

} // namespace mixdem::shape

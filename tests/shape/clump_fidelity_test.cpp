// The clump's size rule, its fidelity measures (symmetric volume error, IoU per view) and the fill
// that keeps angularity, on silhouettes whose solids are known in closed form.
#include "host/shape/angularity_refine.hpp"
#include "host/shape/clump_fidelity.hpp"
#include "host/shape/clump_maker.hpp"

#include "math/error.hpp"

#include <gtest/gtest.h>

#include "tests/shape/shape_test_support.hpp"

#include <cmath>

using namespace mixdem::shape;
using shape_test::pi;

namespace {

// Rectangle of w x h pixels with corner radius rc, in a 10-pixel white margin.
Silhouette rounded_rectangle(double w, double h, double rc, const std::string& name) {
  const int nw = static_cast<int>(w) + 20, nh = static_cast<int>(h) + 20;
  Silhouette s = shape_test::raster(nw, nh, [&](double u, double v) {
    const double x = std::abs(u - nw / 2.0), y = std::abs(v - nh / 2.0);
    const double ax = w / 2 - rc, ay = h / 2 - rc;
    if (x > w / 2 || y > h / 2) return false;
    if (x <= ax || y <= ay) return true;
    return std::hypot(x - ax, y - ay) <= rc;
  });
  s.file = name;
  return s;
}

// Box of dx x dy x dz pixels with rounded vertical edges of radius rc in every view.
ThreeViews box_views(double dx, double dy, double dz, double rc = 0.0) {
  return {rounded_rectangle(dx, dy, rc, "front.png"), rounded_rectangle(dy, dz, rc, "side.png"),
          rounded_rectangle(dz, dx, rc, "top.png")};
}

// Resolution 24 keeps the fills of the angularity ladder quick; the outlines (80 px) stay fine
// enough for the AI.
MakeOptions sized(double size, int spheres, bool keep_angularity = true) {
  MakeOptions o;
  o.resolution = 24;
  o.sieve_size = size;
  o.fill.spheres = spheres;
  o.keep_angularity = keep_angularity;
  return o;
}

} // namespace

// A 2:1:1 box drawn as 160 x 80, 80 x 80 and 80 x 160 px made at 10 mm: its intermediate
// dimension is 10 mm, so the hull is 20 x 10 x 10 mm = 2.0e-6 m^3. At resolution 24 the voxel
// edge is 20/3 px and the 160 x 80 x 80 px box is exactly 24 x 12 x 12 voxels, so the hull volume
// is exact to round-off (1e-9). The principal frame of a square cross-section turns freely about
// the long axis; the size must not depend on the fill (1, 5 or 14 pebbles turn that frame
// differently).
TEST(ClumpSize, TwoToOneToOneBoxHasItsClosedFormVolume) {
  for (int spheres : {1, 5, 14}) {
    const ClumpReport r = make_clump(box_views(160, 80, 80), sized(0.01, spheres, false));
    EXPECT_NEAR(r.hull_volume, 2.0e-6, 2.0e-6 * 1e-9) << spheres;
    EXPECT_NEAR(r.metres_per_pixel, 0.01 / 80, 1e-15) << spheres;
    EXPECT_NEAR(r.particle_flat_elongated, 2.0, 1e-12);
  }
}

TEST(ClumpSize, CubeHasItsClosedFormVolume) {
  for (int spheres : {1, 14}) {
    const ClumpReport r = make_clump(box_views(80, 80, 80), sized(0.0095, spheres, false));
    EXPECT_NEAR(r.hull_volume, std::pow(0.0095, 3), std::pow(0.0095, 3) * 1e-9) << spheres;
  }
}

// One sphere of radius R = 16 voxels at the centre of a 32-voxel cube: symmetric error
// 1 - (4/3 pi R^3) / L^3 = 0.511. Centred on a corner, 7/8 of it sticks out of the hull and 1/8
// covers it: (7/8 Vs + L^3 - 1/8 Vs) / L^3 = 1 + 3/4 Vs / L^3 = 1.785. Lattice counts of a
// 16-voxel sphere are within 1 % of its volume (surface band / volume ~ 3 / (2 R) times the mean
// band error, well under that); tolerance 0.01.
TEST(ClumpFidelity, SymmetricVolumeErrorOfASphereInAndAcrossACube) {
  const VoxelGrid g = voxel_hull(box_views(64, 64, 64), 32); // h = 2 px, cube [0, 64]^3
  const double side = 64.0, r = 32.0, vs = 4.0 / 3 * pi * r * r * r, vc = side * side * side;
  EXPECT_NEAR(symmetric_volume_error(g, {{{32, 32, 32}, r}}), 1 - vs / vc, 0.01);
  EXPECT_NEAR(symmetric_volume_error(g, {{{0, 0, 0}, r}}), 1 + 0.75 * vs / vc, 0.01);
  EXPECT_NEAR(symmetric_volume_error(g, {}), 1.0, 1e-12);
}

// A cube's square views against a centred sphere: each view's IoU is the disc over the square,
// pi R^2 / L^2. A sphere on a corner: in every view a quarter disc inside, three quarters outside,
// IoU = (pi R^2 / 4) / (L^2 + 3/4 pi R^2). Pixel counts of a 24-px disc are within 0.5 % of its
// area; tolerance 0.005 on the IoU.
TEST(ClumpFidelity, ViewIouOfACubeAgainstASphere) {
  const ThreeViews v = box_views(64, 64, 64);
  const double side = 64.0, r = 24.0, disc = pi * r * r;
  for (double iou : view_iou(v, {{{32, 32, 32}, r}}))
    EXPECT_NEAR(iou, disc / (side * side), 0.005);
  for (double iou : view_iou(v, {{{0, 0, 0}, r}}))
    EXPECT_NEAR(iou, 0.25 * disc / (side * side + 0.75 * disc), 0.005);
  for (double iou : view_iou(v, {}))
    EXPECT_EQ(iou, 0.0);
}

// Round to angular: a sphere, then cubes whose edges are rounded with radii 0.35, 0.2, 0.1 and 0
// of the side. The particle's AI rises along the family, and the clump's (11 and 14 pebbles, the
// seed's range, its own projections) must rise with it; each clump AI within 15 % of its
// particle's except the sphere's (AI 0: the pebbles leave a bumpy outline, AI under 120; measured
// at 14: 24, 85, 215, 452, 520, at 11: 51, 91, 246, 383, 440, against 0, 100, 250, 430, 510).
TEST(AngularityFill, RoundToAngularFamilyKeepsItsOrder) {
  for (int spheres : {11, 14}) {
    double particle = -1.0, clump = -1.0;
    for (double f : {0.5, 0.35, 0.2, 0.1, 0.0}) {
      const ClumpReport r = make_clump(box_views(80, 80, 80, 80 * f), sized(0.01, spheres));
      EXPECT_GT(r.particle_angularity, particle) << f;
      EXPECT_GT(r.clump_angularity, clump) << spheres << " pebbles, corner radius " << f;
      if (f < 0.5) {
        EXPECT_TRUE(r.angularity_reached) << f;
        EXPECT_LE(std::abs(r.clump_angularity - r.particle_angularity),
                  0.15 * r.particle_angularity)
            << f;
      } else {
        EXPECT_LT(r.clump_angularity, 120.0);
      }
      particle = r.particle_angularity;
      clump = r.clump_angularity;
    }
  }
}

// Where no weight of the ladder reaches the cube's AI (510): 4 pebbles stay too round, 6 too
// bumpy (measured 604, 18 % over). The second placement brings both within 15 % and says so.
TEST(AngularityFill, SecondPlacementReachesWhatTheLadderMisses) {
  for (int spheres : {4, 6}) {
    const ClumpReport r = make_clump(box_views(80, 80, 80), sized(0.01, spheres));
    EXPECT_TRUE(r.refined) << spheres;
    EXPECT_TRUE(r.angularity_reached) << spheres;
    EXPECT_LE(std::abs(r.clump_angularity - r.particle_angularity), 0.15 * r.particle_angularity)
        << spheres;
    EXPECT_EQ(r.clump.pebbles.size(), static_cast<std::size_t>(spheres));
  }
  // Within tolerance already: the ladder's fill is kept as it is.
  EXPECT_FALSE(make_clump(box_views(80, 80, 80), sized(0.01, 14)).refined);
}

// The refinement on its own: from the volume-only 4-pebble fill of the cube (AI far below 510), it
// lowers the AI miss, keeps the count, and every pebble stays inscribed in the hull (radius at
// most the distance from its voxel centre to the outside less half a voxel, as the fill's).
TEST(AngularityFill, RefinementMovesTowardTheTargetInsideTheHull) {
  const ThreeViews views = box_views(80, 80, 80);
  const VoxelGrid hull = voxel_hull(views, 24);
  FillOptions f;
  f.spheres = 4;
  const std::vector<Pebble> start = fill_with_spheres(hull, f).pebbles;
  const auto ai = [](const std::vector<Pebble>& p) {
    const ThreeViews seen = project_pebbles(p, 1.0);
    return particle_angularity(
        {view_angularity(seen.front), view_angularity(seen.side), view_angularity(seen.top)});
  };
  const double target = 510.0;
  const std::vector<Pebble> refined = refine_for_angularity(hull, start, target, ai);
  ASSERT_EQ(refined.size(), start.size());
  EXPECT_LT(std::abs(ai(refined) - target), 0.5 * std::abs(ai(start) - target));
  const std::vector<double> d2 = squared_distance_to_outside(hull);
  for (const Pebble& p : refined) {
    const mixdem::math::Vec3 ijk = (p.centre - hull.origin) / hull.h;
    const std::size_t n =
        hull.index(static_cast<int>(ijk.x), static_cast<int>(ijk.y), static_cast<int>(ijk.z));
    ASSERT_TRUE(hull.inside[n]);
    EXPECT_LE(p.radius, (std::sqrt(d2[n]) - 0.5) * hull.h + 1e-9);
  }
  EXPECT_THROW(refine_for_angularity(hull, start, 0.0, ai), mixdem::InputError);
}

// The volume-only fill (keep_angularity off) rounds the cube off: its clump AI falls short of the
// particle's by more than the tolerance (measured 292 against 510), which the angularity-keeping
// fill closes (520).
TEST(AngularityFill, VolumeOnlyFillLosesTheCubesAngularity) {
  const ClumpReport volume_only = make_clump(box_views(80, 80, 80), sized(0.01, 14, false));
  EXPECT_EQ(volume_only.silhouette_weight, 0.0);
  EXPECT_FALSE(volume_only.angularity_reached);
  const ClumpReport kept = make_clump(box_views(80, 80, 80), sized(0.01, 14));
  EXPECT_TRUE(kept.angularity_reached);
  EXPECT_GT(kept.silhouette_weight, 0.0);
  EXPECT_GT(kept.clump_angularity, volume_only.clump_angularity);
}

// An AI the budget cannot reach: one pebble of a cube is a sphere (AI near 0 against 510); the
// best reached is reported, not an error.
TEST(AngularityFill, UnreachableTargetReportsTheBestReached) {
  const ClumpReport r = make_clump(box_views(80, 80, 80), sized(0.01, 1));
  EXPECT_FALSE(r.angularity_reached);
  EXPECT_LT(r.clump_angularity, 0.5 * r.particle_angularity);
}

TEST(AngularityFill, NegativeSilhouetteWeightIsRefused) {
  FillOptions f;
  f.silhouette_weight = -1.0;
  EXPECT_THROW(fill_with_spheres(voxel_hull(box_views(40, 40, 40), 16), f), mixdem::InputError);
}

// Union volume of a clump's pebbles inside a measurement sphere (host/dem/pebble_union.hpp) and
// porosity / stress in measurement spheres for clump beds, against closed forms.
#include "host/dem/measurement.hpp"
#include "host/dem/pebble_union.hpp"
#include "host/dem/sphere_geometry.hpp"
#include "tests/mixdesign/input_error_message.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <tuple>

using namespace mixdem::dem;
using mixdem::math::Vec3;
using mixdem::testing::input_error_message;

// Tolerance of the ray quadrature (128 x 128 rays over a cluster): the excess it integrates is
// continuous with square-root edges, so the midpoint rule's error falls as h^1.5; 2e-4 of the
// cluster's volume holds with a margin of about 2 over the errors measured below.
constexpr double kQuadrature = 2e-4;

// A lone pebble, or pebbles that do not overlap, are exact lenses with the sphere (eq. (5.18)'s
// volume as PFC counts it), to round-off.
TEST(PebbleUnion, LonePebblesAreExactLenses) {
  const Vec3 o{0.1, -0.2, 0.3};
  EXPECT_DOUBLE_EQ(pebble_union_in_sphere({{{0.1, -0.2, 0.3}, 0.4}}, o, 1.0), sphere_volume(0.4));
  EXPECT_DOUBLE_EQ(pebble_union_in_sphere({{{0.9, -0.2, 0.3}, 0.4}}, o, 1.0),
                   lens_volume(1.0, 0.4, 0.8));
  EXPECT_DOUBLE_EQ(
      pebble_union_in_sphere({{{0.9, -0.2, 0.3}, 0.3}, {{-0.5, -0.2, 0.3}, 0.3}}, o, 1.0),
      lens_volume(1.0, 0.3, 0.8) + sphere_volume(0.3));
  EXPECT_EQ(pebble_union_in_sphere({{{3.0, 0.0, 0.0}, 0.4}}, o, 1.0), 0.0);
}

// Two overlapping pebbles wholly inside: 2 V - V_lens (the lens counted once), equal and
// unequal radii, the pair along a diagonal so no ray is aligned with the axis between them.
TEST(PebbleUnion, OverlappingPairInsideCountsItsLensOnce) {
  const Vec3 o{0, 0, 0};
  const Vec3 axis = Vec3{1, 2, 2} / 3.0;
  for (const auto& [r1, r2, d] :
       {std::tuple{0.3, 0.3, 0.2}, std::tuple{0.35, 0.2, 0.3}, std::tuple{0.3, 0.25, 0.5}}) {
    const double exact = sphere_volume(r1) + sphere_volume(r2) - lens_volume(r1, r2, d);
    const double v = pebble_union_in_sphere({{-0.1 * axis, r1}, {(d - 0.1) * axis, r2}}, o, 1.0);
    EXPECT_NEAR(v / exact, 1.0, kQuadrature) << r1 << " " << r2 << " " << d;
    // The sum of lenses, what ball-by-ball counting gives, is off by the whole lens.
    EXPECT_GT(sphere_volume(r1) + sphere_volume(r2) - v, 0.9 * lens_volume(r1, r2, d));
  }
}

// A pebble cut by the sphere's boundary, with a smaller pebble of its clump inside it: the union
// inside the sphere is the big pebble's cap-bounded lens with the sphere, in closed form.
TEST(PebbleUnion, PebbleCutByTheBoundaryIsItsLens) {
  const Vec3 o{0, 0, 0};
  for (const double d : {0.7, 0.9, 1.1}) {
    const double exact = lens_volume(1.0, 0.4, d);
    const double v =
        pebble_union_in_sphere({{{d, 0, 0}, 0.4}, {{d - 0.1, 0.05, 0.0}, 0.2}}, o, 1.0);
    EXPECT_NEAR(v / exact, 1.0, kQuadrature) << d;
  }
  // Two pebbles overlapping each other, one wholly inside and one wholly outside the sphere
  // apart from a cap: the inside one's volume plus the outer one's lens with the sphere, less
  // the part of their lens inside the sphere (here all of it lies inside: the pair's lens sits
  // at x in [0.75, 0.85], the sphere's boundary at 1).
  const double inner = sphere_volume(0.25), outer = lens_volume(1.0, 0.3, 1.1);
  const double v = pebble_union_in_sphere({{{0.6, 0, 0}, 0.25}, {{1.1, 0, 0}, 0.3}}, o, 1.0);
  EXPECT_NEAR(v / (inner + outer - lens_volume(0.25, 0.3, 0.5)), 1.0, kQuadrature);
}

// Three pebbles in a row, neighbours overlapping, the outer two apart: 3 V - 2 V_lens (the
// chords of three pebbles merged on one ray).
TEST(PebbleUnion, ChainOfThreeMergesEveryChord) {
  const double r = 0.3, d = 0.36;
  const double exact = 3.0 * sphere_volume(r) - 2.0 * lens_volume(r, r, d);
  const Vec3 axis = Vec3{2, -1, 2} / 3.0;
  const double v =
      pebble_union_in_sphere({{-d * axis, r}, {{0, 0, 0}, r}, {d * axis, r}}, {0, 0, 0}, 1.0);
  EXPECT_NEAR(v / exact, 1.0, kQuadrature);
}

namespace {

// One clump of two pebbles (radius r, centres +-L along x about its centre of mass) and one free
// ball far from it.
ParticleSet clump_and_ball(double r, double L) {
  ParticleSet p;
  p.add(1, {-L, 0, 0}, r);
  p.add(2, {L, 0, 0}, r);
  p.clump = {0, 0};
  ClumpBody b;
  b.id = 10;
  p.clumps.push_back(b);
  p.add(3, {5, 0, 0}, 0.5);
  return p;
}

} // namespace

// Porosity in a sphere holding the clump: its union once, the free ball by its lens.
TEST(PebbleUnion, PorosityOfAClumpBedCountsEachClumpOnce) {
  const double r = 0.3, L = 0.1, R = 1.0;
  const ParticleSet p = clump_and_ball(r, L);
  const PorosityMeasurement m = measure_porosity(p, {{0, 0, 0}, R});
  const double clump = 2.0 * sphere_volume(r) - lens_volume(r, r, 2 * L);
  EXPECT_NEAR(m.solid_volume / clump, 1.0, kQuadrature);
  EXPECT_NEAR(m.porosity, 1.0 - clump / sphere_volume(R), kQuadrature);
  EXPECT_EQ(m.balls_touching, 2);
  EXPECT_EQ(m.balls_inside, 2);
  EXPECT_EQ(m.clumps_touching, 1);
  // A sphere around the free ball only: its exact volume, no clump.
  const PorosityMeasurement b = measure_porosity(p, {{5, 0, 0}, 1.0});
  EXPECT_DOUBLE_EQ(b.solid_volume, sphere_volume(0.5));
  EXPECT_EQ(b.clumps_touching, 0);
}

// Stress in a sphere holding a clump squeezed along x by two walls with force F at its pebbles'
// outer points x = +-(L + r): a clump is one body, so the arms run from its centre of mass,
// sigma_xx = (1 - n) / V_clump (-2 (L + r) F); from each pebble's centre they would be r.
TEST(PebbleUnion, StressTakesAClumpAsOneBody) {
  const double r = 0.3, L = 0.1, F = 2.0, V = 0.2;
  const ParticleSet p = clump_and_ball(r, L);
  const std::vector<ContactRecord> contacts = {
      {2, -1, {L + r, 0, 0}, {1, 0, 0}, {-F, 0, 0}, 1e-6},
      {1, -2, {-L - r, 0, 0}, {-1, 0, 0}, {F, 0, 0}, 1e-6}};
  const MeasurementSphere s{{0, 0, 0}, 1.0};
  const double n = measure_porosity(p, s).porosity;
  const auto sigma = stress_in_sphere(p, contacts, s, {V});
  EXPECT_NEAR(sigma(0, 0), (1.0 - n) / V * (-2.0 * (L + r) * F), 1e-12);
  EXPECT_NEAR(sigma(1, 1), 0.0, 1e-15);
  EXPECT_NE(input_error_message([&] { stress_in_sphere(p, contacts, s); }).find("clump_volumes"),
            std::string::npos);
}

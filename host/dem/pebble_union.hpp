#pragma once
// Volume of one clump's pebbles inside a measurement sphere, the pebbles' overlaps counted once
// (union volume): what porosity in measurement spheres needs for clump beds, where a clump's
// pebbles overlap by a large fraction of their volume and summed lenses would count it twice.
#include "math/vec3.hpp"

#include <vector>

namespace mixdem::dem {

struct Pebble {
  math::Vec3 centre; // m
  double radius = 0.0;
};

// Rays per axis over a cluster's extent in pebble_union_in_sphere. The quadrature only sees the
// overlap excess; at 128 the union of a cluster is within about 1e-4 of its volume (measured on
// closed forms in tests/dem/pebble_union_test.cpp).
constexpr int pebble_union_rays = 128;

// V((P_1 u ... u P_n) n S) for pebbles P_i and the sphere S (centre, radius). Pebbles touching S
// are split into clusters of mutual overlap; a lone pebble contributes its exact lens with S
// (eq. (5.18)'s PFC volume); a cluster contributes the sum of its exact lenses minus the overlap
// excess, integrated along z exactly (the pebbles' chords clipped to S's chord, merged) and over
// x-y by the midpoint rule on `rays` x `rays` rays across the cluster's extent. Deterministic.
double pebble_union_in_sphere(const std::vector<Pebble>& pebbles, const math::Vec3& centre,
                              double radius, int rays = pebble_union_rays);

} // namespace mixdem::dem

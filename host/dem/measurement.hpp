#pragma once
// Host-side measurements on a particle configuration (seed 5.3.1, 5.3.4, 5.3.6, 5.3.7), exact
// rather than sampled: porosity in measurement spheres from ball-sphere lens volumes (PFC's
// `measure`), bed height, coordination number, mean contact force, contact statistics of the
// balls above a size ("ball hiding"), and the average stress tensor in a measurement sphere.
#include "host/dem/particle_set.hpp"
#include "host/dem/simulation.hpp"
#include "math/vec3.hpp"

#include <cstdint>
#include <vector>

namespace mixdem::dem {

struct MeasurementSphere {
  math::Vec3 centre; // m
  double radius = 0.0;
};

struct PorosityMeasurement {
  MeasurementSphere sphere;
  double solid_volume = 0.0; // m3 of ball material inside the sphere
  double porosity = 0.0;     // eq. (5.18): 1 - V_s / V
  long balls_touching = 0;   // balls with any volume inside
  long balls_inside = 0;     // balls wholly inside
  long clumps_touching = 0;  // clumps with a pebble touching the sphere
};

// A measurement sphere's radius must be finite and positive, with a volume that is a normal
// double (a radius of 1e-300 m has volume 0 and the porosity 0/0): InputError naming `field`.
void check_measurement_radius(double radius, const std::string& field);
// Bound on random measurement spheres (each is a pass over every ball).
constexpr long max_measurement_spheres = 100'000;

// Ball-ball overlaps (a few 1e-4 of a radius in a settled bed) are counted twice, as PFC does.
// A clump's pebbles count by their union inside the sphere (pebble_union_in_sphere), so the
// overlaps within one clump are counted once; contact overlaps between clumps are counted twice
// as between balls.
PorosityMeasurement measure_porosity(const ParticleSet& particles, const MeasurementSphere& s);

// `count` spheres of `radius` with centres uniform in the box [min + radius, max - radius], as
// the seed's five random measurement points (Table 5-10). Throws InputError when the sphere does
// not fit in the box, and for a count outside [0, max_measurement_spheres]. Deterministic for a
// seed.
std::vector<MeasurementSphere> random_measurement_spheres(int count, double radius,
                                                          const math::Vec3& min,
                                                          const math::Vec3& max,
                                                          std::uint64_t seed);

// Height of the highest ball top above the floor at `floor_z`.
double bed_height(const ParticleSet& particles, double floor_z);

struct ContactStatistics {
  long balls = 0;                   // balls at or above the size limit
  long ball_contacts = 0;           // ball-ball contacts between two such balls
  long wall_contacts = 0;           // ball-wall contacts of such balls
  double coordination_number = 0.0; // 2 ball_contacts / balls (wall contacts not counted)
  // Over the counted contacts (ball-ball, plus ball-wall when walls are included): seed 5.3.7
  // "total normal contact force divided by total contact numbers".
  double mean_normal_force = 0.0; // N
  double max_normal_force = 0.0;  // N
  double std_normal_force = 0.0;  // N, population standard deviation
};

// Statistics of the contacts among balls with radius >= min_radius, the others hidden (seed
// 5.3.6). Contacts whose ball ids are not in `particles` are an InputError.
ContactStatistics contact_statistics(const ParticleSet& particles,
                                     const std::vector<ContactRecord>& contacts,
                                     double min_radius = 0.0, bool include_walls = false);

// Average stress in a measurement sphere (PFC measurement logic, tension positive):
// sigma_ij = (1 - n) / sum V_b * sum_b sum_c (x_c - x_b)_i F_j, over balls b whose centres lie in
// the sphere, their contacts c (walls included) with F the force on b, and n the porosity of the
// sphere. Pa. A clump is one body b: its centre of mass for x_b and for being in the sphere,
// its union volume from `clump_volumes` (m3, one per ParticleSet::clumps entry; InputError when
// the sizes differ) for V_b.
math::Mat3 stress_in_sphere(const ParticleSet& particles,
                            const std::vector<ContactRecord>& contacts, const MeasurementSphere& s,
                            const std::vector<double>& clump_volumes = {});

} // namespace mixdem::dem

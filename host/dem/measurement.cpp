#include "host/dem/measurement.hpp"

#include "host/dem/pebble_union.hpp"
#include "host/dem/sphere_geometry.hpp"
#include "host/dem/uniform_stream.hpp"
#include "math/error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <unordered_map>

namespace mixdem::dem {

namespace {

std::unordered_map<std::int64_t, std::size_t> index_by_id(const ParticleSet& p) {
  std::unordered_map<std::int64_t, std::size_t> m;
  m.reserve(p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    m.emplace(p.id[i], i);
  return m;
}

std::size_t lookup(const std::unordered_map<std::int64_t, std::size_t>& m, std::int64_t id) {
  const auto it = m.find(id);
  if (it == m.end())
    throw InputError("contacts", "contact names ball id " + std::to_string(id) +
                                     " that is not in the particle set");
  return it->second;
}

} // namespace

void check_measurement_radius(double radius, const std::string& field) {
  if (!(radius > 0.0) || !std::isfinite(radius))
    throw InputError(field,
                     fmt::format("measurement sphere radius must be positive, got {:g} m", radius));
  if (!std::isnormal(sphere_volume(radius)))
    throw InputError(field, fmt::format("measurement sphere radius {:g} m is too small: its volume "
                                        "is not a representable number",
                                        radius));
}

PorosityMeasurement measure_porosity(const ParticleSet& particles, const MeasurementSphere& s) {
  check_measurement_radius(s.radius, "sphere");
  PorosityMeasurement m;
  m.sphere = s;
  std::vector<std::vector<Pebble>> clumps(particles.clumps.size());
  for (std::size_t i = 0; i < particles.size(); ++i) {
    const double r = particles.radius[i];
    const double d = math::norm(particles.position[i] - s.centre);
    const double v = lens_volume(s.radius, r, d);
    if (v <= 0.0) continue;
    ++m.balls_touching;
    if (d + r <= s.radius) ++m.balls_inside;
    if (is_pebble(particles, i))
      clumps.at(static_cast<std::size_t>(particles.clump[i])).push_back({particles.position[i], r});
    else
      m.solid_volume += v;
  }
  // A clump's pebbles overlap each other by design: their union, not the sum of their lenses.
  for (const std::vector<Pebble>& pebbles : clumps) {
    if (pebbles.empty()) continue;
    ++m.clumps_touching;
    m.solid_volume += pebble_union_in_sphere(pebbles, s.centre, s.radius);
  }
  m.porosity = 1.0 - m.solid_volume / sphere_volume(s.radius);
  return m;
}

std::vector<MeasurementSphere> random_measurement_spheres(int count, double radius,
                                                          const math::Vec3& min,
                                                          const math::Vec3& max,
                                                          std::uint64_t seed) {
  if (count < 0 || count > max_measurement_spheres)
    throw InputError("measure.random_count",
                     fmt::format("must lie in [0, {}], got {}", max_measurement_spheres, count));
  check_measurement_radius(radius, "measure.radius");
  for (int a = 0; a < 3; ++a)
    if (max[a] - min[a] < 2.0 * radius)
      throw InputError("measure.radius",
                       fmt::format("a measurement sphere of radius {:g} m does not fit in the "
                                   "measured region ({:g} m along {})",
                                   radius, max[a] - min[a], "xyz"[a]));
  UniformStream uniform(seed);
  std::vector<MeasurementSphere> out;
  for (int k = 0; k < count; ++k) {
    MeasurementSphere s;
    s.radius = radius;
    for (int a = 0; a < 3; ++a)
      s.centre[a] = min[a] + radius + (max[a] - min[a] - 2.0 * radius) * uniform.next();
    out.push_back(s);
  }
  return out;
}

double bed_height(const ParticleSet& particles, double floor_z) {
  double top = floor_z;
  for (std::size_t i = 0; i < particles.size(); ++i)
    top = std::max(top, particles.position[i].z + particles.radius[i]);
  return top - floor_z;
}

ContactStatistics contact_statistics(const ParticleSet& particles,
                                     const std::vector<ContactRecord>& contacts, double min_radius,
                                     bool include_walls) {
  const auto index = index_by_id(particles);
  const auto visible = [&](std::size_t i) { return particles.radius[i] >= min_radius; };
  ContactStatistics st;
  for (std::size_t i = 0; i < particles.size(); ++i)
    if (visible(i)) ++st.balls;
  double sum = 0.0, sum2 = 0.0;
  long counted = 0;
  for (const ContactRecord& c : contacts) {
    if (!visible(lookup(index, c.id_a))) continue;
    const bool wall = c.id_b < 0;
    if (wall) {
      ++st.wall_contacts;
      if (!include_walls) continue;
    } else {
      if (!visible(lookup(index, c.id_b))) continue;
      ++st.ball_contacts;
    }
    const double fn = std::abs(math::dot(c.force, c.normal));
    sum += fn;
    sum2 += fn * fn;
    st.max_normal_force = std::max(st.max_normal_force, fn);
    ++counted;
  }
  if (st.balls > 0) st.coordination_number = 2.0 * static_cast<double>(st.ball_contacts) / st.balls;
  if (counted > 0) {
    st.mean_normal_force = sum / counted;
    st.std_normal_force =
        std::sqrt(std::max(0.0, sum2 / counted - st.mean_normal_force * st.mean_normal_force));
  }
  return st;
}

math::Mat3 stress_in_sphere(const ParticleSet& particles,
                            const std::vector<ContactRecord>& contacts, const MeasurementSphere& s,
                            const std::vector<double>& clump_volumes) {
  if (clump_volumes.size() != particles.clumps.size())
    throw InputError("clump_volumes", fmt::format("{} volumes for {} clumps", clump_volumes.size(),
                                                  particles.clumps.size()));
  const double porosity = measure_porosity(particles, s).porosity;
  const auto index = index_by_id(particles);
  // The body centre of ball i: its own, or its clump's centre of mass.
  const auto centre_of = [&](std::size_t i) -> const math::Vec3& {
    return is_pebble(particles, i) ? particles.clumps[particles.clump[i]].position
                                   : particles.position[i];
  };
  std::vector<char> inside(particles.size(), 0);
  double ball_volume = 0.0;
  for (std::size_t i = 0; i < particles.size(); ++i)
    if (math::norm(centre_of(i) - s.centre) <= s.radius) {
      inside[i] = 1;
      if (!is_pebble(particles, i)) ball_volume += sphere_volume(particles.radius[i]);
    }
  for (std::size_t k = 0; k < particles.clumps.size(); ++k)
    if (math::norm(particles.clumps[k].position - s.centre) <= s.radius)
      ball_volume += clump_volumes[k];
  math::Mat3 sum;
  const auto add = [&](std::size_t b, const math::Vec3& point, const math::Vec3& force) {
    if (!inside[b]) return;
    const math::Vec3 arm = point - centre_of(b);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        sum.a[i][j] += arm[i] * force[j];
  };
  for (const ContactRecord& c : contacts) {
    add(lookup(index, c.id_a), c.point, c.force); // ContactRecord::force acts on ball a
    if (c.id_b >= 0) add(lookup(index, c.id_b), c.point, -c.force);
  }
  math::Mat3 stress;
  if (ball_volume <= 0.0) return stress;
  const double scale = (1.0 - porosity) / ball_volume;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      stress.a[i][j] = scale * sum.a[i][j];
  return stress;
}

} // namespace mixdem::dem

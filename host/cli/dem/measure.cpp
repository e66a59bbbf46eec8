// `mixdem measure`: porosity of any particle configuration (ours or a peer code's CSV) in
// measurement spheres, exactly as PFC's `measure` computes it (seed 5.3.1, Table 5-10). Balls of
// one clump (the CSV's clump column, as `pack` writes it for clump beds) count by their union
// inside the sphere, not their summed lenses (host/dem/pebble_union.hpp).
#include "host/cli/commands_list.hpp"
#include "host/cli/output.hpp"
#include "host/dem/measurement.hpp"
#include "host/dem/particle_csv.hpp"
#include "math/error.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <memory>

namespace mixdem::cli {

namespace {

struct MeasureOptions {
  std::string particles;
  std::vector<std::string> spheres;
  int random_count = 0;
  double random_radius = 0.0;
  std::uint64_t seed = 1;
};

dem::MeasurementSphere parse_sphere(const std::string& text) {
  double v[4];
  std::size_t start = 0;
  for (int i = 0; i < 4; ++i) {
    const std::size_t comma = text.find(',', start);
    if ((i < 3) == (comma == std::string::npos))
      throw InputError("--sphere", "'" + text + "' is not x,y,z,r (four numbers in metres)");
    const std::string cell =
        text.substr(start, comma == std::string::npos ? text.npos : comma - start);
    char* end = nullptr;
    v[i] = std::strtod(cell.c_str(), &end);
    if (cell.empty() || end != cell.c_str() + cell.size() || !std::isfinite(v[i]))
      throw InputError("--sphere", "'" + text + "': '" + cell + "' is not a finite number");
    start = comma + 1;
  }
  dem::check_measurement_radius(v[3], "--sphere");
  return {{v[0], v[1], v[2]}, v[3]};
}

// Random spheres inside the particles' bounding box (balls' extents), as the seed's five points.
std::vector<dem::MeasurementSphere> random_spheres(const dem::ParticleSet& p,
                                                   const MeasureOptions& o) {
  math::Vec3 lo{INFINITY, INFINITY, INFINITY}, hi{-INFINITY, -INFINITY, -INFINITY};
  for (std::size_t i = 0; i < p.size(); ++i)
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], p.position[i][a] - p.radius[i]);
      hi[a] = std::max(hi[a], p.position[i][a] + p.radius[i]);
    }
  return dem::random_measurement_spheres(o.random_count, o.random_radius, lo, hi, o.seed);
}

} // namespace

Command register_measure(Subcommand app) {
  Subcommand sub = app.add_subcommand(
      "measure", "Porosity of a particle file in measurement spheres (exact ball-sphere "
                 "intersection volumes, as PFC's measure).\nExample: mixdem measure --particles "
                 "bed.csv --sphere 0.15,0.15,0.1,0.05 --json");
  auto opts = std::make_shared<MeasureOptions>();
  sub.add_option("--particles", opts->particles,
                 "Particle CSV: x,y,z,d in metres, optionally a clump column (clump id, -1 free)")
      .required();
  sub.add_option("--sphere", opts->spheres, "Measurement sphere x,y,z,r in metres (repeatable)");
  sub.add_option("--random", opts->random_count,
                 "Also measure N spheres at random positions inside the particles' extent");
  sub.add_option("--radius", opts->random_radius, "Radius of the random spheres, m");
  sub.add_option("--seed", opts->seed, "Seed for the random positions");
  return {sub, [opts](const CliContext& ctx) {
            std::vector<dem::MeasurementSphere> spheres;
            for (const std::string& s : opts->spheres)
              spheres.push_back(parse_sphere(s));
            if (spheres.empty() && opts->random_count == 0)
              throw InputError("--sphere", "give at least one --sphere or --random N --radius R");
            if (opts->random_count < 0 || opts->random_count > dem::max_measurement_spheres)
              throw InputError("--random",
                               fmt::format("must lie in [0, {}], got {}",
                                           dem::max_measurement_spheres, opts->random_count));
            if (opts->random_count > 0)
              dem::check_measurement_radius(opts->random_radius, "--radius");
            const dem::ParticleSet p = dem::read_particle_csv(opts->particles);
            if (opts->random_count > 0)
              for (const auto& s : random_spheres(p, *opts))
                spheres.push_back(s);
            nlohmann::json j;
            j["particles"] = opts->particles;
            j["balls"] = p.size();
            j["clumps"] = p.clumps.size();
            j["porosity"] = nlohmann::json::array();
            j["spheres"] = nlohmann::json::array();
            std::string text = fmt::format(
                "{}: {} balls{}\n{:>4} {:>30} {:>10} {:>10} {:>9} {:>9} {:>9}\n", opts->particles,
                p.size(),
                p.clumps.empty()
                    ? ""
                    : fmt::format(" ({} clumps, counted by their pebbles' union)", p.clumps.size()),
                "#", "centre (m)", "radius (m)", "porosity", "touching", "inside", "clumps");
            double sum = 0.0;
            for (std::size_t k = 0; k < spheres.size(); ++k) {
              const auto m = dem::measure_porosity(p, spheres[k]);
              const math::Vec3& c = m.sphere.centre;
              // More solid than room: only balls overlapping far beyond contact give that.
              if (m.porosity < 0)
                throw InputError(opts->particles,
                                 fmt::format("the balls inside sphere {} ({:.6g}, {:.6g}, {:.6g}; "
                                             "r {:.6g} m) hold {:.4g} times its volume (porosity "
                                             "{:.4g}, outside [0, 1)): the file has coincident or "
                                             "heavily overlapping balls",
                                             k + 1, c.x, c.y, c.z, m.sphere.radius,
                                             1.0 - m.porosity, m.porosity));
              j["porosity"].push_back(m.porosity);
              j["spheres"].push_back({{"centre", {c.x, c.y, c.z}},
                                      {"radius", m.sphere.radius},
                                      {"porosity", m.porosity},
                                      {"solid_volume_m3", m.solid_volume},
                                      {"balls_touching", m.balls_touching},
                                      {"balls_inside", m.balls_inside},
                                      {"clumps_touching", m.clumps_touching}});
              text +=
                  fmt::format("{:>4} {:>30} {:>10.6g} {:>10.4f} {:>9} {:>9} {:>9}\n", k + 1,
                              fmt::format("{:.6g}, {:.6g}, {:.6g}", c.x, c.y, c.z), m.sphere.radius,
                              m.porosity, m.balls_touching, m.balls_inside, m.clumps_touching);
              sum += m.porosity;
            }
            j["mean_porosity"] = sum / static_cast<double>(spheres.size());
            text +=
                fmt::format("mean porosity {:.4f}\n", sum / static_cast<double>(spheres.size()));
            print_result(ctx.json, j, text);
            return 0;
          }};
}

} // namespace mixdem::cli

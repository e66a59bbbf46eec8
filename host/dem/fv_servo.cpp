// [fv.servo]: a top wall servo-controlled to a stated vertical stress, then removed.
#include "host/dem/bed_surface.hpp"
#include "host/dem/clump_deck.hpp"
#include "host/dem/fv_pass_files.hpp"
#include "host/dem/particle_csv.hpp"

#include <algorithm>
#include <cmath>
#include <iostream>

namespace mixdem::dem {

PassResult run_servo_pass(const FvDeck& d, const std::string& input_csv,
                          const std::filesystem::path& dir, bool progress) {
  const ServoSpec& s = *d.servo;
  const nlohmann::json settings = {{"stress_pa", s.stress},
                                   {"max_step_m", s.max_step},
                                   {"tolerance", s.tolerance},
                                   {"max_cycles", s.max_cycles}};
  if (auto done = finished_pass(dir, "fv.servo", settings)) return *done;
  if (progress) std::cerr << "fv-dem: servo-controlled lid to " << s.stress * 1e-3 << " kPa\n";
  const ParticleSet bed = read_particle_csv(input_csv, d.pack.ball_material);
  double smallest = bed.radius.front();
  for (double r : bed.radius)
    smallest = std::min(smallest, r);
  Simulation sim(with_lid(d.pack.model, bed_height(bed, 0.0) + smallest), bed);
  const std::size_t lid = sim.model().walls.size() - 1;
  const double area = d.pack.box.size.x * d.pack.box.size.y;

  const bool held = servo_lid(sim, d, {s.stress, s.max_step, s.tolerance, s.max_cycles});
  const double stress = lid_stress(sim, d);
  const double top = sim.walls()[lid].point.z;
  const double solid = solid_volume(d.pack.model, bed);
  const double ratio = sim.unbalanced_ratio(d.pack.limits.measure);
  return write_pass(
      dir, d, sim, settings,
      {{"pass", "servo"},
       {"target_stress_pa", s.stress},
       {"lid_stress_pa", stress},
       {"lid_height_m", top},
       {"porosity_under_lid", 1.0 - solid / (area * top)},
       {"stop_reason", held ? "equilibrium" : "cycle_limit"},
       {"unbalanced_ratio", std::isfinite(ratio) ? nlohmann::json(ratio) : nlohmann::json()}});
}

} // namespace mixdem::dem

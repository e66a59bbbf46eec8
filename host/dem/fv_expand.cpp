// [fv.expand]: PFC's radius expansion of the basic model to a target porosity.
#include "host/dem/clump_deck.hpp"
#include "host/dem/fv_pass_files.hpp"
#include "host/dem/particle_csv.hpp"

#include <fmt/format.h>

#include <cmath>
#include <iostream>

namespace mixdem::dem {

namespace {

double expected_solid(const FvStageSpec& s) {
  double v = 0.0;
  for (const SizeFraction& f : s.fractions)
    v += static_cast<double>(ball_count(f)) * mean_ball_volume(f.min_radius, f.max_radius);
  return v;
}

} // namespace

double expansion_radius_ratio(const ExpandSpec& e) {
  return std::cbrt(e.start_fraction / (1.0 - e.porosity));
}

double expansion_lid_height(const FvDeck& d) {
  const math::Vec3 box = d.pack.box.size;
  return expected_solid(d.stages.front()) / (box.x * box.y * (1.0 - d.expand->porosity));
}

ParticleSet expansion_start(const FvDeck& d, std::uint64_t seed) {
  const double c = expansion_radius_ratio(*d.expand);
  std::vector<SizeFraction> small = d.stages.front().fractions;
  for (SizeFraction& f : small) { // the same balls, radii scaled (stratified radii scale with them)
    f.count = ball_count(f);
    f.solid_volume.reset();
    f.min_radius *= c;
    f.max_radius *= c;
  }
  GenerationOptions g = d.pack.particles.generation;
  g.seed = seed;
  g.solid_fraction.reset(); // the region is the closed box below the lid
  const math::Vec3 box = d.pack.box.size;
  GeneratedBalls b =
      generate_balls(small, {{0.0, 0.0, 0.0}, {box.x, box.y, expansion_lid_height(d)}}, g);
  for (int& m : b.particles.material)
    m = d.pack.ball_material;
  return b.particles;
}

PassResult run_expand_pass(const FvDeck& d, const std::string& input_csv,
                           const std::filesystem::path& dir, bool progress) {
  const ExpandSpec& e = *d.expand;
  const nlohmann::json settings = {{"porosity", e.porosity}, {"start_fraction", e.start_fraction},
                                   {"steps", e.steps},       {"cycles_per_step", e.cycles_per_step},
                                   {"friction", e.friction}, {"max_cycles", e.max_cycles}};
  if (auto done = finished_pass(dir, "fv.expand", settings)) return *done;
  if (progress) std::cerr << "fv-dem: stage 1, radius expansion to porosity " << e.porosity << "\n";
  const ParticleSet start = read_particle_csv(input_csv, d.pack.ball_material);
  const double c = expansion_radius_ratio(e), lid = expansion_lid_height(d);
  Model m = with_lid(d.pack.model, lid);
  m.gravity = {0.0, 0.0, 0.0};
  m.materials.at(static_cast<std::size_t>(d.pack.ball_material)).friction = e.friction;

  std::optional<Simulation> sim;
  for (long s = 1; s <= e.steps; ++s) {
    // Equal ratios from c to 1; the last step lands on the full radii exactly.
    const double f = s == e.steps
                         ? 1.0
                         : std::pow(c, 1.0 - static_cast<double>(s) / static_cast<double>(e.steps));
    ParticleSet p = sim ? sim->particles() : start;
    for (std::size_t i = 0; i < p.size(); ++i)
      p.radius[i] = start.radius[i] / c * f;
    sim.emplace(m, p); // new radii: new stiffnesses, masses and time step
    sim->cycle(e.cycles_per_step);
  }
  RunLimits l = d.pack.limits;
  l.max_cycles = e.max_cycles;
  l.max_wall_seconds.reset();
  const RunReport r = sim->run(l);
  const double closed_stress = lid_stress(*sim, d);
  const long contacts = static_cast<long>(sim->contact_count());
  // Released quasi-statically: the lid backs off to the release stress before it is removed, so
  // the overlaps of a box filled beyond the balls' random close packing do not throw them out.
  const long before_release = sim->cycle_count();
  const bool released = servo_lid(*sim, d, {e.release_stress, e.release_step, 0.05, e.max_cycles});
  // Each step is a new Simulation, counting from 0: the last one ran its step and what followed.
  const long cycles = (e.steps - 1) * e.cycles_per_step + sim->cycle_count();

  const math::Vec3 box = d.pack.box.size;
  const double solid = solid_volume(d.pack.model, sim->particles());
  const double ratio = sim->unbalanced_ratio(d.pack.limits.measure);
  return write_pass(
      dir, d, *sim, settings,
      {{"pass", "expand"},
       {"target_porosity", e.porosity},
       {"start_radius_ratio", c},
       {"lid_height_m", lid},
       {"porosity_closed_box", 1.0 - solid / (box.x * box.y * lid)},
       {"closed_box_stress_pa", closed_stress},
       {"closed_box_contacts", contacts},
       {"settle_cycles", r.cycles},
       {"release_cycles", sim->cycle_count() - before_release},
       {"released", released},
       {"lid_height_released_m", sim->walls().back().point.z},
       {"lid_stress_pa", lid_stress(*sim, d)},
       {"cycles", cycles},
       {"stop_reason", r.reason == StopReason::Equilibrium ? "equilibrium" : "cycle_limit"},
       {"unbalanced_ratio", std::isfinite(ratio) ? nlohmann::json(ratio) : nlohmann::json()}});
}

} // namespace mixdem::dem

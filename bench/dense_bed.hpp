#pragma once
// A settled bed without a gravity settle: the random sequential addition packing grown in place
// (Lubachevsky-Stillinger style, by DEM relaxation rather than event-driven) until it jams.
// Gravity off, frictionless, a lid on the box, inertia from the contacts (density scaling, so
// every relaxation needs tens of cycles whatever the stiffness): the radii grow by `growth`
// each round and `relax_cycles` cycles push the new overlaps apart, until the balls hold
// `contacts_per_ball` contacts on average. In a graded bed (size ratio 16) most fines rattle in
// the skeleton's pores, so the mean stays near 3 at jamming; growing on to 3.6 overloaded the
// skeleton until fines were pushed through the floor (a ball left the domain). The benchmark's
// gravity relaxation then seats the rattlers. A gravity settle of the same bed at E 30 GPa needs
// physical time of ~0.1 s at steps of ~1e-7 s (docs/decisions.md, "Contact laws at their own
// speed").
#include "host/dem/simulation.hpp"

#include <cstdio>

namespace mixdem::dem {

struct GrowthPlan {
  double growth = 1.03;           // radius factor per round while the balls barely touch
  double jamming_growth = 1.003;  // and from half a contact per ball on
  long relax_cycles = 100;        // cycles per round
  double contacts_per_ball = 3.0; // target (2 x contacts / balls, walls included)
  int max_rounds = 80;
};

// Ball-ball and ball-wall contacts per ball, as the benchmarks report it.
inline double contacts_per_ball(const Simulation& sim) {
  return 2.0 * static_cast<double>(sim.contact_count()) /
         static_cast<double>(sim.particles().size());
}

// `box`: the model the bed will run in (materials, walls, domain); `lid_height`: where the top
// wall goes while growing (the top of the start packing's box). Returns the jammed balls, at rest.
inline ParticleSet grow_until_jammed(const Model& box, ParticleSet balls, double lid_height,
                                     const GrowthPlan& plan) {
  Model m = box;
  m.gravity = {0.0, 0.0, 0.0};
  for (Material& mat : m.materials)
    mat.friction = 0.0;
  m.density_scaling = true;
  m.contact_stiffness_scaling = true;
  m.time_step_safety = 0.5; // docs/decisions.md: 0.5 x the largest ball's step under this scaling
  m.time_step.reset();
  Wall lid;
  lid.point = {0.0, 0.0, lid_height};
  lid.normal = {0.0, 0.0, -1.0};
  lid.material = m.walls.front().material;
  m.walls.push_back(lid);
  double z = 0.0, scale = 1.0;
  for (int round = 1; round <= plan.max_rounds && z < plan.contacts_per_ball; ++round) {
    const double g = z < 0.5 ? plan.growth : plan.jamming_growth;
    scale *= g;
    for (double& r : balls.radius)
      r *= g;
    Simulation sim(m, balls);
    sim.cycle(plan.relax_cycles);
    balls = sim.particles();
    z = contacts_per_ball(sim);
    std::fprintf(stderr, "growth round %d: radii x%.4f, %.2f contacts per ball\n", round, scale, z);
  }
  for (std::size_t i = 0; i < balls.size(); ++i)
    balls.velocity[i] = balls.angular_velocity[i] = math::Vec3{};
  return balls;
}

} // namespace mixdem::dem

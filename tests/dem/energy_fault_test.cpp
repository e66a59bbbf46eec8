// Blow-up detection by energy (host/dem/energy_audit.hpp): a step above the stability limit is
// stopped by the energy audit, naming the ball and cycle, before anything overflows; the same
// system at a stable step runs on.
#include "host/dem/simulation.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

namespace mixdem::dem {
namespace {

// Face-centred cubic block of 4^3 cells (256 balls) in a periodic box, neighbours overlapping by
// 1e-6 of a radius, with tiny random velocities and spins. Friction is set so high that no
// contact slides: the rotational modes are then linear springs. The automatic critical step
// (host/dem/contact_stiffness.cpp) is that of one ball on one contact; in FCC each ball has 12
// contacts, and the uniform-spin mode has omega^2 = 40 k_s / m, so at safety 1 omega dt = 4.0 > 2,
// where central differences grow the mode by ~14x per step.
Simulation fcc_block(double safety) {
  const double r = 0.005, a = 2.0 * std::sqrt(2.0) * r, length = 4.0 * a;
  Model m;
  m.law = ContactLaw::Linear;
  Material rock;
  rock.friction = 1e6;
  m.materials = {rock};
  m.gravity = {0.0, 0.0, 0.0};
  m.domain_min = {0.0, 0.0, 0.0};
  m.domain_max = {length, length, length};
  m.periodic[0] = m.periodic[1] = m.periodic[2] = true;
  m.time_step_safety = safety;
  const math::Vec3 basis[4] = {{0, 0, 0}, {0.5, 0.5, 0}, {0.5, 0, 0.5}, {0, 0.5, 0.5}};
  std::mt19937_64 gen(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  ParticleSet p;
  for (int z = 0; z < 4; ++z)
    for (int y = 0; y < 4; ++y)
      for (int x = 0; x < 4; ++x)
        for (const math::Vec3& b : basis) {
          const math::Vec3 cell{x + 0.25, y + 0.25, z + 0.25};
          p.add(static_cast<std::int64_t>(p.size()) + 1, a * (cell + b), r * (1.0 + 1e-6));
          p.velocity.back() = {1e-9 * u(gen), 1e-9 * u(gen), 1e-9 * u(gen)};
          p.angular_velocity.back() = {1e-6 * u(gen), 1e-6 * u(gen), 1e-6 * u(gen)};
        }
  return Simulation(m, p);
}

TEST(EnergyAudit, UnstableStepStopsWithBallAndCycle) {
  Simulation sim = fcc_block(1.0);
  RunLimits limits;
  limits.max_cycles = 400;
  limits.check_interval = 5;
  try {
    sim.run(limits);
    FAIL() << "the blow-up went unnoticed";
  } catch (const SimulationFault& f) {
    const std::string what = f.what();
    EXPECT_NE(what.find("kinetic energy jumped"), std::string::npos) << what;
    EXPECT_NE(
        what.find("ball " + std::to_string(f.particle_id) + " at cycle " + std::to_string(f.cycle)),
        std::string::npos)
        << what;
    EXPECT_GE(f.particle_id, 1);
    EXPECT_LE(f.particle_id, 256);
    // Caught at a check (every 5 cycles) and while the state is still finite.
    EXPECT_EQ(f.cycle % 5, 0);
    EXPECT_GE(f.cycle, 10);
    EXPECT_TRUE(std::isfinite(sim.kinetic_energy()));
  }
}

// The control: at safety 0.2 the same block stays bounded (its energy is conserved), so the audit
// must not fire in 400 cycles.
TEST(EnergyAudit, StableStepRunsOn) {
  Simulation sim = fcc_block(0.2);
  RunLimits limits;
  limits.max_cycles = 400;
  limits.check_interval = 5;
  const double before = sim.kinetic_energy();
  EXPECT_NO_THROW(sim.run(limits));
  EXPECT_LT(sim.kinetic_energy(), 1e3 * before);
}

} // namespace
} // namespace mixdem::dem

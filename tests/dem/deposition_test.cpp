// The deposition stage's scaled weight (kokkos_kernels/integrate.hpp): under density scaling a
// small ball's inertia is scaled up while gravity keeps its true mass, so it falls at g / scale;
// with gravity on the inertial mass every ball falls at g, as balls of scaled density would.
#include "host/dem/simulation.hpp"
#include "math/error.hpp"
#include "tests/mixdesign/input_error_message.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace mixdem::dem {
namespace {

// A 19 mm and a 1.18 mm ball far apart in free space under gravity, density scaling on: the
// small ball's inertia is (19 / 1.18)^2 = 259 times its mass (Rayleigh step proportional to r).
Simulation two_free_balls(double local_damping) {
  Model m;
  Material rock;
  rock.name = "aggregate";
  m.materials = {rock};
  m.density_scaling = true;
  m.local_damping = local_damping;
  m.domain_min = {-1.0, -1.0, -1.0};
  m.domain_max = {1.0, 1.0, 1.0};
  ParticleSet p;
  p.add(1, {-0.5, 0.0, 0.0}, 19e-3);
  p.add(2, {0.5, 0.0, 0.0}, 1.18e-3);
  return Simulation(m, p);
}

// Speed reached after n steps from rest: central differences add g dt each step, times 1 - alpha
// under local damping once the velocity points along the force (not in the first step from rest,
// where sign(v) = 0).
TEST(Deposition, ScaledWeightLetsEveryBallFallAtTheSameRate) {
  const long n = 200;
  for (const double alpha : {0.0, 0.7}) {
    Simulation sim = two_free_balls(alpha);
    const double dt = sim.time_step();
    const double scale = (19e-3 / 1.18e-3) * (19e-3 / 1.18e-3);
    sim.cycle(n);
    ParticleSet p = sim.particles();
    const double from_rest = (1.0 + (1.0 - alpha) * static_cast<double>(n - 1)) * 9.81 * dt;
    const double free_fall = (1.0 - alpha) * 9.81 * dt * static_cast<double>(n);
    // True weights: the large ball at g, the small one at g / 259 (rounding only, 1e-9).
    EXPECT_NEAR(-p.velocity[0].z, from_rest, 1e-9 * from_rest);
    EXPECT_NEAR(-p.velocity[1].z, from_rest / scale, 1e-6 * from_rest / scale);
    sim.set_weight_scaling(1.0);
    EXPECT_DOUBLE_EQ(sim.weight_scaling(), 1.0);
    sim.cycle(n);
    p = sim.particles();
    // Scaled weights: both gain the same speed in the next n steps.
    EXPECT_NEAR(-p.velocity[0].z, from_rest + free_fall, 1e-9 * free_fall);
    EXPECT_NEAR(-p.velocity[1].z, from_rest / scale + free_fall, 1e-9 * free_fall);
    // The unbalanced ratio has no contact force to compare with either way.
    EXPECT_TRUE(std::isinf(sim.unbalanced_ratio(UnbalancedMeasure::Max)));
  }
}

TEST(Deposition, LocalDampingOfAStageAndItsLimits) {
  Simulation sim = two_free_balls(0.7);
  sim.set_local_damping(0.0);
  EXPECT_DOUBLE_EQ(sim.local_damping(), 0.0);
  EXPECT_DOUBLE_EQ(sim.model().local_damping, 0.7); // the model (and its checkpoints) keep 0.7
  sim.cycle(100);
  EXPECT_NEAR(-sim.particles().velocity[0].z, 9.81 * 100 * sim.time_step(), 1e-9);
  EXPECT_NE(mixdem::testing::input_error_message([&] {
              sim.set_local_damping(1.0);
            }).find("local_damping: must lie in [0, 1), got 1"),
            std::string::npos);
}

TEST(Deposition, ScaledWeightNeedsDensityScaling) {
  Model m;
  Material rock;
  rock.name = "aggregate";
  m.materials = {rock};
  m.domain_min = {-1.0, -1.0, -1.0};
  m.domain_max = {1.0, 1.0, 1.0};
  ParticleSet p;
  p.add(1, {0.0, 0.0, 0.0}, 5e-3);
  Simulation sim(m, p);
  EXPECT_NE(mixdem::testing::input_error_message([&] {
              sim.set_weight_scaling(0.5);
            }).find("weight_scaling: needs density scaling"),
            std::string::npos);
  EXPECT_NE(mixdem::testing::input_error_message([&] {
              sim.set_weight_scaling(1.5);
            }).find("weight_scaling: must lie in [0, 1], got 1.5"),
            std::string::npos);
  sim.set_weight_scaling(0.0); // always allowed
}

} // namespace
} // namespace mixdem::dem

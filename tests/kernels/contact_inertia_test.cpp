// Density scaling from the contacts (kokkos_kernels/integrate.hpp, contact_scaled): the inertia a
// ball moves with for each state of its contacts, and that the law of motion uses it.
#include "kokkos_kernels/integrate.hpp"

#include <gtest/gtest.h>

namespace mixdem::dem {
namespace {

MotionParams contact_mode(double dt) {
  MotionParams p;
  p.contact_inertia = 1;
  p.dt = dt;
  return p;
}

TEST(ContactInertia, OffKeepsTheRayleighScaledInertia) {
  MotionParams p = contact_mode(1e-5);
  p.contact_inertia = 0;
  EXPECT_EQ(contact_scaled(2.0, 0.5, 1e9, p), 2.0);
  EXPECT_EQ(contact_scaled(2.0, 0.5, 0.0, p), 2.0);
}

TEST(ContactInertia, AFreeBallMovesWithItsTrueMass) {
  EXPECT_EQ(contact_scaled(2.0, 0.5, 0.0, contact_mode(1e-5)), 0.5);
}

TEST(ContactInertia, InContactTheStiffnessSetsTheInertiaWithinItsBounds) {
  const MotionParams p = contact_mode(1e-5);
  const double rayleigh = 2.0, true_mass = 0.5;
  // kContactInertiaFactor dt^2 sum k, between the floor (a share of the true mass) and the
  // Rayleigh-scaled value.
  const double k_mid = 0.5 * rayleigh / (kContactInertiaFactor * p.dt * p.dt);
  EXPECT_DOUBLE_EQ(contact_scaled(rayleigh, true_mass, k_mid, p), 0.5 * rayleigh);
  EXPECT_EQ(contact_scaled(rayleigh, true_mass, 1e-3 * k_mid, p), kContactInertiaFloor * true_mass);
  EXPECT_EQ(contact_scaled(rayleigh, true_mass, 1e3 * k_mid, p), rayleigh);
  // Below the true mass, but never below its floor: gravity pulls at most g / floor.
  const double k_light = 0.5 * true_mass / (kContactInertiaFactor * p.dt * p.dt);
  ASSERT_GT(0.5, kContactInertiaFloor);
  EXPECT_DOUBLE_EQ(contact_scaled(rayleigh, true_mass, k_light, p), 0.5 * true_mass);
}

// The ball's own oscillator (its inertia on the sum of its springs) is then stable: a ball on a
// linear spring under the law of motion with that inertia stays bounded and settles with local
// damping, and per cycle it moves farther than with its Rayleigh-scaled inertia, by the ratio of
// the two inertias.
TEST(ContactInertia, ABallOnItsSpringStaysBoundedAndMovesFasterThanRayleighScaled) {
  const double k = 1e9, dt = 1e-5, mass = 1e-3, rayleigh = 1.0, start = 1e-4;
  const auto settle = [&](int mode, double& first_step) {
    MotionParams p = contact_mode(dt);
    p.contact_inertia = mode;
    p.local_damping = 0.7;
    BallMotion s{{0.0, 0.0, start}, {}, {}};
    const BallInertia b{mass, rayleigh, 0.4 * rayleigh * 1e-4, 1e-2, k};
    double largest = 0.0;
    for (int c = 0; c < 4000; ++c) {
      const math::Vec3 f{0.0, 0.0, -k * s.x.z};
      const double before = s.x.z;
      advance_ball(s, f, {}, b, FreeMotion, s.x, p);
      if (c == 0) first_step = std::fabs(s.x.z - before);
      largest = std::fabs(s.x.z) > largest ? std::fabs(s.x.z) : largest;
    }
    EXPECT_LE(largest, start) << "mode " << mode;
    return std::fabs(s.x.z);
  };
  double scaled_step = 0.0, rayleigh_step = 0.0;
  EXPECT_LT(settle(1, scaled_step), 1e-6 * start);
  EXPECT_LT(settle(0, rayleigh_step), 1e-6 * start);
  const double scaled = kContactInertiaFactor * k * dt * dt;
  ASSERT_GT(scaled, kContactInertiaFloor * mass);
  ASSERT_LT(scaled, rayleigh);
  EXPECT_NEAR(scaled_step / rayleigh_step, rayleigh / scaled, 1e-9 * rayleigh / scaled);
}

} // namespace
} // namespace mixdem::dem

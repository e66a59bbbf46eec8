// The single-contact bench behind `mixdem contact`: its drive, decimation, steady-state fit and
// deck checks, against closed forms written here.
#include "host/contact/contact_bench.hpp"
#include "tests/contact/burgers_table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <string>

namespace mixdem::contact {
namespace {

constexpr double kPi = 3.14159265358979323846;

const std::string burgers_contact =
    "[contact]\nradius_a = 0.002\nradius_b = 0.002\n" + testing::kBurgersTable;

BenchSpec spec_of(const std::string& text) {
  return read_bench_deck(io::parse_deck(text, "bench.toml"));
}

std::string message_of(const std::string& text) {
  try {
    spec_of(text);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// (9.1) with the contact's constants: |E*| in N/m and the phase angle.
std::complex<double> modulus(double km, double cm, double kk, double ck, double hz) {
  const double w = 2.0 * kPi * hz;
  const std::complex<double> i(0.0, 1.0);
  return 1.0 / (1.0 / km + 1.0 / (i * w * cm) + 1.0 / (kk + i * w * ck));
}

TEST(ContactBench, BurgersSineMatchesEquations9_5And9_6InBothDirections) {
  for (const char* control : {"normal_displacement", "shear_displacement"}) {
    for (double hz : {0.5, 10.0}) {
      const BenchResult r = run_bench(spec_of(
          burgers_contact + "[load]\ncontrol = \"" + control +
          "\"\nhistory = \"sine\"\namplitude = 1e-6\nfrequency = " + std::to_string(hz) +
          "\nduration = " + std::to_string(std::fmax(4.0 / hz, 1.0)) +
          "\ntime_step = " + std::to_string(1.0 / hz / 4000.0) + "\ninitial_overlap = 1e-5\n"));
      ASSERT_TRUE(r.steady);
      const bool shear = std::string(control) == "shear_displacement";
      const auto e = shear ? modulus(6e5, 1.5e4, 2e5, 6e3, hz) : modulus(1e6, 2e4, 5e5, 1e4, hz);
      EXPECT_NEAR(r.steady->amplitude_ratio / std::abs(e), 1.0, 0.005) << control << hz;
      EXPECT_NEAR(r.steady->phase_angle_deg, std::arg(e) * 180.0 / kPi, 0.2) << control << hz;
      EXPECT_LE(r.time_s.size(), static_cast<std::size_t>(kMaxPoints));
    }
  }
}

// Creep under a force step: u(t) = F [1/K_m + t/C_m + (1 - exp(-K_k t/C_k))/K_k], the load seen
// half a step late by the trapezoidal rule; 1e-4 relative at dt = 1e-5.
TEST(ContactBench, ForceControlCreepsAsTheClosedForm) {
  const BenchResult r = run_bench(spec_of(
      burgers_contact + "[load]\ncontrol = \"normal_force\"\nhistory = \"step\"\namplitude = 2.0\n"
                        "duration = 0.2\ntime_step = 1e-5\ninitial_overlap = 1e-9\n"));
  ASSERT_FALSE(r.force_control_lost_at_s);
  for (std::size_t i = 0; i < r.time_s.size(); i += 500) {
    const double t = r.time_s[i] - 0.5e-5;
    const double u = 2.0 * (1.0 / 1e6 + t / 2e4 + (1.0 - std::exp(-50.0 * t)) / 5e5);
    EXPECT_NEAR(r.normal_displacement_m[i] / u, 1.0, 1e-4) << r.time_s[i];
    EXPECT_NEAR(r.normal_force_n[i], 2.0, 1e-9);
  }
}

// 50000 steps decimate by 5 to 10000 points, the last one at the end of the run.
TEST(ContactBench, DecimatesToAtMostTenThousandPoints) {
  const BenchResult r = run_bench(
      spec_of(burgers_contact + "[load]\ncontrol = \"normal_displacement\"\nhistory = \"ramp\"\n"
                                "amplitude = 1e-6\nduration = 0.5\ntime_step = 1e-5\n"));
  EXPECT_EQ(r.steps, 50000);
  EXPECT_EQ(r.stride, 5);
  ASSERT_EQ(r.time_s.size(), 10000u);
  EXPECT_NEAR(r.time_s.back(), 0.5, 1e-12);
  EXPECT_NEAR(r.normal_displacement_m.back(), 1e-6, 1e-15);
}

// The softening bond pulled open at 1.5e-4 m/s ruptures at U_pmax = 1e-4 m of opening.
TEST(ContactBench, SofteningBondRecordsWhenItBreaks) {
  const BenchResult r = run_bench(spec_of(R"(
[contact]
law = "displacement_softening"
radius_a = 0.002
radius_b = 0.002
normal_stiffness = 1.0e6
shear_stiffness = 5.0e5
tensile_strength = 10.0
shear_strength = 20.0
max_plastic_displacement = 1.0e-4
[load]
control = "normal_displacement"
history = "ramp"
amplitude = -1.5e-4
duration = 1.0
time_step = 1.0e-3
)"));
  ASSERT_TRUE(r.bond_broken_at_s);
  EXPECT_NEAR(*r.bond_broken_at_s, 1e-4 / 1.5e-4, 1.5e-3);
  EXPECT_EQ(r.normal_force_n.back(), 0.0);
}

TEST(ContactBench, BadLoadsNameTheKey) {
  const std::string sine =
      "[load]\ncontrol = \"normal_displacement\"\nhistory = \"sine\"\namplitude = 1e-6\n";
  EXPECT_NE(message_of(burgers_contact + sine + "frequency = 0\nduration = 5\ntime_step = 1e-4\n")
                .find("load.frequency"),
            std::string::npos);
  // Above the viscous bound 2 / (K_m (1/C_m + 1/C_k)) = 0.0133 s (normal), 0.0143 s (shear).
  const std::string slow =
      message_of(burgers_contact + sine + "frequency = 1\nduration = 5\ntime_step = 0.02\n");
  EXPECT_NE(slow.find("load.time_step"), std::string::npos) << slow;
  EXPECT_NE(slow.find("stable step"), std::string::npos) << slow;
  EXPECT_NE(message_of(burgers_contact + sine + "frequency = 1\nduration = 1.5\ntime_step = 1e-4\n")
                .find("load.duration"),
            std::string::npos);
  EXPECT_NE(message_of(burgers_contact + "[load]\ncontrol = \"twist\"\nhistory = \"step\"\n")
                .find("load.control"),
            std::string::npos);
  EXPECT_NE(message_of(burgers_contact + sine + "frequency = 1\nduration = 5\ntime_step = 1e-4\n" +
                       "dwell = 3\n")
                .find("load.dwell"),
            std::string::npos);
  // 1e9 Hz at 1e-4 s steps: 1e-5 steps a period, an aliased record (at least 20 are needed).
  const std::string aliased =
      message_of(burgers_contact + sine + "frequency = 1e9\nduration = 5\ntime_step = 1e-4\n");
  EXPECT_NE(aliased.find("load.time_step"), std::string::npos) << aliased;
  EXPECT_NE(aliased.find("at least 20"), std::string::npos) << aliased;
  // 25 steps a period are accepted, 19.9 are not.
  EXPECT_EQ(
      message_of(burgers_contact + sine + "frequency = 400\nduration = 0.01\ntime_step = 1e-4\n"),
      "");
  EXPECT_NE(
      message_of(burgers_contact + sine + "frequency = 502\nduration = 0.01\ntime_step = 1e-4\n")
          .find("load.time_step"),
      std::string::npos);
  // An initial overlap past the smaller radius (2 mm) puts a centre inside the other ball.
  EXPECT_NE(message_of(burgers_contact + sine +
                       "frequency = 1\nduration = 5\ntime_step = 1e-4\ninitial_overlap = 0.002\n")
                .find("load.initial_overlap"),
            std::string::npos);
  EXPECT_NE(message_of("[contact]\nlaw = \"linear\"\nradius_a = 0.002\nradius_b = 0.002\n" + sine +
                       "frequency = 1\nduration = 5\ntime_step = 1e-4\n")
                .find("contact.young_modulus"),
            std::string::npos);
}

} // namespace
} // namespace mixdem::contact

#include "host/constitutive/lab_test.hpp"
#include "host/constitutive/model_terms.hpp"
#include "host/constitutive/table_10_2.hpp"
#include "math/error.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace mixdem::constitutive;

namespace {

LabTest seed_idt() {
  LabTest t;
  t.strain_rate = 50e-3 / 60 / 0.1; // 50 mm/min over a 100 mm diameter
  t.duration_s = 3;
  t.increments = 3000;
  return t;
}

} // namespace

namespace {
// G-1 for the compression tests, which have no tensile axis: w1 on the loading axis.
ModelParameters g1_compression() {
  ModelParameters p = table_10_2(SeedMixture::g1);
  p.damage.w1_axis = DamageAxis::loading;
  return p;
}
} // namespace

TEST(LabTest, UniaxialElasticTestFollowsTheLadeNelsonSecantClosedForm) {
  // Without flow (eta huge) the uniaxial stress is sigma = E(sigma) eps with the Lade-Nelson
  // modulus (10.13) at sigma: E = M pa ((I1'/pa)^2 + R J2/pa^2)^lambda, I1' = 3 c cot(phi) +
  // sigma (compression +), J2 = sigma^2 / 3, R = 6 (1 + nu) / (1 - 2 nu).
  ModelParameters p = g1_compression();
  p.viscoplastic.eta = 1e300;
  LabTest t;
  t.kind = TestKind::uniaxial;
  t.strain_rate = 1e-3;
  t.duration_s = 1;
  t.increments = 200;
  const TestCurve c = run_lab_test(Model(p), t);
  const double pa = 101325, shift = 1e6 / std::tan(0.5), r = 6 * 1.4 / 0.2;
  for (std::size_t i = 1; i < c.strain.size(); i += 50) {
    const double s = c.stress_pa[i], i1 = 3 * shift + s;
    const double e = 2.2e5 * pa * std::pow(i1 * i1 / (pa * pa) + r * s * s / 3 / (pa * pa), -0.154);
    EXPECT_NEAR(s, e * c.strain[i], 1e-8 * s) << i; // the iteration's tolerance is 1e-10
  }
  EXPECT_NEAR(c.strain.back(), 1e-3, 1e-12);
}

TEST(LabTest, ElasticStressCyclesLeaveNoPermanentStrain) {
  ModelParameters p = g1_compression();
  LabTest t;
  t.kind = TestKind::repeated;
  t.confining_pa = 1e5;
  t.deviator_pa = 7e5; // far below yield (compression strength about 3.4 MPa)
  t.cycles = 20;
  const TestCurve c = run_lab_test(Model(p), t);
  EXPECT_EQ(c.viscoplastic_strain.back(), 0.0);
  EXPECT_NEAR(c.permanent_strain.back(), c.permanent_strain.front(), 1e-12);
}

TEST(LabTest, CreepHardeningFollowsTheClosedFormOfEq1039) {
  // Constant stress above yield, no damage: f is constant, so k' = (f/eta)^m / (x + k) (l = 1)
  // integrates to k = -x + sqrt(x^2 + 2 (f/eta)^m t).
  ModelParameters p = g1_compression();
  p.damage = {0, 0, 1, 0, 0, 1};
  p.viscoplastic = {1e3, 1.0, 1.0, 1.0, 0.2};
  LabTest t;
  t.kind = TestKind::creep;
  t.confining_pa = 0;
  t.deviator_pa = 4e6; // above the compression strength 2c cos(phi)/(1 - sin(phi)) = 3.37 MPa
  t.duration_s = 10;
  t.increments = 20000;
  t.ramp_fraction = 1e-6;
  const Model m(p);
  const TestCurve c = run_lab_test(m, t);
  const ModelConstants& k = m.constants();
  const double tau = k.shift_pa;
  const double f =
      (tau + 4e6 + 2 * tau) * ((tau + 4e6) * tau * 2 + tau * tau) / ((tau + 4e6) * tau * tau) -
      k.k_mn;
  ASSERT_GT(f, 0);
  const double phi = f / 1e3;
  const double k_exact = -1 + std::sqrt(1 + 2 * phi * (10 - 1e-5));
  // Backward Euler in k over 20000 increments; the load ramp is 1e-5 s.
  EXPECT_NEAR(c.viscoplastic_strain.back(), k_exact, 2e-3 * k_exact);
  // The strain is the secant elastic strain of the held stress plus k times the constant unit flow
  // direction (10.24) of uniaxial compression, (alpha - 1/sqrt 3, alpha + 1/(2 sqrt 3), ...).
  const Eigen::Vector3d sigma(-4e6, 0, 0);
  const double e = lade_nelson_modulus<double>(p, k, sigma);
  const Eigen::Vector3d nu = Eigen::Vector3d(0.2 - 1 / std::sqrt(3.0), 0.2 + 0.5 / std::sqrt(3.0),
                                             0.2 + 0.5 / std::sqrt(3.0))
                                 .normalized();
  const double kv = c.viscoplastic_strain.back();
  EXPECT_NEAR(c.axial_strain.back(), -4e6 / e + kv * nu(0), 1e-8 * kv);
  EXPECT_NEAR(c.lateral_strain.back(), p.elastic.poisson * 4e6 / e + kv * nu(1), 1e-8 * kv);
}

TEST(LabTest, SeedIdtFindingsForG1AndG2) {
  const TestCurve g1 = run_lab_test(Model(table_10_2(SeedMixture::g1)), seed_idt());
  const TestCurve g2 = run_lab_test(Model(table_10_2(SeedMixture::g2)), seed_idt());
  // Damage in the loading direction much larger than across it (seed 10.6.2): same exponent for
  // G-1, so w1 / w2 = d12 / d22 = 11.5 once damaged.
  ASSERT_GT(g1.damage_2.back(), 0);
  EXPECT_NEAR(g1.damage_1.back() / g1.damage_2.back(), 11.5, 1e-9);
  // G-1 damages earlier and at a lower strain than G-2, and peaks higher within the test.
  ASSERT_GT(g1.damage_onset_strain, 0);
  EXPECT_TRUE(g2.damage_onset_strain < 0 || g2.damage_onset_strain > g1.damage_onset_strain);
  EXPECT_GT(g1.peak_stress_pa, g2.peak_stress_pa);
  EXPECT_LT(g1.strain_at_peak, g2.strain_at_peak);
}

// "G-1 more brittle, quicker stress drop after the peak" (seed 10.6.2) follows from Table 10-2
// only with w1 on the IDT's horizontal (tensile) axis, the reading table_10_2() and the shipped
// decks take: the IDT reports the horizontal stress, and with w1 on the vertical loading axis of
// (10.27)-(10.31) it carries only w2 (d22 = 0.1) and hardly drops (docs/seed-notes.md: 3 % against
// 45 % with 10^4 increments). G-2 flows too little to damage under either reading.
TEST(LabTest, G1StressDropsAfterThePeakOnlyWithW1OnTheTensileAxis) {
  const auto drop = [](const ModelParameters& p) {
    const TestCurve c = run_lab_test(Model(p), seed_idt());
    return 1.0 - c.stress_pa.back() / c.peak_stress_pa;
  };
  ModelParameters g1 = table_10_2(SeedMixture::g1);
  ASSERT_EQ(g1.damage.w1_axis, DamageAxis::tensile);
  EXPECT_GT(drop(g1), 0.3);
  const ModelParameters tensile = g1;
  g1.damage.w1_axis = DamageAxis::loading;
  EXPECT_LT(drop(g1), 0.1);
  // In the IDT, whose third axis carries no stress, w1 on the tensile axis is the same as the d1x
  // and d2x rows swapped on the loading axis.
  std::swap(g1.damage.d11, g1.damage.d21);
  std::swap(g1.damage.d12, g1.damage.d22);
  std::swap(g1.damage.d13, g1.damage.d23);
  const TestCurve a = run_lab_test(Model(tensile), seed_idt());
  const TestCurve b = run_lab_test(Model(g1), seed_idt());
  ASSERT_EQ(a.stress_pa.size(), b.stress_pa.size());
  for (std::size_t i = 0; i < a.stress_pa.size(); i += 100)
    EXPECT_NEAR(a.stress_pa[i], b.stress_pa[i], 1e-9 * a.peak_stress_pa) << i;
  const ModelParameters g2 = table_10_2(SeedMixture::g2);
  EXPECT_LT(drop(g2), 1e-3);
}

TEST(LabTest, TensileDamageAxisIsRefusedOutsideTheIdt) {
  LabTest t;
  t.kind = TestKind::uniaxial;
  t.strain_rate = 1e-3;
  t.duration_s = 1;
  try {
    run_lab_test(Model(table_10_2(SeedMixture::g1)), t);
    FAIL();
  } catch (const mixdem::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("damage.w1_axis"), std::string::npos) << e.what();
  }
}

TEST(LabTest, RepeatedLoadingAccumulatesPermanentStrainAndIsDeterministic) {
  ModelParameters p = g1_compression();
  LabTest t;
  t.kind = TestKind::repeated;
  t.confining_pa = 1e5;
  t.deviator_pa = 3.6e6; // above yield in every pulse
  t.cycles = 50;
  const TestCurve a = run_lab_test(Model(p), t);
  const TestCurve b = run_lab_test(Model(p), t);
  ASSERT_EQ(a.permanent_strain.size(), 50u);
  EXPECT_GT(a.permanent_strain.back(), a.permanent_strain.front());
  for (std::size_t i = 1; i < a.permanent_strain.size(); ++i)
    EXPECT_GE(a.permanent_strain[i], a.permanent_strain[i - 1]);
  EXPECT_EQ(a.permanent_strain, b.permanent_strain); // bit-identical
  EXPECT_EQ(a.stress_pa, b.stress_pa);
}

TEST(LabTest, DamageReachingOneIsAnInputError) {
  ModelParameters p = table_10_2(SeedMixture::g1);
  p.damage.w1_axis = DamageAxis::loading; // the vertical axis keeps a solution up to w1 = 1
  p.damage.d12 = 5;                       // w1 = 5 k^0.3 reaches 1 at k = 0.0047, within the 3 s
  LabTest t = seed_idt();
  t.stop_fraction = 0; // run on past the peak
  try {
    run_lab_test(Model(p), t);
    FAIL();
  } catch (const mixdem::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("drive w to 1"), std::string::npos) << e.what();
  } catch (const std::exception& e) {
    FAIL() << e.what();
  }
}

// With w1 on the tensile axis a fast damage (d12 = 5) makes the centre point snap back at the peak:
// past it the horizontal stress would need the ram to reverse. A stated stop with the curve kept.
TEST(LabTest, SnapBackAtThePeakIsAStatedStop) {
  ModelParameters p = table_10_2(SeedMixture::g1);
  p.damage.d12 = 5;
  LabTest t = seed_idt();
  t.stop_fraction = 0;
  const TestCurve c = run_lab_test(Model(p), t);
  EXPECT_NE(c.stop_reason.find("specimen fails"), std::string::npos) << c.stop_reason;
  EXPECT_LT(c.time_s.back(), 0.5 * t.duration_s);
  EXPECT_GT(c.damage_1.back(), 0.1);
  EXPECT_GE(c.stress_pa.back(), 0.99 * c.peak_stress_pa);
}

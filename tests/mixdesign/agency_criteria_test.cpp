#include "appendix_c.hpp"
#include "mixdesign/agency_criteria.hpp"
#include "mixdesign/power_line.hpp"

#include <gtest/gtest.h>

using namespace mixdem::mix;
using mixdem::mix::test::input_error;

TEST(AgencyCriteria, AppendixBlendsMeetTheControlPoints) {
  // Appendix C step 1: the trial blend "should satisfy the existing Superpave control points";
  // Figure C-1 shows both blends inside them.
  for (const Gradation& g : {test::trial_blend(), test::final_blend()}) {
    const GradationCheck c = check_control_points(g, 12.5);
    EXPECT_TRUE(c.pass);
    EXPECT_EQ(c.sieves.size(), 5u);
  }
  // 2.36 mm at 25 % is below the 28 % control point.
  const GradationCheck bad = check_control_points(
      parse_passing_list("19=100,12.5=96,9.5=85,4.75=45,2.36=25,1.18=19,0.075=5.9"), 12.5);
  EXPECT_FALSE(bad.pass);
  EXPECT_FALSE(bad.sieves[3].pass);
  EXPECT_EQ(input_error([] { superpave_control_points(6.3); }),
            "nmas: no Superpave control points for a nominal maximum size of 6.3 mm");
}

TEST(AgencyCriteria, RestrictedZonePointsLieOnTheMaximumDensityLine) {
  // Independent check of the transcribed zone: where it narrows to a point (2.36 and 0.3 mm for
  // NMAS 9.5-19 mm) it sits on the 0.45-power line of Dmax = one sieve above NMAS (1-decimal data).
  for (double nmas : {9.5, 12.5, 19.0}) {
    const double dmax = *next_larger_standard_sieve(nmas);
    for (const SieveLimit& s : superpave_restricted_zone(nmas))
      if (*s.limits.min == *s.limits.max) {
        EXPECT_NEAR(*s.limits.min, max_density_passing(s.opening_mm, dmax), 0.06) << nmas;
      }
  }
  // The trial blend passes below the 12.5 mm zone (1.18 mm: 19 < 25.6).
  EXPECT_TRUE(check_restricted_zone(test::trial_blend(), 12.5).pass);
  EXPECT_FALSE(
      check_restricted_zone(
          parse_passing_list("19=100,12.5=96,9.5=85,4.75=55,2.36=39.1,1.18=28,0.6=21,0.3=15.5"),
          12.5)
          .pass);
}

TEST(AgencyCriteria, VmaTablesOfTheSeed) {
  EXPECT_DOUBLE_EQ(*superpave_min_vma(12.5).min, 14.0); // Table 1-1
  EXPECT_DOUBLE_EQ(*superpave_min_vma(37.5).min, 11.0);
  EXPECT_FALSE(superpave_min_vma(12.5).max.has_value());
  EXPECT_DOUBLE_EQ(*nchrp_9_33_vma(12.5).min, 14.0); // Table 2-1
  EXPECT_DOUBLE_EQ(*nchrp_9_33_vma(12.5).max, 16.0);
  EXPECT_DOUBLE_EQ(nchrp_9_33_target_vma(4.75), 17.0);
  // Appendix C: the trial blend's 16.9 % exceeds the 14-16 % range, the final 15.9 % meets it.
  EXPECT_FALSE(nchrp_9_33_vma(12.5).contains(16.9));
  EXPECT_TRUE(nchrp_9_33_vma(12.5).contains(15.9));
}

TEST(AgencyCriteria, VfaByTrafficAndDustToBinder) {
  EXPECT_DOUBLE_EQ(*superpave_vfa(12.5, 0.1).min, 70.0);
  EXPECT_DOUBLE_EQ(*superpave_vfa(12.5, 0.3).min, 65.0);
  EXPECT_DOUBLE_EQ(*superpave_vfa(12.5, 0.3).max, 78.0);
  EXPECT_DOUBLE_EQ(*superpave_vfa(12.5, 10).max, 75.0);
  EXPECT_DOUBLE_EQ(*superpave_vfa(9.5, 10).min, 73.0); // M 323 note for 9.5 mm
  EXPECT_DOUBLE_EQ(*superpave_vfa(9.5, 10).max, 76.0);
  EXPECT_DOUBLE_EQ(*superpave_vfa(25, 0.1).min, 67.0);
  EXPECT_DOUBLE_EQ(*superpave_vfa(37.5, 10).min, 64.0);
  EXPECT_DOUBLE_EQ(*dust_to_binder_limits().min, 0.6);
  EXPECT_DOUBLE_EQ(*dust_to_binder_limits().max, 1.2);
  EXPECT_EQ(input_error([] { superpave_vfa(12.5, -1); }),
            "design traffic: -1 million ESALs must be a non-negative number");
}

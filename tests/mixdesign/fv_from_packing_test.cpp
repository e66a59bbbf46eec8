// f_v and f_s from packing stages (seed eqs. 5.8-5.12, 5.19) against hand calculations.
#include "appendix_c.hpp"
#include "mixdesign/fv_from_packing.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

using namespace mixdem::mix;
using mixdem::mix::test::input_error;

// The basic model alone: all of it builds the skeleton, f_v = p / (1 - p) (eq. 5.9), and with
// V_0 = 0, f_s = V_1 / V_a1 = 1 / (1 - p) for a bed whose porosity is its bulk porosity.
TEST(PackingFactors, BasicModelIsTheVoidRatio) {
  const double p = 0.30, va = 2.0e-3;
  const auto f = packing_factors({{va, va / (1.0 - p), p}});
  ASSERT_EQ(f.size(), 1u);
  EXPECT_NEAR(f[0].fv, 0.3 / 0.7, 1e-14);
  EXPECT_NEAR(f[0].fs, 1.0 / 0.7, 1e-14);
}

// Two stages with bulk porosities (V_v = p V): eq. (5.8) by hand, f_v2 = (V2 p2 - V1 p1) / Va2,
// and eq. (5.12) over both stages gives back p2.
TEST(PackingFactors, SecondStageIsEquation58AndEquation512ReturnsItsPorosity) {
  const double va1 = 1.0, p1 = 0.40, v1 = va1 / (1.0 - p1);         // 1.666667
  const double va2 = 0.5, p2 = 0.35, v2 = (va1 + va2) / (1.0 - p2); // 2.307692
  const auto f = packing_factors({{va1, v1, p1}, {va2, v2, p2}});
  // (1.5 * 0.35 / 0.65 - 0.4 / 0.6) / 0.5 = (0.8076923 - 0.6666667) / 0.5 = 0.2820513
  EXPECT_NEAR(f[1].fv, 0.2820513, 1e-7);
  // (2.3076923 - 1.6666667) / 0.5 = 1.2820513
  EXPECT_NEAR(f[1].fs, 1.2820513, 1e-7);
  EXPECT_NEAR(porosity_from_fv({f[0].fv, f[1].fv}, {va1, va2}), p2, 1e-14);
}

// Which fraction Table 5-3's DEM rows belong to (docs/seed-notes.md, "f_v from DEM packing"):
// beds built from G1's DEM f_v with Table 5-9's volumes (bulk porosities by eq. 5.12) give back
// those f_v, and f_s = 1 + f_v. Read as "the f_v at sieve d is the fraction retained on d"
// (model 1 0.426, 2.36-4.75 mm 0.194, 1.18-2.36 mm -0.396), f_s is > 1 on 2.36 mm and < 1
// below, as seed 5.3.5 says; the worksheet reading (0.426 for everything retained on 2.36 mm,
// 0.194 for 1.18-2.36 mm) puts f_s > 1 below 2.36 mm, against it.
TEST(PackingFactors, TableFiveThreeDemRowsAreTheFractionsRetainedOnEachSieve) {
  const auto beds = [](const std::vector<double>& fv, const std::vector<double>& va) {
    std::vector<PackingStage> st;
    std::vector<double> f, v;
    double solid = 0.0;
    for (std::size_t k = 0; k < fv.size(); ++k) {
      f.push_back(fv[k]);
      v.push_back(va[k]);
      solid += va[k];
      const double p = porosity_from_fv(f, v);
      st.push_back({va[k], solid / (1.0 - p), p});
    }
    return packing_factors(st);
  };
  // Table 5-9, mm3: model 1's three fractions, then 2.36-4.75 and 1.18-2.36 mm.
  const double m1 = 1160242.0 + 2337546.0 + 5152839.0, a2 = 2900605.0, a3 = 1689176.0;
  const std::vector<double> seed_fv = {0.426, 0.194, -0.396};
  const auto retained = beds(seed_fv, {m1, a2, a3});
  for (std::size_t k = 0; k < 3; ++k)
    EXPECT_NEAR(retained[k].fv, seed_fv[k], 1e-12);
  EXPECT_NEAR(retained[1].fs, 1.194, 1e-12);
  EXPECT_NEAR(retained[2].fs, 0.604, 1e-12);
  EXPECT_GT(retained[1].fs, 1.0);
  EXPECT_LT(retained[2].fs, 1.0);
  // Model 1's bulk porosity 0.426 / 1.426 = 0.2987 (by hand), model 3's
  // (0.426 m1 + 0.194 a2 - 0.396 a3) / (1.426 m1 + 1.194 a2 + 0.604 a3) = 0.2128.
  EXPECT_NEAR(porosity_from_fv({0.426}, {m1}), 0.29874, 1e-5);
  EXPECT_NEAR(porosity_from_fv({0.426, 0.194, -0.396}, {m1, a2, a3}), 0.21278, 1e-5);
  const auto worksheet = beds({0.426, 0.194}, {m1 + a2, a3});
  EXPECT_GT(worksheet[1].fs, 1.0); // 1.194 for 1.18-2.36 mm
}

// A stage that only fills voids leaves the total volume alone: f_v = -1 (eq. 5.10), f_s = 0.
TEST(PackingFactors, PureFillingIsMinusOne) {
  const double va1 = 1.0, v1 = 2.0, va2 = 0.3;
  const auto f = packing_factors({{va1, v1, 1.0 - va1 / v1}, {va2, v1, 1.0 - (va1 + va2) / v1}});
  EXPECT_NEAR(f[1].fv, -1.0, 1e-14);
  EXPECT_NEAR(f[1].fs, 0.0, 1e-14);
}

// With measurement-sphere porosities (not the bulk one) eq. (5.12) still returns each stage's
// porosity: that is how f_v is defined for them.
TEST(PackingFactors, Equation512ReproducesEveryStagePorosity) {
  const std::vector<PackingStage> s = {{3.0, 7.0, 0.42}, {1.0, 8.0, 0.38}, {0.5, 8.2, 0.31}};
  const auto f = packing_factors(s);
  std::vector<double> fv, va;
  for (std::size_t k = 0; k < s.size(); ++k) {
    fv.push_back(f[k].fv);
    va.push_back(s[k].added_solid_volume);
    EXPECT_NEAR(porosity_from_fv(fv, va), s[k].porosity, 1e-14) << k;
  }
}

TEST(PackingFactors, BadStagesAreInputErrors) {
  EXPECT_NE(input_error([] { packing_factors({}); }).find("no packing stage"), std::string::npos);
  EXPECT_NE(input_error([] {
              packing_factors({{1.0, 2.0, 1.0}});
            }).find("porosity 1"),
            std::string::npos);
  EXPECT_NE(input_error([] {
              packing_factors({{0.0, 2.0, 0.3}});
            }).find("adds no solid"),
            std::string::npos);
  EXPECT_NE(input_error([] {
              packing_factors({{1.0, NAN, 0.3}});
            }).find("total volume"),
            std::string::npos);
}

// {1, 2, 3}: mean 2, s = 1, t(0.975, 2) = 4.303: half width 4.303 / sqrt(3) = 2.48434.
TEST(MeanInterval, StudentIntervalByHand) {
  const MeanInterval m = mean_interval_95({1.0, 2.0, 3.0});
  EXPECT_DOUBLE_EQ(m.mean, 2.0);
  EXPECT_NEAR(m.half_width, 4.303 / std::sqrt(3.0), 1e-12);
  EXPECT_DOUBLE_EQ(mean_interval_95({0.4}).half_width, 0.0);
  EXPECT_DOUBLE_EQ(student_t_975(30), 2.042);
  EXPECT_NEAR(student_t_975(1000), 1.9624, 1e-4); // tends to the normal 1.960
}

#include "host/lab/emod_master_curve.hpp"
#include "math/units.hpp"
#include "tests/support/run_mixdem.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

using namespace mixdem;

// Results rows made from a known sigmoid and shift factor on the AMPT grid come back from the
// fit: the library's Levenberg-Marquardt recovers a curve that reproduces every point.
TEST(EmodMasterCurve, TheSigmoidOfKnownResultsComesBack) {
  mix::MixtureMasterCurve truth;
  truth.sigmoid = {7.0, 3.2, -0.8, -0.55}; // log10 Pa: 10 MPa to 16 GPa
  truth.shift.c1 = -0.11;                  // polynomial, 1/K
  truth.shift.c2 = 0.0004;
  nlohmann::json rows = nlohmann::json::array();
  for (const mix::TestCondition& c : mix::ampt_grid())
    rows.push_back({{"temperature_f", math::units::c_to_f(c.temperature_k - 273.15)},
                    {"frequency_hz", c.frequency_hz},
                    {"e_star_mpa", mix::evaluate(truth, c.temperature_k, c.frequency_hz) * 1e-6},
                    {"phase_angle_deg", 20.0}});
  test::TempDir dir("emod_master_curve");
  const auto curves = lab::emod_master_curves(rows, dir.path() + "/master_curve");
  ASSERT_TRUE(curves.has_value());
  EXPECT_GT(curves->fit.log_r2, 0.9999);
  ASSERT_EQ(curves->points.size(), 24u);
  for (const nlohmann::json& p : curves->points) // 0.5 %: the fit's convergence, not the data
    EXPECT_NEAR(p["sigmoid_e_star_mpa"].get<double>() / p["e_star_mpa"].get<double>(), 1.0, 5e-3);
  EXPECT_TRUE(std::filesystem::exists(dir.path() + "/master_curve_modulus.svg"));
  EXPECT_TRUE(std::filesystem::exists(dir.path() + "/master_curve_phase.png"));
  // Six results, or one temperature, are too few for the six parameters.
  nlohmann::json few = nlohmann::json::array();
  for (int i = 0; i < 6; ++i)
    few.push_back(rows[i]);
  EXPECT_FALSE(lab::emod_master_curves(few, dir.path() + "/few").has_value());
}

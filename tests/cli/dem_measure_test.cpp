// `mixdem measure` run as a program: JSON on stdout, exit 2 and one line on stderr for bad input.
#if defined(MIXDEM_WITH_DEM)
#include "tests/support/run_mixdem.hpp"

#include "tests/support/text_edit.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>

using mixdem::test::parse_json;
using mixdem::test::TempDir;

namespace {
// Kokkos prints its OMP_PROC_BIND advice on stdout, where --json output goes.
mixdem::test::RunResult run_mixdem(const std::string& args) {
  return mixdem::test::run_mixdem(args, "OMP_PROC_BIND=false OMP_NUM_THREADS=1");
}
} // namespace

TEST(DemMeasureCli, PorosityOfEachSphereAsJson) {
  TempDir dir("measure");
  // One ball of diameter 2 cm at the origin; the first sphere holds it wholly, the second
  // (radius 1 cm, centre 1 cm away) holds the lens 5/12 pi r^3.
  const std::string csv = dir.write("one.csv", "x,y,z,d\n0,0,0,0.02\n");
  const auto r = run_mixdem("measure --particles " + csv +
                            " --sphere 0,0,0,0.02 --sphere 0.01,0,0,0.01 --json");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto j = parse_json(r.out);
  ASSERT_EQ(j["porosity"].size(), 2u);
  EXPECT_NEAR(j["porosity"][0].get<double>(), 1.0 - 1.0 / 8.0, 1e-12);
  EXPECT_NEAR(j["porosity"][1].get<double>(), 1.0 - 5.0 / 12.0 / (4.0 / 3.0), 1e-12);
  EXPECT_EQ(j["spheres"][0]["balls_inside"], 1);
  EXPECT_EQ(j["balls"], 1);
}

TEST(DemMeasureCli, TextTableAndRandomSpheres) {
  TempDir dir("measure_text");
  const std::string csv = dir.write("two.csv", "0,0,0,0.02\n0.05,0,0,0.02\n");
  const auto r = run_mixdem("measure --particles " + csv + " --random 3 --radius 0.005");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("2 balls"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("mean porosity"), std::string::npos) << r.out;
}

// Two pebbles of radius r = 1 cm, 1 cm apart, of one clump, wholly inside a sphere of 5 cm:
// their union, 2 V - V_lens with V_lens = pi (4r + d)(2r - d)^2 / 12 (the lens of two equal
// spheres); as free balls (no clump column) the sum 2 V. The union carries the pebble-union
// quadrature's error, below 2e-4 of the cluster's volume (host/dem/pebble_union.hpp); the free
// balls' lenses are exact.
TEST(DemMeasureCli, ClumpColumnCountsPebblesByTheirUnion) {
  TempDir dir("measure_clump");
  const double pi = std::acos(-1.0), r = 0.01, d = 0.01, R = 0.05;
  const double ball = 4.0 / 3.0 * pi * r * r * r,
               lens = pi * (4 * r + d) * std::pow(2 * r - d, 2) / 12;
  const std::string pebbles = "0,0,0,0.02,4\n0.01,0,0,0.02,4\n";
  const std::string clump =
      dir.write("clump.csv", "x,y,z,d,clump\n" + pebbles + "0.03,0,0,0.01,-1\n");
  const std::string free = dir.write("free.csv", "x,y,z,d\n0,0,0,0.02\n0.01,0,0,0.02\n");
  auto r1 = run_mixdem("measure --particles " + clump + " --sphere 0.005,0,0,0.05 --json");
  ASSERT_EQ(r1.status, 0) << r1.err;
  auto j = parse_json(r1.out);
  const double small = 4.0 / 3.0 * pi * 0.005 * 0.005 * 0.005; // the free ball, inside too
  EXPECT_NEAR(j["spheres"][0]["solid_volume_m3"].get<double>(), 2 * ball - lens + small,
              2e-4 * (2 * ball - lens));
  EXPECT_EQ(j["clumps"], 1);
  EXPECT_EQ(j["spheres"][0]["clumps_touching"], 1);
  EXPECT_EQ(j["spheres"][0]["balls_inside"], 3);
  const auto r2 = run_mixdem("measure --particles " + free + " --sphere 0.005,0,0,0.05 --json");
  ASSERT_EQ(r2.status, 0) << r2.err;
  j = parse_json(r2.out);
  EXPECT_NEAR(j["spheres"][0]["solid_volume_m3"].get<double>(), 2 * ball, 1e-12 * ball);
  EXPECT_EQ(j["clumps"], 0);
  EXPECT_NEAR(j["porosity"][0].get<double>(), 1.0 - 2 * ball / (4.0 / 3.0 * pi * R * R * R), 1e-12);
  const auto text = run_mixdem("measure --particles " + clump + " --sphere 0.005,0,0,0.05");
  EXPECT_NE(text.out.find("3 balls (1 clumps, counted by their pebbles' union)"), std::string::npos)
      << text.out;
  const auto bad =
      run_mixdem("measure --particles " + dir.write("bad.csv", "x,y,z,d,clump\n0,0,0,1,x\n") +
                 " --sphere 0,0,0,1");
  EXPECT_EQ(bad.status, 2);
  EXPECT_NE(bad.err.find("bad.csv line 2: column clump ('x') is not a clump id"), std::string::npos)
      << bad.err;
  EXPECT_TRUE(bad.out.empty());
}

TEST(DemMeasureCli, BadInputExitsTwoNamingTheProblem) {
  TempDir dir("measure_bad");
  const std::string bad = dir.write("bad.csv", "x,y,z,d\n0,0,0,0.02\n0,0,zz,0.01\n");
  auto r = run_mixdem("measure --particles " + bad + " --sphere 0,0,0,0.1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("bad.csv line 3: column z ('zz') is not a finite number"), std::string::npos)
      << r.err;
  EXPECT_TRUE(r.out.empty());
  r = run_mixdem("measure --particles " + bad + " --sphere 0,0,0");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--sphere: '0,0,0' is not x,y,z,r"), std::string::npos) << r.err;
  r = run_mixdem("measure --particles " + dir.path() + "/missing.csv --sphere 0,0,0,1");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("cannot open the file for reading"), std::string::npos) << r.err;
  // Twenty coincident balls of 4 cm in a sphere of 3 cm: solid 20 (2/3)^3 = 5.93 times the sphere.
  std::string same = "x,y,z,d\n";
  for (int i = 0; i < 20; ++i)
    same += "0.05,0.05,0.05,0.04\n";
  const std::string overlap = dir.write("overlap.csv", same);
  r = run_mixdem("measure --particles " + overlap + " --sphere 0.05,0.05,0.05,0.03");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("overlap.csv: the balls inside sphere 1 (0.05, 0.05, 0.05; r 0.03 m) hold "
                       "5.926 times its volume (porosity -4.926, outside [0, 1))"),
            std::string::npos)
      << r.err;
  EXPECT_TRUE(r.out.empty());
}
#endif

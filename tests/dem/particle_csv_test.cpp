#include "host/dem/particle_csv.hpp"
#include "tests/mixdesign/input_error_message.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

using namespace mixdem::dem;
using mixdem::testing::input_error_message;

TEST(ParticleCsv, HeaderIsOptionalAndDiameterBecomesRadius) {
  const auto p =
      parse_particle_csv("# comment\nx,y,z,d\n0.1,0.2,0.3,0.01\n\n1e-2, 0, -0.5 ,2e-3\n", "a.csv");
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p.id[1], 2);
  EXPECT_DOUBLE_EQ(p.position[0].y, 0.2);
  EXPECT_DOUBLE_EQ(p.position[1].z, -0.5);
  EXPECT_DOUBLE_EQ(p.radius[0], 0.005);
  EXPECT_DOUBLE_EQ(p.radius[1], 1e-3);
  EXPECT_EQ(parse_particle_csv("1,2,3,4\n", "b.csv").size(), 1u);
}

// A header may give each column's length unit (a header in mm was read as metres); an unknown
// unit names the header cell.
TEST(ParticleCsv, HeaderUnitsAreConverted) {
  const auto p = parse_particle_csv("x_mm,y [mm],z (m),d_in\n10,20,0.5,1\n", "u.csv");
  ASSERT_EQ(p.size(), 1u);
  EXPECT_DOUBLE_EQ(p.position[0].x, 0.010);
  EXPECT_DOUBLE_EQ(p.position[0].y, 0.020);
  EXPECT_DOUBLE_EQ(p.position[0].z, 0.5);
  EXPECT_DOUBLE_EQ(p.radius[0], 0.5 * 0.0254);
  EXPECT_NE(input_error_message([] {
              parse_particle_csv("x_furlong,y,z,d\n1,2,3,4\n", "u.csv");
            }).find("u.csv line 1 header 'x_furlong'"),
            std::string::npos);
}

// Coincident centres give a contact without a normal (NaN forces "position is not finite" later):
// refused by the ids of both balls.
TEST(ParticleCsv, CoincidentCentresAreNamed) {
  const auto p = parse_particle_csv("0,0,0,1\n1,0,0,1\n0,0,0,0.5\n", "c.csv");
  EXPECT_EQ(input_error_message([&] { require_distinct_centres(p, "c.csv"); }),
            "c.csv: balls 1 and 3 have the same centre (0, 0, 0) m: their contact has no normal; "
            "remove one");
  require_distinct_centres(parse_particle_csv("0,0,0,1\n1,0,0,1\n", "d.csv"), "d.csv");
}

TEST(ParticleCsv, BadLinesAreNamedWithTheirNumber) {
  EXPECT_EQ(input_error_message([] { parse_particle_csv("x,y,z,d\n1,2,3,4\n1,2,3\n", "p.csv"); }),
            "p.csv line 3: expected 4 comma-separated values x,y,z,d, found 3");
  EXPECT_EQ(input_error_message([] { parse_particle_csv("1,2,3,4\n1,abc,3,4\n", "p.csv"); }),
            "p.csv line 2: column y ('abc') is not a finite number");
  EXPECT_EQ(input_error_message([] { parse_particle_csv("1,2,3,0\n", "p.csv"); }),
            "p.csv line 1: diameter must be positive, got 0 m");
  EXPECT_EQ(input_error_message([] { parse_particle_csv("1,2,3,-2\n", "p.csv"); }),
            "p.csv line 1: diameter must be positive, got -2 m");
  EXPECT_EQ(input_error_message([] { parse_particle_csv("1,2,nan,2\n", "p.csv"); }),
            "p.csv line 1: column z ('nan') is not a finite number");
  EXPECT_EQ(input_error_message([] { parse_particle_csv("x,y,z,d\n", "p.csv"); }),
            "p.csv: no particles in the file");
  EXPECT_EQ(input_error_message([] { read_particle_csv("/nonexistent/q.csv"); }),
            "/nonexistent/q.csv: cannot open the file for reading: no such file");
}

TEST(ParticleCsv, WriteThenReadIsBitIdentical) {
  ParticleSet p;
  p.add(1, {0.1, 1.0 / 3.0, 2.0 / 7.0}, 0.0123456789012345);
  p.add(2, {-1e-5, 0.3, 0.47}, 1.18e-3);
  const auto path = (std::filesystem::temp_directory_path() / "mixdem_csv_roundtrip.csv").string();
  write_particle_csv(path, p);
  const auto q = read_particle_csv(path);
  std::remove(path.c_str());
  ASSERT_EQ(q.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(q.radius[i], p.radius[i]);
    for (int a = 0; a < 3; ++a)
      EXPECT_EQ(q.position[i][a], p.position[i][a]);
  }
}

// The clump column: balls of one id are one clump's pebbles (in order of first appearance), -1
// a free ball; pack's particles.csv of a clump bed reads back with its membership.
TEST(ParticleCsv, ClumpColumnGivesMembership) {
  const auto p =
      parse_particle_csv("x,y,z,d,clump\n0,0,0,1,7\n1,0,0,1,-1\n0.5,0,0,1,7\n3,0,0,1,2\n", "k.csv");
  ASSERT_EQ(p.size(), 4u);
  ASSERT_EQ(p.clumps.size(), 2u);
  EXPECT_EQ(p.clumps[0].id, 7);
  EXPECT_EQ(p.clumps[1].id, 2);
  EXPECT_EQ(p.clump, (std::vector<int>{0, -1, 0, 1}));
  EXPECT_TRUE(parse_particle_csv("1,2,3,4\n", "b.csv").clumps.empty());

  ParticleSet q = p;
  const auto back = parse_particle_csv(particle_csv_text(q), "again.csv");
  EXPECT_EQ(back.clump, p.clump);
  EXPECT_EQ(back.clumps[1].id, 2);
  EXPECT_EQ(particle_csv_text(parse_particle_csv("0,0,0,1\n", "f.csv")), "x,y,z,d\n0,0,0,1\n");
}

TEST(ParticleCsv, BadClumpColumnIsNamed) {
  EXPECT_EQ(input_error_message(
                [] { parse_particle_csv("x,y,z,d,clump\n0,0,0,1,1\n0,0,1,1\n", "k.csv"); }),
            "k.csv line 3: expected 5 comma-separated values x,y,z,d,clump, found 4");
  EXPECT_EQ(input_error_message([] { parse_particle_csv("x,y,z,d,clump\n0,0,0,1,a\n", "k.csv"); }),
            "k.csv line 2: column clump ('a') is not a clump id (an integer >= 0, or -1 for a free "
            "ball)");
  EXPECT_EQ(input_error_message([] { parse_particle_csv("0,0,0,1,-2\n", "k.csv"); }),
            "k.csv line 1: column clump ('-2') is not a clump id (an integer >= 0, or -1 for a "
            "free ball)");
  EXPECT_EQ(input_error_message([] { parse_particle_csv("x,y,z,d,id\n0,0,0,1,3\n", "k.csv"); }),
            "k.csv line 1: the fifth column is 'id'; only 'clump' (the ball's clump id) may follow "
            "x,y,z,d");
}

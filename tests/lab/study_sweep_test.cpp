// The study decks' tiny variants (tests/lab/data/study_*_tiny.toml) run end to end through
// `mixdem sweep` as a user runs inputs/dem/study_*.toml: the results table, the per-level
// summary and the response plots exist, and the figures move the way the physics makes certain.
#include "tests/lab/lab_fixture.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <vector>

using namespace mixdem;
namespace fs = std::filesystem;

namespace {

struct Study {
  nlohmann::json cases; // the case records, in case order
  std::string csv;
};

// Runs the tiny study deck `name` into `dir`/out and reads its case records.
Study run_study(const test::TempDir& dir, const std::string& name) {
  const std::string out = dir.file("out");
  const test::RunResult r =
      test::run_mixdem("sweep " + test::source_path("tests/lab/data/" + name + ".toml") +
                       " --output '" + out + "' --threads-per-rank 1 --quiet");
  EXPECT_EQ(r.status, 0) << r.err;
  Study s;
  s.csv = test::slurp(out + "/results.csv");
  for (const fs::path& c : {fs::path(out) / "cases"})
    for (const auto& e : fs::directory_iterator(c))
      s.cases[e.path().filename().string()] =
          nlohmann::json::parse(test::slurp((e.path() / "result.json").string()));
  return s;
}

double metric(const nlohmann::json& record, std::size_t m) {
  const bool ok = record.value("status", "") == "ok" && record["metrics"].size() > m &&
                  record["metrics"][m].is_number();
  EXPECT_TRUE(ok) << record.dump();
  return ok ? record["metrics"][m].get<double>() : 0.0;
}

} // namespace

// Both tests on each case's specimen: |E*| and the strength at 100 F and 130 F of one AI group
// and two specimen seeds; the 130 F mastic is the weaker, so each specimen's 130 F peak is below
// its 100 F one. Metrics are the table's columns in alphabetical order: e_star_mpa_70f_1hz,
// peak_stress_kpa_100f, peak_stress_kpa_130f, phase_angle_deg_70f_1hz.
TEST(StudySweep, AngularityRunsBothTestsOnEachSpecimenSlow) {
  test::TempDir dir("study_angularity");
  const Study s = run_study(dir, "study_angularity_tiny");
  ASSERT_EQ(s.cases.size(), 2u);
  std::vector<double> e_star;
  for (const auto& [name, r] : s.cases.items()) {
    e_star.push_back(metric(r, 0));
    EXPECT_GT(metric(r, 0), 0.0) << name;
    EXPECT_GT(metric(r, 2), 0.0) << name;
    EXPECT_LT(metric(r, 2), metric(r, 1)) << name;
    const fs::path c = fs::path(dir.file("out")) / "cases" / name;
    for (const char* f : {"stdout_emod.json", "stdout_strength.json", "emod/specimen/checkpoint.h5",
                          "strength/curve_130F_100mm_min.csv"})
      EXPECT_TRUE(fs::exists(c / f)) << c / f;
  }
  const nlohmann::json summary = nlohmann::json::parse(test::slurp(dir.file("out/summary.json")));
  const nlohmann::json& groups = summary["axes"][0]["levels"];
  ASSERT_EQ(groups.size(), 1u);
  EXPECT_EQ(groups[0]["level"], "375-450");
  EXPECT_EQ(groups[0]["count"], 2);
  const nlohmann::json& e = groups[0]["metrics"]["e_star_mpa_70f_1hz"];
  EXPECT_NEAR(e["mean"].get<double>(), 0.5 * (e_star[0] + e_star[1]), 1e-9 * e_star[0]);
  EXPECT_NEAR(e["std"].get<double>(), std::fabs(e_star[0] - e_star[1]) / std::sqrt(2.0),
              1e-9 * e_star[0]);
  EXPECT_NE(s.csv.find("specimen.clumps.group"), std::string::npos);
  EXPECT_TRUE(fs::exists(dir.file("out/plots/peak_stress_kpa_100f_vs_specimen.seed.svg")));
}

// A stiffer Maxwell spring stiffens every contact: |E*| rises with K_nm (seed Figure 9-14). Not
// in proportion: the Kelvin element and the dashpots in series keep their compliance (measured
// x1.05 for K_nm x2 on this specimen); bar 2 %: a deterministic run does not move.
TEST(StudySweep, BurgersSensitivityModulusRisesWithTheMaxwellSpringSlow) {
  test::TempDir dir("study_burgers");
  const Study s = run_study(dir, "study_burgers_tiny");
  ASSERT_EQ(s.cases.size(), 2u);
  EXPECT_GT(metric(s.cases["case-0001"], 0), 1.02 * metric(s.cases["case-0000"], 0));
  EXPECT_TRUE(fs::exists(dir.file("out/plots/e_star_mpa_vs_knm.svg")));
  EXPECT_TRUE(fs::exists(dir.file("out/plots/phase_angle_deg_vs_knm.png")));
}

// 10 points less passing 4.75 mm: the passing used is recorded (40 -> 30 %), and the coarse
// share of the aggregate rises from 60 % to 70 %, so the specimen has more clumps.
TEST(StudySweep, GradationCasesMoveOneSieveSlow) {
  test::TempDir dir("study_gradation");
  const Study s = run_study(dir, "study_gradation_tiny");
  ASSERT_EQ(s.cases.size(), 2u);
  EXPECT_EQ(s.cases["case-0000"]["axes"][0], 40.0);
  EXPECT_EQ(s.cases["case-0001"]["axes"][0], 30.0);
  const auto clumps = [&](const char* c) {
    return nlohmann::json::parse(test::slurp(
        dir.file(std::string("out/cases/") + c + "/study/specimen/results.json")))["clumps"]
        .get<double>();
  };
  EXPECT_GT(clumps("case-0001"), clumps("case-0000"));
  EXPECT_GT(metric(s.cases["case-0001"], 0), 0.0);
  EXPECT_TRUE(fs::exists(dir.file("out/plots/e_star_mpa_vs_passing_4.75.svg")));
}

// Seed Figure 9-15: a higher friction leaves a looser bed (grains stop where they first touch);
// measured on this 24-clump bed: bulk porosity 0.687 at friction 0, 0.794 at 1.
TEST(StudySweep, FrictionRaisesThePorosityOfAPouredBed) {
  test::TempDir dir("study_friction");
  const Study s = run_study(dir, "study_friction_tiny");
  ASSERT_EQ(s.cases.size(), 2u);
  EXPECT_GT(metric(s.cases["case-0001"], 0), metric(s.cases["case-0000"], 0) + 0.01);
  EXPECT_TRUE(fs::exists(dir.file("out/plots/bulk_porosity_vs_material_0_.friction.svg")));
}

// `mixdem rut` as a user runs it: the shipped G-1/G-2 decks, the JSON contract, the output files,
// bad decks (exit 2, one line, nothing written) and `rut fit` on a record made by the model.
#include "host/io/hdf5_file.hpp"
#include "tests/support/run_mixdem.hpp"
#include "tests/support/text_edit.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

namespace fs = std::filesystem;
using mixdem::test::parse_json;
using mixdem::test::run_mixdem;
using mixdem::test::RunResult;

namespace {

std::string deck(const std::string& name) {
  return mixdem::test::source_path("inputs/rutting/" + name);
}

nlohmann::json json_of(const RunResult& r) {
  EXPECT_EQ(r.status, 0) << r.err;
  return parse_json(r.out);
}

fs::path fresh_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// A copy of g1.toml with `from` replaced by `to` (the value must be in the file); a second
// "|"-separated pair in the same strings is replaced too.
std::string g1_with(const fs::path& dir, const std::string& from, const std::string& to) {
  std::string text =
      mixdem::test::slurp(std::string(MIXDEM_SOURCE_DIR) + "/inputs/rutting/g1.toml");
  std::size_t f0 = 0, t0 = 0;
  while (f0 <= from.size()) {
    const std::size_t f1 = std::min(from.find('|', f0), from.size());
    const std::size_t t1 = std::min(to.find('|', t0), to.size());
    const std::string a = from.substr(f0, f1 - f0), b = to.substr(t0, t1 - t0);
    const std::size_t at = text.find(a);
    EXPECT_NE(at, std::string::npos) << a;
    if (at != std::string::npos) text.replace(at, a.size(), b);
    f0 = f1 + 1;
    t0 = t1 + 1;
  }
  const fs::path p = dir / "deck.toml";
  std::ofstream(p) << text;
  return p.string();
}

} // namespace

TEST(RutCli, ShippedDecksGiveTheJsonContractAndTheSeedFindings) {
  const nlohmann::json g1 = json_of(run_mixdem("rut " + deck("g1.toml") + " --json"));
  const nlohmann::json g2 = json_of(run_mixdem("rut " + deck("g2.toml") + " --json"));
  for (const nlohmann::json* j : {&g1, &g2}) {
    ASSERT_TRUE((*j)["peak_stress_kpa"].is_number());
    ASSERT_TRUE((*j)["strain_at_peak"].is_number());
    const std::size_t n = (*j)["strain"].size();
    EXPECT_GT(n, 100u);
    EXPECT_LE(n, 10000u);
    for (const char* key : {"stress_kpa", "damage_1", "damage_2", "viscoplastic_strain"})
      EXPECT_EQ((*j)[key].size(), n) << key;
  }
  // w1 >> w2 (G-1: d12 / d22 = 11.5 with equal exponents), G-1 peaks higher, damages earlier.
  EXPECT_NEAR(g1["damage_1"].back().get<double>() / g1["damage_2"].back().get<double>(), 11.5,
              1e-6);
  EXPECT_GT(g1["peak_stress_kpa"].get<double>(), g2["peak_stress_kpa"].get<double>());
  EXPECT_LT(g1["strain_at_peak"].get<double>(), g2["strain_at_peak"].get<double>());
  // G-1 more brittle (w1 on the tensile axis, as shipped): its stress falls by more than 30 %
  // after the peak (45 % measured), G-2's not at all.
  for (const nlohmann::json* j : {&g1, &g2})
    EXPECT_EQ((*j)["w1_axis"], "tensile");
  const auto drop = [](const nlohmann::json& j) {
    return 1 - j["stress_kpa"].back().get<double>() / j["peak_stress_kpa"].get<double>();
  };
  EXPECT_GT(drop(g1), 0.3);
  EXPECT_LT(drop(g2), 1e-3);
  ASSERT_TRUE(g1["damage_onset_strain"].is_number());
  EXPECT_TRUE(g2["damage_onset_strain"].is_null() ||
              g2["damage_onset_strain"].get<double>() > g1["damage_onset_strain"].get<double>());
}

TEST(RutCli, WritesCsvAndPlotsDeterministically) {
  const fs::path dir = fresh_dir("mixdem_rut_cli_files");
  const std::string stem = (dir / "g1").string();
  ASSERT_EQ(run_mixdem("rut " + deck("g1.toml") + " -o " + stem).status, 0);
  for (const char* f :
       {"g1.csv", "g1_stress_strain.svg", "g1_stress_strain.png", "g1_damage.svg", "g1_damage.png"})
    EXPECT_TRUE(fs::exists(dir / f)) << f;
  const std::string first = mixdem::test::slurp(stem + ".csv");
  EXPECT_NE(first.find("time_s,strain,stress_kpa,damage_1,damage_2"), std::string::npos);
  ASSERT_EQ(run_mixdem("rut " + deck("g1.toml") + " -o " + stem).status, 0);
  EXPECT_EQ(mixdem::test::slurp(stem + ".csv"), first);
  fs::remove_all(dir);
}

TEST(RutCli, OutOfDomainParametersAreExit2NamingTheKey) {
  const fs::path dir = fresh_dir("mixdem_rut_cli_bad");
  const struct {
    std::string from, to, message;
  } cases[] = {
      {"poisson = 0.40", "poisson = 0.5", "elastic.poisson"},
      {"modulus_number = 2.2e5", "modulus_number = -2.2e5", "elastic.modulus_number"},
      {"friction_angle_rad = 0.500", "friction_angle_rad = 1.6", "surface.friction_angle"},
      {"d12 = 1.15|increments = 10000|w1_axis = \"tensile\"",
       "d12 = 5|increments = 3000\nstop_fraction = 0|w1_axis = \"loading\"", "w1 reaches 1"},
      {"w1_axis = \"tensile\"", "w1_axis = \"diagonal\"", "damage.w1_axis: unknown axis"},
      {"kind = \"idt\"|diameter = \"100 mm\"\nthickness = \"38.4 mm\"",
       "kind = \"uniaxial\"|height = \"150 mm\"", "damage.w1_axis: 'tensile'"},
      {"kind = \"idt\"", "kind = \"shear\"", "unknown test 'shear'"},
      {"rate = \"50 mm/min\"", "rate = \"50 mm\"", "test.rate"},
      {"increments = 10000", "increments = 10000\nbogus = 1", "test.bogus"},
      // Nothing to measure, or a specimen crushed flat: the ram travel as a strain is bounded.
      {"rate = \"50 mm/min\"", "rate = \"1e300 mm/min\"",
       "test.rate: 1e300 mm/min over 3 s strains the specimen by"},
      {"duration = \"3 s\"", "duration = \"1e-300 s\"", "test.rate"},
      {"diameter = \"100 mm\"", "diameter = \"1e-300 mm\"", "test.rate"},
      // These ended as "did not converge" (exit 3) at the first increment.
      {"lambda = -0.154", "lambda = 1e300",
       "elastic.lambda: 1e+300 is out of its domain: must be < 0.5"},
      {"modulus_number = 2.2e5", "modulus_number = 1e300",
       "elastic.modulus_number: 1e+300 gives the modulus (10.13) at zero stress"},
      {"cohesion = \"1000 kPa\"", "cohesion = \"1e-300 Pa\"", "elastic.modulus_number"},
      // Near the bound: E(0) = M pa (9 (c cot(phi) / pa)^2)^lambda = 5e7 x 101325 x
      // (9 x 18.06^2)^-0.154 = 1.48e12 Pa (c cot(phi) = 1830 kPa), above 1000 GPa.
      {"modulus_number = 2.2e5", "modulus_number = 5e7", "E = 1.48e+12 Pa"},
  };
  for (const auto& c : cases) {
    const std::string stem = (dir / "out").string();
    const RunResult r = run_mixdem("rut " + g1_with(dir, c.from, c.to) + " -o " + stem);
    EXPECT_EQ(r.status, 2) << c.to << ": " << r.err;
    EXPECT_NE(r.err.find(c.message), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_FALSE(fs::exists(stem + ".csv"));
  }
  fs::remove_all(dir);
}

TEST(RutCli, FitRecoversTheElasticParametersOfARecordMadeByTheModel) {
  // Record: the Wen-Kim gauges of a disc whose centre follows G-1's elastic law (flow off),
  // nu = 0.40, E from (10.13); U, V from eqs. (10.52)-(10.53) inverted by hand.
  const fs::path dir = fresh_dir("mixdem_rut_cli_fit");
  const std::string no_flow = g1_with(dir, "eta = 4e-6", "eta = 1e300");
  const nlohmann::json sim = json_of(run_mixdem("rut " + no_flow + " --json"));
  const double nu = 0.40, pi = std::acos(-1.0), d = 0.1, t = 0.0384;
  std::ostringstream csv;
  csv.precision(17);
  csv << "time_s,load_n,u_m,v_m\n";
  for (std::size_t i = 0; i < sim["strain"].size(); i += 10) {
    const double eps = sim["strain"][i].get<double>();
    const double u = eps * (0.471 + 1.57 * nu) / (12.4 + 37.7 * nu);
    const double v = -u * (4.580 + nu * 1.316) / (1 + nu * 3.341);
    const double load = sim["stress_kpa"][i].get<double>() * 1e3 * pi * d * t / 2;
    csv << sim["time_s"][i].get<double>() << "," << load << "," << u << "," << v << "\n";
  }
  std::ofstream(dir / "idt.csv") << csv.str();
  // A name with a quote and a backslash: the fitted deck must still parse (it is escaped).
  const std::string start = g1_with(dir, "modulus_number = 2.2e5|name = \"G-1\"",
                                    "modulus_number = 1e5|name = 'G-1 \"lab\" \\ 2'");
  const std::string fitted = (dir / "fitted.toml").string();
  const nlohmann::json f = json_of(run_mixdem("rut fit " + (dir / "idt.csv").string() +
                                              " --start " + start + " -o " + fitted + " --json"));
  EXPECT_NEAR(f["poisson"].get<double>(), 0.40, 1e-4);
  EXPECT_NEAR(f["modulus_number"].get<double>(), 2.2e5, 0.02 * 2.2e5);
  EXPECT_NEAR(f["lambda"].get<double>(), -0.154, 0.01);
  const RunResult again = run_mixdem("rut " + fitted + " --json"); // the fitted deck runs
  EXPECT_EQ(again.status, 0) << again.err;
  EXPECT_EQ(parse_json(again.out)["material"], "G-1 \"lab\" \\ 2 (fitted)");
  fs::remove_all(dir);
}

TEST(RutCli, FitRefusesNonMonotoneTimeWithExit2) {
  const fs::path dir = fresh_dir("mixdem_rut_cli_time");
  std::ofstream(dir / "idt.csv") << "time_s,load_n,u_m,v_m\n0,0,0,0\n0.1,100,1e-6,-2e-6\n"
                                    "0.1,200,2e-6,-4e-6\n0.3,300,3e-6,-6e-6\n";
  const RunResult r = run_mixdem("rut fit " + (dir / "idt.csv").string() + " --start " +
                                 deck("g1.toml") + " -o " + (dir / "fitted.toml").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("time: row 3"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "fitted.toml"));
  fs::remove_all(dir);
}

namespace {
// A snapshot-like file with the given clump orientations (w, x, y, z rows) under `dataset`.
void write_orientations(const fs::path& file, const std::string& dataset,
                        const std::vector<double>& wxyz) {
  mixdem::io::H5Writer w(file.string());
  w.write("particles/radius", std::vector<double>{0.001}, {1});
  if (!wxyz.empty()) w.write(dataset, wxyz, {wxyz.size() / 4, 4});
  w.commit();
}

// Rotations about world y by phi: body x (the long axis) -> (cos phi, 0, -sin phi).
std::vector<double> about_y(std::initializer_list<double> phis_deg) {
  std::vector<double> q;
  for (double p : phis_deg) {
    const double h = p * std::acos(-1.0) / 360;
    q.insert(q.end(), {std::cos(h), 0, std::sin(h), 0});
  }
  return q;
}
} // namespace

TEST(RutCli, FabricFromASnapshotsClumpOrientations) {
  const fs::path dir = fresh_dir("mixdem_rut_cli_snapshot");
  // Long axes at 0, +30 and -30 deg on the xz section, and one along y (90 deg about z: normal
  // to that section, left out). eq. (10.32) by hand: cos 2theta = 1, 1/2, 1/2; sin 2theta = 0,
  // +-sqrt3/2 -> Delta = 2 / 3. On the yz section the identity's x axis is normal to the plane
  // (left out), the +-30 deg ones project onto z (pi/2) and the z-rotated one lies flat along y
  // (0): cos 2theta = -1, -1, 1 -> Delta = 1 / 3.
  std::vector<double> q = about_y({0, -30, 30});
  q.insert(q.end(), {std::cos(std::acos(-1.0) / 4), 0, 0, std::sin(std::acos(-1.0) / 4)});
  write_orientations(dir / "final.h5", "clumps/orientation_wxyz", q);
  write_orientations(dir / "checkpoint.h5", "clumps/orientation", q);
  // 1e-12: a handful of roundings in the quaternion, atan2 and the sums.
  const std::vector<std::pair<std::string, double>> cases{
      {"snapshot = \"final.h5\"", 2.0 / 3},
      {"snapshot = \"checkpoint.h5\"\naxis = \"long\"", 2.0 / 3},
      {"snapshot = \"final.h5\"\nsection = \"yz\"", 1.0 / 3}};
  for (const auto& [keys, delta] : cases) {
    const nlohmann::json j =
        json_of(run_mixdem("rut " + g1_with(dir, "delta = 0.5", keys) + " --json"));
    EXPECT_NEAR(j["fabric_delta"].get<double>(), delta, 1e-12) << keys;
  }
  fs::remove_all(dir);
}

TEST(RutCli, BadSnapshotFabricIsExit2NamingTheKey) {
  const fs::path dir = fresh_dir("mixdem_rut_cli_snapshot_bad");
  write_orientations(dir / "spheres.h5", "", {});
  write_orientations(dir / "nan.h5", "clumps/orientation_wxyz",
                     {1, 0, 0, 0, std::numeric_limits<double>::quiet_NaN(), 0, 0, 0});
  write_orientations(dir / "ok.h5", "clumps/orientation_wxyz", about_y({10}));
  std::ofstream(dir / "garbage.h5") << "not hdf5";
  const std::vector<std::pair<std::string, std::string>> cases{
      {"snapshot = \"missing.h5\"", "anisotropy.snapshot"},
      {"snapshot = \"garbage.h5\"", "anisotropy.snapshot"},
      {"snapshot = \"spheres.h5\"", "holds no clumps"},
      {"snapshot = \"nan.h5\"", "clump 1 has a non-finite"},
      {"snapshot = \"ok.h5\"\naxis = \"longest\"", "anisotropy.axis"},
      {"snapshot = \"ok.h5\"\nsection = \"xy\"", "anisotropy.section"},
      {"delta = 0.5\nsnapshot = \"ok.h5\"", "exactly one of"},
      {"delta = 0.5\naxis = \"long\"", "anisotropy.axis"}};
  for (const auto& [keys, expected] : cases) {
    const std::string stem = (dir / "out").string();
    const RunResult r = run_mixdem("rut " + g1_with(dir, "delta = 0.5", keys) + " -o " + stem);
    EXPECT_EQ(r.status, 2) << keys << ": " << r.err;
    EXPECT_NE(r.err.find(expected), std::string::npos) << r.err;
    EXPECT_EQ(r.out, "");
    EXPECT_FALSE(fs::exists(stem + ".csv"));
  }
  fs::remove_all(dir);
}

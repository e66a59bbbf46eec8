// The lab decks as a hostile user writes them: NaN, infinities, negative, zero and huge values in
// the keys of the specimen, the dynamic modulus test and the strength test, unknown keys and
// unreadable files; each is refused before anything runs, naming the key, with the limits.
#include "host/lab/emod_deck.hpp"
#include "host/lab/strength_deck.hpp"
#include "math/error.hpp"
#include "tests/lab/lab_fixture.hpp"

#include <gtest/gtest.h>

#include <filesystem>

using namespace mixdem;

namespace {

struct BadKey {
  std::string from, to; // regex on the tiny deck, its replacement
  std::string message;  // in the error
};

// Each replacement of `cases` in the tiny deck `name` is refused by `load` with its message.
template <class Load>
void expect_each_refused(const std::string& name, const std::vector<BadKey>& cases, Load load) {
  test::TempDir dir("lab_bad_input");
  const std::string base = test::tiny_deck_text(name);
  for (const BadKey& c : cases) {
    const std::string text = test::regex_replaced(base, c.from, c.to);
    ASSERT_NE(text, base) << c.from;
    try {
      load(test::write_deck(dir, text));
      ADD_FAILURE() << "accepted " << c.to;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << c.to << "\n"
                                                                          << e.what();
    }
  }
}

const std::string after_side = "side_material = \"membrane\"";

} // namespace

TEST(LabBadInput, EmodDeckValues) {
  const std::string s = after_side + "\n";
  expect_each_refused(
      "emod_tiny",
      {
          {"strain_amplitude = 100e-6", "strain_amplitude = nan", "emod.strain_amplitude"},
          {"strain_amplitude = 100e-6", "strain_amplitude = -inf", "emod.strain_amplitude"},
          {"strain_amplitude = 100e-6", "strain_amplitude = 1e300", "[50e-6, 150e-6]"},
          {"frequencies = \\[\"10 Hz\"\\]", "frequencies = [\"nan Hz\"]", "emod.frequencies"},
          {"frequencies = \\[\"10 Hz\"\\]", "frequencies = [\"1e300 Hz\"]", "(0, 1000] Hz"},
          {"frequencies = \\[\"10 Hz\"\\]", "frequencies = []", "at least one frequency"},
          {"cycles = 4", "cycles = 1000000000", "emod.cycles: must lie in [2, 1000]"},
          {"cycles = 4", "cycles = -4", "emod.cycles"},
          {"samples_per_cycle = 50", "samples_per_cycle = 1000000000", "[16, 10000]"},
          {"temperature = \"70 F\"", "temperature = \"-500 F\"", "below absolute zero"},
          {"temperature = \"70 F\"", "temperature = \"nan F\"", "temperature"},
          {"temperature = \"70 F\"", "temperature = \"1e300 F\"",
           "'1e300 F' is outside the range of asphalt tests, [-50, 100] C"},
          {"temperature = \"70 F\"", "temperature = \"150 C\"", "[-50, 100] C ([-58, 212] F)"},
          {"maxwell_normal_stiffness = 15108000", "maxwell_normal_stiffness = -1",
           "maxwell_normal_stiffness must be > 0"},
          {"maxwell_normal_viscosity = 2253633.99", "maxwell_normal_viscosity = nan",
           "maxwell_normal_viscosity"},
          {after_side, s + "time_scale = -1", "emod.time_scale: must lie in [1, 1e9]"},
          {after_side, s + "time_scale = inf", "emod.time_scale"},
          {after_side, s + "seating_stress = \"-5 kPa\"", "emod.seating_stress"},
          {after_side, s + "quasi_static_margin = 0", "emod.quasi_static_margin"},
          {after_side, s + "aggregate_modulus = \"1e300 GPa\"", "emod.aggregate_modulus"},
          {after_side, s + "bogus_key = 1", "emod.bogus_key: unknown key"},
          {after_side, s + "parameters = \"/\"", "emod.parameters: cannot read"},
          {after_side, s + "cycle_counts = \"x\"", "emod.cycle_counts"},
          {"compaction_cycles = 10000", "compaction_cycles = 1000000000000",
           "specimen.compaction_cycles"},
          {"generation_solid_fraction = 0.08", "generation_solid_fraction = 1e-12",
           "specimen.generation_solid_fraction: must lie in (0.01, 0.4)"},
          {"height = \"20 mm\"", "height = \"inf mm\"", "specimen.height"},
          {"seed = 3", "seed = -3", "specimen.seed"},
          {"\"450-525\" = 1.0", "\"450-525\" = nan", "450-525"},
      },
      [](const std::string& p) { lab::load_emod_deck(p); });
}

TEST(LabBadInput, StrengthDeckValues) {
  expect_each_refused(
      "strength_tiny",
      {
          {"rates = \\[10, 100\\]", "rates = [nan]", "strength.rates"},
          {"rates = \\[10, 100\\]", "rates = [-10]", "(0, 10000] mm/min"},
          {"rates = \\[10, 100\\]", "rates = [1e300]", "(0, 10000] mm/min"},
          {"rates = \\[10, 100\\]", "rates = []", "at least one platen speed"},
          {"inertial_number = 2e-4", "inertial_number = -1", "strength.inertial_number"},
          {"max_strain = 0.04", "max_strain = inf", "strength.max_strain"},
          {"sample_strain = 2e-4", "sample_strain = 1e-30", "strength.sample_strain"},
          {"temperature = \"100 F\"", "temperature = \"1e300 F\"",
           "strength.temperature[0].temperature: '1e300 F' is outside"},
          {"temperature = \"100 F\"", "temperature = \"-1000 F\"", "below absolute zero"},
          {"inertial_number = 2e-4", "inertial_number = 2e-4\nbogus = 1", "strength.bogus"},
      },
      [](const std::string& p) { lab::load_strength_deck(p); });
}

// The same refusals as a user meets them: exit 2 with and without --json, one line on stderr,
// nothing written.
TEST(LabBadInput, CommandsExitTwoWithAndWithoutJson) {
  test::TempDir dir("lab_bad_cli");
  const std::string out = dir.file("out");
  const std::string hot =
      test::write_deck(dir, test::regex_replaced(test::tiny_deck_text(), "temperature = \"70 F\"",
                                                 "temperature = \"1e300 F\""));
  for (const std::string& args :
       {"specimen '" + hot + "'", "emod '" + hot + "'", "emod calibrate '" + hot + "'",
        "emod '" + hot + "' --frequency nanHz", "strength '" + hot + "'"})
    for (const char* json : {"", " --json"}) {
      const test::RunResult r = test::run_mixdem(args + " --output '" + out + "'" + json);
      EXPECT_EQ(r.status, 2) << args << json << "\n" << r.err;
      EXPECT_EQ(r.out, "") << args << json;
      EXPECT_EQ(test::occurrences(r.err, "\n"), 1u) << r.err;
      EXPECT_EQ(r.err.rfind("mixdem: error: ", 0), 0u) << r.err;
      EXPECT_FALSE(std::filesystem::exists(out)) << args;
    }
}

// An output folder that cannot be one is refused before the specimen is made.
TEST(LabBadInput, AnOutputFolderThatIsAFileIsRefusedFirst) {
  test::TempDir dir("lab_bad_output");
  const std::string deck = test::write_deck(dir, test::tiny_deck_text());
  const std::string strength = dir.write("strength.toml", test::tiny_deck_text("strength_tiny"));
  const std::string file = dir.write("afile", "the user's");
  for (const std::string& args : {"specimen '" + deck + "' --output '" + file + "'",
                                  "emod '" + deck + "' --output '" + file + "'",
                                  "emod calibrate '" + deck + "' --output '" + file + "/sub'",
                                  "strength '" + strength + "' --output '" + file + "'"}) {
    const test::RunResult r = test::run_mixdem(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_NE(r.err.find("output.directory: '" + file + "' cannot hold the output folder"),
              std::string::npos)
        << r.err;
    EXPECT_EQ(test::slurp(file), "the user's");
  }
}

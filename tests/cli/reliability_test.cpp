// The CLI's reliability contract, class by class, on the commands that build without Kokkos:
// outputs that never clobber an input or a special file, one exit status for each kind of
// failure with and without --json (0 success, 2 bad input, 3 numerical failure of valid input),
// bounded sizes, and messages that name the option at fault.
#include "tests/support/run_mixdem.hpp"
#include "tests/support/text_edit.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/stat.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <sstream>
#include <string>
#include <vector>

namespace fs = std::filesystem;
using mixdem::test::run_mixdem;
using mixdem::test::RunResult;
using mixdem::test::slurp;
using mixdem::test::TempDir;

namespace {

std::string in(const std::string& relative) {
  return mixdem::test::source_path(relative);
}

const std::string appendix_c = std::string(MIXDEM_SOURCE_DIR) + "/inputs/design/appendix_c.toml";
const std::string trial = "25=100,19=95,12.5=80,9.5=70,4.75=45,2.36=30,1.18=20,0.6=14,0.3=10,"
                          "0.15=7,0.075=5";

// Exit 2, nothing on stdout, `message` in the first stderr line.
void expect_refused(const RunResult& r, const std::string& message, const std::string& args) {
  EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
  EXPECT_EQ(r.out, "") << args;
  EXPECT_NE(r.err.substr(0, r.err.find('\n')).find(message), std::string::npos) << args << "\n"
                                                                                << r.err;
}

} // namespace

TEST(ReliabilityCli, OutputEqualToAnInputIsRefusedAndTheInputKept) {
  TempDir dir("rel_same");
  const std::string deck = dir.write("d.toml", slurp(appendix_c));
  const std::string csv = dir.write(
      "m.csv", slurp(std::string(MIXDEM_SOURCE_DIR) + "/inputs/hirsch/synthetic_measured.csv"));
  fs::create_hard_link(deck, dir.file("link.toml"));
  for (const std::string& args : std::vector<std::string>{
           "design " + deck + " -o " + deck, "optimize " + deck + " -o " + deck,
           "design " + deck + " -o " + dir.file("link.toml"),
           "design " + deck + " -o " + dir.path() + "/../" +
               fs::path(dir.path()).filename().string() + "/d.toml",
           "hirsch --fit " + csv + " --save " + csv}) {
    const std::string before = slurp(args.find("hirsch") == 0 ? csv : deck);
    expect_refused(run_mixdem(args), "one of this run's input files", args);
    EXPECT_EQ(slurp(args.find("hirsch") == 0 ? csv : deck), before) << args;
  }
}

TEST(ReliabilityCli, EmptyValuesAreErrorsNotDefaults) {
  for (const std::string& args : std::vector<std::string>{
           "design " + in("inputs/design/appendix_c.toml") + " -o ''",
           "hirsch --fit " + in("inputs/hirsch/synthetic_measured.csv") + " --save ''",
           "vma --passing " + trial + " --fv ''", "design ''"})
    expect_refused(run_mixdem(args), "the value is empty ('')", args);
}

TEST(ReliabilityCli, DirectoriesAndSpecialFilesAsOutputs) {
  TempDir dir("rel_special");
  const std::string fifo = dir.file("pipe");
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  // A reader drains the FIFO while mixdem writes the report into it, in place.
  const std::string script = "cat '" + fifo + "' > '" + dir.file("got") + "' & '" + MIXDEM_BINARY +
                             "' design '" + appendix_c + "' -o '" + fifo +
                             "' > /dev/null 2>&1; s=$?; wait; exit $s";
  const int raw = std::system(("sh -c \"" + script + "\"").c_str());
  ASSERT_TRUE(WIFEXITED(raw));
  EXPECT_EQ(WEXITSTATUS(raw), 0);
  EXPECT_TRUE(fs::is_fifo(fifo)) << "the FIFO was replaced by a regular file";
  EXPECT_NE(slurp(dir.file("got")).find("\"mixdem_version\""), std::string::npos);
  expect_refused(run_mixdem("design '" + appendix_c + "' -o '" + dir.path() + "'"),
                 "is a directory", "-o DIR");
  // A symbolic link is followed: the target gets the report, the link stays a link.
  fs::create_symlink(dir.file("target.json"), dir.file("link.json"));
  EXPECT_EQ(run_mixdem("design '" + appendix_c + "' -o '" + dir.file("link.json") + "'").status, 0);
  EXPECT_TRUE(fs::is_symlink(dir.file("link.json")));
  EXPECT_NE(slurp(dir.file("target.json")).find("\"mixdem_version\""), std::string::npos);
}

TEST(ReliabilityCli, AFullStandardOutputIsAnError) {
  if (!fs::exists("/dev/full")) GTEST_SKIP() << "no /dev/full";
  for (const std::string& args : std::vector<std::string>{
           "design '" + appendix_c + "'", "--json design '" + appendix_c + "'", "--help"}) {
    TempDir dir("rel_full");
    const std::string cmd = "'" + std::string(MIXDEM_BINARY) + "' " + args + " > /dev/full 2> '" +
                            dir.file("err") + "'";
    const int raw = std::system(cmd.c_str());
    ASSERT_TRUE(WIFEXITED(raw));
    EXPECT_EQ(WEXITSTATUS(raw), 2) << args;
    EXPECT_NE(slurp(dir.file("err")).find("standard output"), std::string::npos) << args;
  }
}

TEST(ReliabilityCli, ADirectoryGivenAsAnInputIsNamedAsOne) {
  TempDir dir("rel_dir");
  const std::string d = "'" + dir.path() + "'";
  for (const std::string& args : std::vector<std::string>{
           "design " + d, "optimize " + d, "vma --passing " + trial + " --fv-file " + d,
           "hirsch --fit " + d, "flownumber --data " + d, "mastercurve --dsr " + d,
           "mastercurve --estar " + d, "fit-fv --database " + d, "compaction " + d,
           "clump populate " + d + " -o x", "hirsch --vma 17 --vfa 76 --gstar 2 --preset-file " + d,
           "clump make --views " + d + " " + d + " " + d + " --size 9.5mm -o " +
               dir.file("t.toml")})
    expect_refused(run_mixdem(args), "cannot open the file for reading: it is a directory", args);
}

TEST(ReliabilityCli, ExitStatusIsTheSameWithAndWithoutJson) {
  // Kvasnak's log-linear model overflows for a viscosity of 1000 Pa s: valid input, no number.
  const std::string kvasnak = "flownumber --model kvasnak --gyrations 100 --viscosity 1000 --vma "
                              "15 --passing-4.75 50 --passing-1.18 25 --passing-0.075 5";
  for (const std::string& args : std::vector<std::string>{kvasnak, "--json " + kvasnak}) {
    const RunResult r = run_mixdem(args);
    EXPECT_EQ(r.status, 3) << args << "\n" << r.out;
    EXPECT_EQ(r.out, "") << args;
    EXPECT_NE(r.err.find("numerical failure: result 'flow_number' is not a finite number"),
              std::string::npos)
        << r.err;
  }
}

TEST(ReliabilityCli, BadOptionValuesNameTheOptionAndTheLimits) {
  const std::string hirsch = "hirsch --vma 18.4 --vfa 78.3 ";
  const std::string witczak = "witczak --model 2006 --passing " + trial + " --va 7 --vbeff 11 ";
  const struct {
    std::string args, message;
  } cases[] = {
      {hirsch + "--gstar nan", "--gstar: value is not a finite number"},
      {hirsch + "--gstar 1 --save x.toml", "--save: writes the constants fitted by --fit"},
      {hirsch + "--gstar 1 --preset original --preset-file x.toml", "excludes"},
      {"hirsch --fit " + in("inputs/hirsch/synthetic_measured.csv") + " --vma 18",
       "--vma: evaluates one mix"},
      {witczak + "--gstar 100 --delta 60 --pg-grade 'PG 64-28' --temperature 21C --frequency 10Hz",
       "excludes"},
      {witczak + "--gstar 100 --delta 60 --a 10 --vts -3.5", "excludes"},
      {"witczak --model 1999 --passing " + trial +
           " --va 7 --vbeff 11 --gstar 100 --delta 60 --frequency 10Hz",
       "--gstar: the 1999 model takes the binder as --viscosity"},
      {witczak + "--viscosity 1e5 --frequency 10Hz", "--viscosity: the 2006 model"},
      {"witczak --model 2006 --passing " + trial + " --va 30 --vbeff 80 --gstar 100 --delta 60",
       "--vbeff: must be above 0 with Va + Vbeff below 100 % of the mix (the rest is aggregate), "
       "got Va 30 + Vbeff 80"},
      {"witczak --model 2006 --passing " + trial + " --va 101 --vbeff 8 --gstar 100 --delta 60",
       "--va: must lie in [0, 100) % of the mix, got 101"},
      {witczak + "--pg-grade 'PG 64-28' --temperature -300C --frequency 10Hz",
       "--temperature: -300 C is below absolute zero"},
      {"flownumber --model traffic --gstar '2 kPa' --passing-0.075 5 --gsb 2.65 --vma 4 "
       "--gyrations 100 --air-voids 4 --in-place-air-voids 7",
       "vma: VMA 4 % must exceed the design air voids 4 %"},
      {"clump library --seed -5 -o lib", "--seed: must not be negative, got -5"},
      {"clump make --views a.png b.png c.png --size '1e300 m' -o t.toml",
       "--size: '1e300 m' is outside the sieve sizes a clump can model (1 um to 1 m)"},
      {"clump library --size '0 mm' -o lib", "--size: '0 mm' is outside"},
      // burgers fit: --poisson only acts on the micro parameters; a malformed bare length.
      {"burgers fit " + in("inputs/mastercurve/table_9_3_estar.csv") +
           " --temperature 70F --poisson 0.3",
       "--poisson: applies to the micro parameters of eqs. (9.7a-d), which need --contact-length"},
      {"burgers fit " + in("inputs/mastercurve/table_9_3_estar.csv") +
           " --temperature 70F --contact-length .",
       "--contact-length"},
      {"burgers fit " + in("inputs/mastercurve/table_9_3_estar.csv") +
           " --temperature 70F --contact-length 1e400",
       "--contact-length"},
      {"burgers fit " + in("inputs/mastercurve/table_9_3_estar.csv") +
           " --temperature 70F --contact-length 4mm --poisson 0.7",
       "--poisson: must be in [0, 0.5], got 0.7"},
      {"clump make --views a.png b.png c.png --size 9.5mm -o t.toml --resolution 100000",
       "--resolution: must lie in [4, 200] voxels along the longest extent, got 100000"},
  };
  for (const auto& c : cases)
    expect_refused(run_mixdem(c.args), c.message, c.args);
}

TEST(ReliabilityCli, DesignDeckDomainChecks) {
  TempDir dir("rel_design");
  const std::string deck = slurp(appendix_c);
  const struct {
    std::string from, to, message;
  } cases[] = {
      {"pba = 1.0", "pba = 99",
       "volumetrics.pba: must lie in [0, 10] % of the aggregate mass, "
       "got 99"},
      {"traffic_million_esals = 10.0", "traffic_million_esals = 10.0\nvfa_min = 150",
       "criteria.vfa_min: must be a percentage in [0, 100], got 150"},
      {"traffic_million_esals = 10.0", "traffic_million_esals = 10.0\ndust_to_binder_max = -1",
       "criteria.dust_to_binder_max: must be a finite ratio >= 0, got -1"},
  };
  for (const auto& c : cases) {
    std::string text = deck;
    ASSERT_NE(text.find(c.from), std::string::npos) << c.from;
    text.replace(text.find(c.from), c.from.size(), c.to);
    const std::string file = dir.write("d.toml", text);
    expect_refused(run_mixdem("design '" + file + "'"), c.message, c.to);
  }
}

TEST(ReliabilityCli, FileSystemFaultsUseTheErrorFormat) {
  TempDir dir("rel_fs");
  const std::string file = dir.write("plain", "x");
  for (const std::string& args :
       std::vector<std::string>{"clump library --per-group 1 -o '" + file + "'",
                                "clump library --per-group 1 -o /proc/mixdem_no_such"}) {
    const RunResult r = run_mixdem(args);
    EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("mixdem: error: ", 0), 0u) << r.err;
    EXPECT_EQ(r.err.find("internal error"), std::string::npos) << r.err;
  }
}

#if defined(MIXDEM_WITH_DEM)
// measure printed -nan with exit 0 for these; each is now a bad input naming its option.
TEST(ReliabilityCli, MeasureRefusesWhatItCannotMeasure) {
  TempDir dir("rel_measure");
  const std::string p = dir.write("p.csv", "x,y,z,d\n0,0,0,0.01\n0.02,0,0,0.01\n");
  const std::string m = "measure --particles '" + p + "' ";
  const struct {
    std::string args, message;
  } cases[] = {
      {m + "--sphere 0,0,0,1e-300", "--sphere: measurement sphere radius 1e-300 m is too small"},
      {m + "--random -5 --radius 0.001", "--random: must lie in [0, 100000], got -5"},
      {m + "--random 2000000000 --radius 0.001", "--random: must lie in [0, 100000]"},
      {m + "--random 2 --radius 0", "--radius: measurement sphere radius must be positive"},
      {m + "--random 2 --radius 0.001 --seed -1", "--seed: must not be negative, got -1"},
      // An empty restart path used to start a fresh run.
      {"pack " + in("inputs/dem/packing_tiny.toml") + " --restart '' --quiet",
       "--restart: the value is empty ('')"},
  };
  for (const auto& c : cases)
    expect_refused(mixdem::test::run_mixdem(c.args, "OMP_PROC_BIND=false OMP_NUM_THREADS=1"),
                   c.message, c.args);
}
#endif

// Class 10: a cap is stated, not silent. --spheres above what adds volume at the resolution is
// capped with a warning naming both numbers; the template holds the capped count.
TEST(ReliabilityCli, CappedSphereCountIsAStatedWarning) {
  TempDir dir("rel_cap");
  const std::string views = in("inputs/clumps/views/ai450-525_1_front.png") + " " +
                            in("inputs/clumps/views/ai450-525_1_side.png") + " " +
                            in("inputs/clumps/views/ai450-525_1_top.png");
  const RunResult r = run_mixdem("clump make --size 9.5mm --resolution 12 --spheres 100000 -o " +
                                 dir.file("c.toml") + " --json --views " + views);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("mixdem: warning: --spheres 100000: only "), std::string::npos) << r.err;
  const int spheres = mixdem::test::parse_json(r.out)["spheres"].get<int>();
  EXPECT_LT(spheres, 100000);
  EXPECT_NE(r.err.find("the template has " + std::to_string(spheres)), std::string::npos) << r.err;
}

namespace {

// The subcommands `mixdem <path> --help` lists: the names that start its "Subcommands:" lines.
std::vector<std::string> subcommands_of(const std::string& path) {
  const RunResult r = run_mixdem(path + " --help");
  std::vector<std::string> names;
  const std::string header = "Subcommands:\n";
  const std::size_t at = r.out.find(header);
  if (at == std::string::npos) return names;
  std::istringstream in(r.out.substr(at + header.size()));
  for (std::string line; std::getline(in, line);)
    if (line.size() > 2 && line.compare(0, 2, "  ") == 0 && line[2] != ' ')
      names.push_back(line.substr(2, line.find(' ', 2) - 2));
    else if (!line.empty() && line[0] != ' ')
      break;
  return names;
}

} // namespace

// CLI11's own parse errors take the project's one-line form for every subcommand (nested ones
// included), with exit 2 and nothing on stdout, with and without --json.
TEST(ReliabilityCli, ParseErrorsAreOneLineForEverySubcommand) {
  std::vector<std::string> paths = subcommands_of("");
  ASSERT_GE(paths.size(), 15u); // design ... sweep; a help layout change must not pass silently
  for (std::size_t i = 0; i < paths.size(); ++i)
    for (const std::string& sub : subcommands_of(paths[i]))
      paths.push_back(paths[i] + " " + sub);
  EXPECT_NE(std::find(paths.begin(), paths.end(), "burgers fit"), paths.end());
  for (const std::string& path : paths)
    for (const char* json : {"", " --json"}) {
      const RunResult r = run_mixdem(path + " --no-such-option" + json);
      EXPECT_EQ(r.status, 2) << path << json << "\n" << r.err;
      EXPECT_EQ(r.out, "") << path;
      EXPECT_EQ(mixdem::test::occurrences(r.err, "\n"), 1u) << path << "\n" << r.err;
      EXPECT_EQ(r.err.rfind("mixdem: error: " + path + ": ", 0), 0u) << r.err;
      const std::string tail = "(see mixdem " + path + " --help)\n";
      EXPECT_TRUE(r.err.size() > tail.size() &&
                  r.err.compare(r.err.size() - tail.size(), tail.size(), tail) == 0)
          << r.err;
    }
}

TEST(ReliabilityCli, ParseErrorsNameTheOptionAndTheValue) {
  const struct {
    std::string args, line;
  } cases[] = {
      {"--no-such-option",
       "mixdem: error: The following argument was not expected: --no-such-option (see mixdem "
       "--help)\n"},
      {"vma --passing",
       "mixdem: error: vma: --passing: 1 required TEXT missing (see mixdem vma --help)\n"},
      {"hirsch --vma x",
       "mixdem: error: hirsch: Could not convert: --vma = x (see mixdem hirsch --help)\n"},
      {"vma --passing " + trial + " --bogus --other",
       "mixdem: error: vma: The following arguments were not expected: --other --bogus (see "
       "mixdem vma --help)\n"},
      {"clump make --resolution 1.5 --size 9.5mm",
       "mixdem: error: clump make: Could not convert: --resolution = 1.5 (see mixdem clump make "
       "--help)\n"},
  };
  for (const auto& c : cases) {
    const RunResult r = run_mixdem(c.args);
    EXPECT_EQ(r.status, 2) << c.args;
    EXPECT_EQ(r.err, c.line) << c.args;
  }
  EXPECT_EQ(run_mixdem("design --help").status, 0); // help is not an error
}

// Values of the newer commands' options out of their domain, and output stems whose folder is
// missing: refused before anything runs, on one line.
TEST(ReliabilityCli, NewerCommandsBoundTheirOptions) {
  TempDir dir("rel_newer");
  const std::string t93 = in("inputs/mastercurve/table_9_3_estar.csv");
  const std::string sweep = in("inputs/sweeps/design_gradation.toml");
  const struct {
    std::string args, message;
  } cases[] = {
      {"burgers fit " + t93 + " --temperature 70F --at 1e300",
       "--at: frequencies must lie in (0, 1000] Hz, got 1e+300"},
      {"burgers fit " + t93 + " --temperature 70F --calibration-frequency 1e300",
       "--calibration-frequency: must lie in (0, 1000] Hz"},
      {"sweep " + sweep + " --output " + dir.file("s") + " --jobs 100000",
       "--jobs: must be between 1 and 1024, got 100000"},
      {"rut " + in("inputs/rutting/g1.toml") + " -o " + dir.file("none/g1"),
       "--output: '" + dir.file("none") + "' is not a folder"},
  };
  for (const auto& c : cases) {
    const RunResult r = run_mixdem(c.args);
    expect_refused(r, c.message, c.args);
    EXPECT_EQ(mixdem::test::occurrences(r.err, "\n"), 1u) << r.err;
  }
  EXPECT_FALSE(fs::exists(dir.file("s")));
  EXPECT_FALSE(fs::exists(dir.file("none")));
}

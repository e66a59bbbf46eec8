#pragma once
// The sweep deck (inputs/sweeps/*.toml): which mixdem command runs each case, the base deck it
// changes, the axes, how cases are drawn (full factorial or Latin hypercube) and which numbers of
// the command's --json output become the results columns. Every check runs here, before any case:
// a key the base deck lacks, a range with no values, an empty hypercube are InputErrors.
#include "host/sweep/axis.hpp"

#include <toml++/toml.h>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mixdem::sweep {

// A results column taken from each case's JSON output, by JSON pointer (RFC 6901).
struct Metric {
  std::string name;
  std::string pointer; // "/vma_percent", "/modulus/0/e_star_mpa"
};

enum class Plan { factorial, latin_hypercube, one_at_a_time };
enum class Engine { cases, vectorised };

// The vectorised mix-design sweep: |E*| at one (T, f), a table only up to a size.
struct VectorisedSettings {
  double temperature_k = 294.26; // 70 F, the Table 6-2 temperature nearest the AMPT 21.1 C
  double frequency_hz = 10.0;
  std::size_t table_limit = 100000; // results.csv of every case only up to this many cases
};

struct SweepDeck {
  std::string file, text, title;
  // The mixdem subcommand run on each case deck, or several run in turn on it (`command =
  // ["emod", "strength"]`: both tests on the case's deck); then each metric's pointer starts with
  // the command whose output it reads ("/strength/results/0/peak_stress_kpa").
  std::vector<std::string> commands;
  std::filesystem::path base_file; // as resolved (relative to the sweep deck)
  toml::table base;                // the base deck as parsed
  Plan plan = Plan::factorial;
  std::size_t samples = 0; // Latin hypercube
  std::uint64_t seed = 0;
  Engine engine = Engine::cases;
  bool plots = true; // response plots in DIR/plots/
  VectorisedSettings vectorised;
  std::vector<Axis> axes;
  std::vector<Metric> metrics;
};

// `deck_commands`: the subcommands of this build that take a deck (design, optimize, pack, ...).
SweepDeck load_sweep_deck(const std::string& path, const std::vector<std::string>& deck_commands);
SweepDeck parse_sweep_deck(const std::string& text, const std::string& name,
                           const std::vector<std::string>& deck_commands);

// The cases of the deck's plan, one value per axis each.
std::vector<std::vector<AxisValue>> plan_cases(const SweepDeck& deck);

} // namespace mixdem::sweep

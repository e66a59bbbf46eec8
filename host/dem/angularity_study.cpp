// The angularity packing study (seed 9.3: more angular aggregates pack looser at the same
// friction): one gravity packing per AI group and placement seed, the same gradation and limits.
// A run whose folder holds a finished record of the same deck (the same TOML; comments aside),
// group and seed is not run again, so an interrupted study resumes where it stopped.
#include "host/dem/angularity_summary.hpp"
#include "host/dem/pack_run.hpp"
#include "host/io/atomic_file.hpp"
#include "host/shape/library.hpp"
#include "math/error.hpp"
#include "mixdem_version.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <filesystem>
#include <fstream>

namespace mixdem::dem {

namespace {

namespace fs = std::filesystem;

nlohmann::json run_row(const nlohmann::json& j, const std::string& group, std::uint64_t seed,
                       const std::string& directory) {
  return {{"group", group},
          {"seed", seed},
          {"clump_angularity_index", j["clump_angularity_index"]},
          {"clumps", j.value("clumps", 0)},
          {"pebbles", j["balls"]},
          {"bed_height_m", j["bed_height_m"]},
          {"bulk_porosity", j["bulk_porosity"]},
          {"core_porosity", j.value("core_porosity", 1.0)},
          {"sphere_porosity", j.contains("mean_porosity") ? j["mean_porosity"] : nullptr},
          {"measurement_spheres", j["measurement_spheres"].size()},
          {"body_coordination_number", j.value("body_coordination_number", 0.0)},
          {"pebble_coordination_number", j["coordination_number"]},
          {"mean_contact_force_n", j["mean_contact_force_n"]},
          {"floor_force_n", j["floor_force_n"]},
          {"weight_n", j["weight_n"]},
          {"cycles", j["cycles"]},
          {"stop_reason", j["stop_reason"]},
          {"unbalanced_ratio", j["unbalanced_ratio"]},
          {"particle_steps_per_s", j["particle_steps_per_s"]},
          {"timings", j["timings"]},
          {"directory", directory}};
}

// Whether a record's deck says what this deck says: the same TOML, comments and layout aside (a
// comment edit does not make finished runs run again).
bool same_deck(const std::string& recorded, const std::string& text) {
  if (recorded == text) return true;
  try {
    return toml::parse(recorded) == toml::parse(text);
  } catch (const toml::parse_error&) {
    return false;
  }
}

// The finished record of this run in its folder, or null.
nlohmann::json finished_run(const fs::path& record, const PackDeck& deck, const std::string& group,
                            std::uint64_t seed) {
  std::ifstream in(record);
  if (!in) return nullptr;
  const nlohmann::json j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !same_deck(j.value("deck", ""), deck.text) || !j.contains("row"))
    return nullptr;
  const nlohmann::json& row = j["row"];
  if (row.value("group", "") != group || row.value("seed", std::uint64_t{0}) != seed)
    return nullptr;
  return row;
}

std::string run_line(const nlohmann::json& row) {
  const auto number = [&](const char* k) {
    return row[k].is_number() ? row[k].get<double>() : -1.0;
  };
  return fmt::format(
      "{:<10} {:>6} {:>7} {:>8} {:>10.4f} {:>8.4f} {:>8.4f} {:>8.4f} {:>8.3f} "
      "{:>10.3f} {:>10.3g} {:>10.2e} {:>12}\n",
      row["group"].get<std::string>(), row["seed"].get<std::uint64_t>(), row["clumps"].get<long>(),
      row["pebbles"].get<long>(), row["bed_height_m"].get<double>(),
      row["bulk_porosity"].get<double>(), row["core_porosity"].get<double>(),
      number("sphere_porosity"), row["body_coordination_number"].get<double>(),
      row["pebble_coordination_number"].get<double>(), number("mean_contact_force_n"),
      number("unbalanced_ratio"), row["stop_reason"].get<std::string>());
}

} // namespace

PackResult run_angularity_study(const PackDeck& deck, const PackRunOptions& options) {
  if (options.restart)
    throw InputError("restart", "an each_group study runs several packings; restart one of them "
                                "from its own folder's deck instead");
  const fs::path dir = pack_output_directory(deck, options);
  const std::vector<std::uint64_t> seeds = deck.clumps->study_seeds.empty()
                                               ? std::vector{deck.clumps->population.seed}
                                               : deck.clumps->study_seeds;
  nlohmann::json runs = nlohmann::json::array();
  std::string table = fmt::format(
      "{:<10} {:>6} {:>7} {:>8} {:>10} {:>8} {:>8} {:>8} {:>8} {:>10} {:>10} {:>10} {:>12}\n",
      "AI group", "seed", "clumps", "pebbles", "bed h [m]", "bulk n", "core n", "sphere n",
      "CN body", "CN pebble", "force [N]", "unbalanced", "stopped by");
  std::string reports;
  for (std::size_t g = 0; g < shape::ai_groups.size(); ++g) {
    bool present = false;
    for (const shape::LibraryTemplate& t : deck.clumps->templates)
      present = present || t.group == static_cast<int>(g);
    if (!present) continue;
    const std::string group = shape::ai_groups[g].name;
    for (const std::uint64_t seed : seeds) {
      PackDeck one = deck;
      one.clumps->each_group = false;
      one.clumps->population.seed = seed;
      one.clumps->population.group_proportions.fill(0.0);
      one.clumps->population.group_proportions[g] = 1.0;
      PackRunOptions o = options;
      std::string name = group.front() == '>' ? "over" + group.substr(1) : group;
      if (!deck.clumps->study_seeds.empty()) name += "_s" + std::to_string(seed);
      o.output_directory = (dir / ("ai" + name)).string();
      const fs::path record = fs::path(o.output_directory) / "study_run.json";
      nlohmann::json row = finished_run(record, deck, group, seed);
      if (row.is_null()) {
        const PackResult r = run_pack(one, o);
        row = run_row(r.results, group, seed, o.output_directory);
        io::write_file_atomically(record.string(),
                                  nlohmann::json{{"deck", deck.text}, {"row", row}}.dump(2) + "\n");
        reports += r.report;
      } else {
        reports += fmt::format("{} seed {}: finished earlier in {}, not run again\n", group, seed,
                               o.output_directory);
      }
      table += run_line(row);
      runs.push_back(row);
    }
  }
  const nlohmann::json summary = summarise_angularity_groups(runs);
  write_angularity_plot(runs, summary, dir / "porosity_vs_ai");
  nlohmann::json j;
  j["mixdem_version"] = version_string;
  j["deck_file"] = deck.file;
  j["deck"] = deck.text;
  j["title"] = deck.title;
  j["groups"] = runs;
  j["summary"] = summary;
  j["plot"] = (dir / "porosity_vs_ai.svg").string();
  io::write_file_atomically((dir / "results.json").string(), j.dump(2) + "\n");
  PackResult out;
  out.results = j;
  out.report = reports + "\n" + (deck.title.empty() ? "" : deck.title + "\n") + table +
               "bulk n: union volume of the clumps over box area x bed height (top pebble); core "
               "n: uncovered fraction of a 100^3 point lattice in the lower 3/4 of the bed; "
               "sphere n: mean over the [measure] spheres (pebble unions); CN body: touching "
               "clumps per clump; CN pebble: contacts per pebble; force: mean normal contact "
               "force\n\n" +
               angularity_summary_table(summary) + "plot: " + j["plot"].get<std::string>() + "\n";
  return out;
}

} // namespace mixdem::dem

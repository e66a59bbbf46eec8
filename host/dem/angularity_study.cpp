// The angularity packing study (seed 9.3: more angular aggregates pack looser at the same
// friction): one gravity packing per AI group, same gradation, placement seed and limits.
#include "host/dem/pack_run.hpp"
#include "host/io/atomic_file.hpp"
#include "host/shape/library.hpp"
#include "math/error.hpp"
#include "mixdem_version.hpp"

#include <fmt/format.h>

#include <filesystem>

namespace mixdem::dem {

PackResult run_angularity_study(const PackDeck& deck, const PackRunOptions& options) {
  if (options.restart)
    throw InputError("restart", "an each_group study runs several packings; restart one of them "
                                "from its own folder's deck instead");
  namespace fs = std::filesystem;
  const fs::path dir = pack_output_directory(deck, options);
  nlohmann::json groups = nlohmann::json::array();
  std::string table =
      fmt::format("{:<10} {:>7} {:>8} {:>10} {:>8} {:>8} {:>8} {:>10} {:>10} {:>12}\n", "AI group",
                  "clumps", "pebbles", "bed h [m]", "bulk n", "core n", "CN body", "CN pebble",
                  "unbalanced", "stopped by");
  std::string reports;
  for (std::size_t g = 0; g < shape::ai_groups.size(); ++g) {
    bool present = false;
    for (const shape::LibraryTemplate& t : deck.clumps->templates)
      present = present || t.group == static_cast<int>(g);
    if (!present) continue;
    PackDeck one = deck;
    one.clumps->each_group = false;
    one.clumps->population.group_proportions.fill(0.0);
    one.clumps->population.group_proportions[g] = 1.0;
    PackRunOptions o = options;
    std::string name = shape::ai_groups[g].name;
    if (name.front() == '>') name = "over" + name.substr(1);
    o.output_directory = (dir / ("ai" + name)).string();
    const PackResult r = run_pack(one, o);
    const nlohmann::json& j = r.results;
    groups.push_back({{"group", shape::ai_groups[g].name},
                      {"clumps", j.value("clumps", 0)},
                      {"pebbles", j["balls"]},
                      {"bed_height_m", j["bed_height_m"]},
                      {"bulk_porosity", j["bulk_porosity"]},
                      {"core_porosity", j.value("core_porosity", 1.0)},
                      {"body_coordination_number", j.value("body_coordination_number", 0.0)},
                      {"pebble_coordination_number", j["coordination_number"]},
                      {"floor_force_n", j["floor_force_n"]},
                      {"weight_n", j["weight_n"]},
                      {"cycles", j["cycles"]},
                      {"stop_reason", j["stop_reason"]},
                      {"unbalanced_ratio", j["unbalanced_ratio"]},
                      {"particle_steps_per_s", j["particle_steps_per_s"]},
                      {"directory", o.output_directory}});
    const nlohmann::json& row = groups.back();
    const double unbalanced =
        row["unbalanced_ratio"].is_number() ? row["unbalanced_ratio"].get<double>() : -1.0;
    table += fmt::format(
        "{:<10} {:>7} {:>8} {:>10.4f} {:>8.4f} {:>8.4f} {:>8.3f} {:>10.3f} {:>10.2e} {:>12}\n",
        shape::ai_groups[g].name, row["clumps"].get<long>(), row["pebbles"].get<long>(),
        row["bed_height_m"].get<double>(), row["bulk_porosity"].get<double>(),
        row["core_porosity"].get<double>(), row["body_coordination_number"].get<double>(),
        row["pebble_coordination_number"].get<double>(), unbalanced,
        row["stop_reason"].get<std::string>());
    reports += r.report;
  }
  nlohmann::json j;
  j["mixdem_version"] = version_string;
  j["deck_file"] = deck.file;
  j["deck"] = deck.text;
  j["title"] = deck.title;
  j["groups"] = groups;
  io::write_file_atomically((dir / "results.json").string(), j.dump(2) + "\n");
  PackResult out;
  out.results = j;
  out.report = reports + "\n" + (deck.title.empty() ? "" : deck.title + "\n") + table +
               "bulk n: union volume of the clumps over box area x bed height (top pebble); core "
               "n: uncovered fraction of a 100^3 point lattice in the lower 3/4 of the bed; CN "
               "body: touching clumps per clump; CN pebble: contacts per pebble\n";
  return out;
}

} // namespace mixdem::dem

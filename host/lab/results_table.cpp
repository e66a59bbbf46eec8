#include "host/lab/results_table.hpp"

#include "host/io/atomic_file.hpp"
#include "mixdem_version.hpp"

#include <cmath>
#include <fstream>

namespace mixdem::lab {

namespace {

// The "results" list of an earlier run's results file, or an empty list.
nlohmann::json completed_results(const std::filesystem::path& results_file) {
  if (std::filesystem::exists(results_file)) {
    std::ifstream in(results_file);
    const nlohmann::json old = nlohmann::json::parse(in, nullptr, false);
    if (!old.is_discarded() && old.contains("results") && old["results"].is_array())
      return old["results"];
  }
  return nlohmann::json::array();
}

} // namespace

ResultsTable::ResultsTable(const std::filesystem::path& dir, const SpecimenDeck& deck,
                           const std::filesystem::path& specimen_checkpoint, Csv csv)
    : m_dir(dir), m_csv(csv) {
  m_json["mixdem_version"] = version_string;
  m_json["deck_file"] = deck.file;
  m_json["deck"] = deck.text;
  m_json["specimen_checkpoint"] = specimen_checkpoint.string();
  m_json["results"] = completed_results(dir / "results.json");
}

bool ResultsTable::has(double temperature_f, const char* key, double value) const {
  for (const nlohmann::json& r : m_json["results"])
    if (std::fabs(r["temperature_f"].get<double>() - temperature_f) < 0.01 &&
        std::fabs(r[key].get<double>() - value) < 1e-9 * std::fabs(value))
      return true;
  return false;
}

void ResultsTable::add(nlohmann::json row) {
  m_json["results"].push_back(std::move(row));
  write();
}

void ResultsTable::write() const {
  io::write_file_atomically((m_dir / "results.json").string(), m_json.dump(2) + "\n");
  io::write_file_atomically((m_dir / "results.csv").string(), m_csv(m_json["results"]));
}

} // namespace mixdem::lab

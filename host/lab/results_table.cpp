#include "host/lab/results_table.hpp"

#include "host/io/atomic_file.hpp"
#include "host/io/earlier_run.hpp"
#include "mixdem_version.hpp"

#include <cmath>
#include <fstream>

namespace mixdem::lab {

namespace {

// The earlier run's results file, or null when there is none or it does not parse.
nlohmann::json earlier_results(const std::filesystem::path& results_file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(results_file, ec)) return nullptr;
  std::ifstream in(results_file);
  nlohmann::json old = nlohmann::json::parse(in, nullptr, false);
  return old.is_discarded() ? nlohmann::json() : old;
}

bool same_test(const nlohmann::json& old, const LabTest& test, const std::string& fingerprint) {
  return old.is_object() && old.value("test", "") == test.name &&
         old.value("test_fingerprint", "") == fingerprint && old.contains("results") &&
         old["results"].is_array();
}

} // namespace

ResultsTable::ResultsTable(const std::filesystem::path& dir, const SpecimenDeck& deck,
                           const std::filesystem::path& specimen_checkpoint, Csv csv,
                           const LabTest& test, const std::string& fingerprint)
    : m_dir(dir), m_csv(csv) {
  m_json["mixdem_version"] = version_string;
  m_json["test"] = test.name;
  m_json["deck_file"] = deck.file;
  m_json["deck"] = deck.text;
  m_json["test_fingerprint"] = fingerprint;
  m_json["specimen_checkpoint"] = specimen_checkpoint.string();
  const nlohmann::json old = earlier_results(dir / "results.json");
  std::size_t set_aside = 0;
  if (same_test(old, test, fingerprint)) {
    m_json["results"] = old["results"];
  } else {
    m_json["results"] = nlohmann::json::array();
    set_aside = io::set_aside_earlier_run(dir, test.is_output, {}, "output.directory");
    io::note_set_aside(set_aside, dir);
  }
  m_json["earlier_run_files_set_aside"] = set_aside;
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

// The CSV first: results.json is the table a resumed run reads, so once it holds a condition the
// CSV does too, whenever a signal stops the run.
void ResultsTable::write() const {
  io::write_file_atomically((m_dir / "results.csv").string(), m_csv(m_json["results"]));
  io::write_file_atomically((m_dir / "results.json").string(), m_json.dump(2) + "\n");
}

} // namespace mixdem::lab

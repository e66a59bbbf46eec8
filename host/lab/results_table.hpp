#pragma once
// The results of a lab test over its conditions (`mixdem emod`, `mixdem strength`):
// <dir>/results.json (the run's provenance and "results", one object per condition) and
// <dir>/results.csv, rewritten after every condition so that a stopped run keeps what it
// completed. The rows of an earlier run of the same test and fingerprint (test_fingerprint.hpp)
// are kept and its conditions skipped (a resume); any other earlier run's outputs of this test
// are first moved to <dir>/previous/ (host/io/earlier_run.hpp), so that a run that faults leaves
// none of them beside its own.
#include "host/lab/specimen_deck.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace mixdem::lab {

// A kind of lab test: its name in results.json ("test") and the names of the files it writes in
// its folder (results.json and results.csv among them).
struct LabTest {
  const char* name;
  bool (*is_output)(const std::string& file_name);
};

class ResultsTable {
public:
  using Csv = std::string (*)(const nlohmann::json& results);
  ResultsTable(const std::filesystem::path& dir, const SpecimenDeck& deck,
               const std::filesystem::path& specimen_checkpoint, Csv csv, const LabTest& test,
               const std::string& fingerprint);
  // Whether a row holds this temperature (within 0.01 F) and `key` = `value` (within 1e-9).
  bool has(double temperature_f, const char* key, double value) const;
  void add(nlohmann::json row); // then writes both files
  void write() const;
  const nlohmann::json& json() const { return m_json; }

private:
  std::filesystem::path m_dir;
  Csv m_csv;
  nlohmann::json m_json;
};

} // namespace mixdem::lab

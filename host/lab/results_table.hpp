#pragma once
// The results of a lab test over its conditions (`mixdem emod`, `mixdem strength`):
// <dir>/results.json (the run's provenance and "results", one object per condition) and
// <dir>/results.csv, rewritten after every condition so that a stopped run keeps what it
// completed; the rows of an earlier run are kept, and its conditions skipped.
#include "host/lab/specimen_deck.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace mixdem::lab {

class ResultsTable {
public:
  using Csv = std::string (*)(const nlohmann::json& results);
  ResultsTable(const std::filesystem::path& dir, const SpecimenDeck& deck,
               const std::filesystem::path& specimen_checkpoint, Csv csv);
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

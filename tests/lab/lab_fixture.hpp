#pragma once
// The tiny specimen deck of tests/lab/data with its library and data paths made absolute and keys
// replaced, written into a scratch folder.
#include "tests/support/run_mixdem.hpp"
#include "tests/support/text_edit.hpp"

#include <fstream>
#include <string>

namespace mixdem::test {

inline std::string tiny_deck_text() {
  const std::string dir = std::string(MIXDEM_SOURCE_DIR);
  const std::string text =
      regex_replaced(slurp(dir + "/tests/lab/data/emod_tiny.toml"), "library = \"[^\"]*\"",
                     "library = \"" + dir + "/inputs/clumps/library.toml\"");
  return regex_replaced(text, "calibration_data = \"[^\"]*\"",
                        "calibration_data = \"" + dir +
                            "/inputs/mastercurve/table_9_3_estar.csv\"");
}

// Writes `text` to <dir>/deck.toml and returns the path.
inline std::string write_deck(const TempDir& dir, const std::string& text) {
  const std::string path = dir.path() + "/deck.toml";
  std::ofstream(path) << text;
  return path;
}

} // namespace mixdem::test

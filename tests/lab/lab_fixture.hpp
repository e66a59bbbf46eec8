#pragma once
// The tiny specimen deck of tests/lab/data with its library and data paths made absolute and keys
// replaced, written into a scratch folder.
#include "tests/support/run_mixdem.hpp"
#include "tests/support/text_edit.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace mixdem::test {

// `name`: emod_tiny (the dynamic modulus deck) or strength_tiny.
inline std::string tiny_deck_text(const std::string& name = "emod_tiny") {
  const std::string dir = std::string(MIXDEM_SOURCE_DIR);
  const std::string text =
      regex_replaced(slurp(dir + "/tests/lab/data/" + name + ".toml"), "library = \"[^\"]*\"",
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

// `mixdem args` exits 2 naming `key`, with nothing written to `out`.
inline void expect_refused(const std::string& args, const std::string& key,
                           const std::string& out) {
  const RunResult r = run_mixdem(args);
  EXPECT_EQ(r.status, 2) << args << "\n" << r.err;
  EXPECT_NE(r.err.find(key), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out)) << out;
}

} // namespace mixdem::test

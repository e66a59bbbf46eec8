#pragma once
// What the fv-dem CLI tests share: the program on one thread (bit-identical beds) and a deck edit
// that must change the deck.
#include "tests/support/run_mixdem.hpp"
#include "tests/support/text_edit.hpp"

#include <gtest/gtest.h>

#include <string>

namespace mixdem::test {

inline RunResult run_fv_mixdem(const std::string& args) {
  return run_mixdem(args, "OMP_PROC_BIND=false OMP_NUM_THREADS=1");
}

// `text` with `pattern` (a regex) replaced; a pattern that matches nothing fails the test.
inline std::string replaced(const std::string& text, const std::string& pattern,
                            const std::string& with) {
  const std::string out = regex_replaced(text, pattern, with);
  EXPECT_NE(out, text) << pattern;
  return out;
}

} // namespace mixdem::test

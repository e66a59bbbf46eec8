#include "host/lab/specimen_fingerprint.hpp"

#include <toml++/toml.h>

#include <sstream>

namespace mixdem::lab {

std::string specimen_fingerprint(const std::string& deck_text) {
  toml::table t = toml::parse(deck_text); // the deck was read already: it parses
  for (const char* test_only : {"emod", "strength", "output", "title"})
    t.erase(test_only);
  std::ostringstream out;
  out << t;
  return out.str();
}

} // namespace mixdem::lab

#include "host/lab/test_fingerprint.hpp"

#include "mixdesign/text_file.hpp"

#include <toml++/toml.h>

#include <sstream>

namespace mixdem::lab {

std::string test_fingerprint(const std::string& deck_text, const std::string& parameters_file) {
  toml::table t = toml::parse(deck_text); // the deck was read already: it parses
  for (const char* not_the_test : {"output", "title"})
    t.erase(not_the_test);
  if (toml::table* e = t["emod"].as_table()) {
    e->erase("frequencies");
    e->erase("parameters"); // its path; the content follows
  }
  if (toml::table* s = t["strength"].as_table()) s->erase("rates");
  std::ostringstream out;
  out << t;
  if (!parameters_file.empty())
    out << "\n[parameters file]\n" << mix::read_text_file(parameters_file);
  return out.str();
}

} // namespace mixdem::lab

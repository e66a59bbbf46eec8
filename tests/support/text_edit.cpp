#include "tests/support/text_edit.hpp"

#include <nlohmann/json.hpp>

#include <regex>

namespace mixdem::test {

std::string regex_replaced(const std::string& text, const std::string& pattern,
                           const std::string& with) {
  return std::regex_replace(text, std::regex(pattern), with);
}

nlohmann::json parse_json(const std::string& text) {
  return nlohmann::json::parse(text);
}

} // namespace mixdem::test

#include "host/cli/dem/quantity_list.hpp"

#include "math/error.hpp"

#include <sstream>

namespace mixdem::cli {

std::vector<double> quantity_list(const std::string& text, math::units::Dimension dim,
                                  const std::string& key) {
  std::vector<double> out;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ','))
    out.push_back(math::units::parse_quantity(item, dim, key));
  if (out.empty()) throw InputError(key, "expected a value or a comma-separated list");
  return out;
}

} // namespace mixdem::cli

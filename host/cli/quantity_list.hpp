#pragma once
// Comma-separated quantities on the command line, each with its unit ("70F,100F", "10Hz, 0.1Hz").
#include "math/units.hpp"

#include <string>
#include <vector>

namespace mixdem::cli {

// SI values; InputError naming `key` for an item without a unit or an empty list.
std::vector<double> quantity_list(const std::string& text, math::units::Dimension dim,
                                  const std::string& key);

} // namespace mixdem::cli

#pragma once
// Comma-separated command-line lists of quantities ("70F,100F", "10Hz, 0.1Hz", "10,100"), as the
// lab commands' condition options take them.
#include "math/units.hpp"

#include <string>
#include <vector>

namespace mixdem::cli {

// Each item with its unit (a bare number for Dimensionless); InputError naming `key` otherwise.
std::vector<double> quantity_list(const std::string& text, math::units::Dimension dim,
                                  const std::string& key);

} // namespace mixdem::cli

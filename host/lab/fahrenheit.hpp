#pragma once
// Temperatures in the lab's results and messages: degrees Fahrenheit, as the user wrote them.
#include "math/units.hpp"

#include <cmath>

namespace mixdem::lab {

// `kelvin` in F rounded to 1e-6 F: a deck's 100 F read into kelvin comes back as
// 99.99999999999999 F (round-off of 1e-14 F), and the rounding returns the value written while
// keeping six decimals of any temperature a user may give.
inline double fahrenheit(double kelvin) {
  return std::round(math::units::c_to_f(math::units::k_to_c(kelvin)) * 1e6) / 1e6;
}

} // namespace mixdem::lab

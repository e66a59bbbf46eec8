#include "host/lab/lab_temperature.hpp"

#include "math/units.hpp"

#include <fmt/format.h>

namespace mixdem::lab {

double lab_temperature(const io::DeckTable& t) {
  const double k = t.quantity("temperature", math::units::Dimension::Temperature);
  if (!(k >= 223.15 && k <= 373.15))
    throw t.error("temperature", fmt::format("'{}' is outside the range of asphalt tests, "
                                             "[-50, 100] C ([-58, 212] F)",
                                             t.string("temperature")));
  return k;
}

} // namespace mixdem::lab

#include "host/lab/fahrenheit.hpp"

#include "math/units.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace mixdem {

using math::units::Dimension;
using math::units::parse_quantity;

// A deck's or a command line's temperature comes back in the results as written: 100 F read
// into kelvin and converted back without rounding is 99.99999999999999.
TEST(Fahrenheit, GivesBackTheTemperatureAsWritten) {
  for (const char* t : {"100 F", "70F", "130 F", "14 F", "40 F", "-4 F"}) {
    const double written = std::stod(t);
    EXPECT_EQ(lab::fahrenheit(parse_quantity(t, Dimension::Temperature, "k")), written) << t;
    EXPECT_EQ(nlohmann::json(lab::fahrenheit(parse_quantity(t, Dimension::Temperature, "k"))),
              nlohmann::json(written))
        << t;
  }
  // Celsius and kelvin inputs: 37.8 C = 100.04 F; 300 K = 80.33 F (c_to_f by hand).
  EXPECT_EQ(lab::fahrenheit(parse_quantity("37.8 C", Dimension::Temperature, "k")), 100.04);
  EXPECT_NEAR(lab::fahrenheit(300.0), (300.0 - 273.15) * 1.8 + 32.0, 5e-7);
  // Six decimals are kept.
  EXPECT_EQ(lab::fahrenheit(parse_quantity("77.123456 F", Dimension::Temperature, "k")), 77.123456);
}

} // namespace mixdem

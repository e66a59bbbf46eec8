#pragma once
// The temperature of a mastic table ([[emod.temperature]], [[strength.temperature]]).
#include "host/io/deck.hpp"

namespace mixdem::lab {

// `temperature` of `t` in K; InputError quoting the value as written when it lies outside the
// range asphalt is tested in, -50 C to 100 C (binder grades span -46 C to 82 C, the AMPT grid
// 4.4 C to 54.4 C): a Burger's body fitted at one temperature means nothing at 1e300 F.
double lab_temperature(const io::DeckTable& t);

} // namespace mixdem::lab

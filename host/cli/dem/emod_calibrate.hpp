#pragma once
// `mixdem emod calibrate deck.toml`, the calibrate subcommand of `mixdem emod`.
#include "host/cli/command.hpp"

namespace mixdem::cli {

Command register_emod_calibrate(Subcommand emod);

} // namespace mixdem::cli

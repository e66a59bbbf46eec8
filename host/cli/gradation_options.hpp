#pragma once
// The gradation options the mix calculators share: --passing (required) and --nmps.
#include "host/cli/command.hpp"
#include "mixdesign/gradation.hpp"

#include <optional>
#include <string>

namespace mixdem::cli {

struct GradationOptions {
  std::string passing;
  double nmps_mm = 0.0;
  std::optional<Option> nmps;

  mix::Gradation gradation() const { return mix::parse_passing_list(passing, "--passing"); }
  std::optional<double> nmps_override() const {
    return nmps->given() ? std::optional<double>(nmps_mm) : std::nullopt;
  }
};

void add_gradation_options(Subcommand sub, GradationOptions& o);

} // namespace mixdem::cli

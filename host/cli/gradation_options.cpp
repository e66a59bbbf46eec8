#include "host/cli/gradation_options.hpp"

namespace mixdem::cli {

void add_gradation_options(Subcommand sub, GradationOptions& o) {
  sub.add_option("--passing", o.passing,
                 "Percent passing by sieve (mm or US name): 19=100,12.5=96,...")
      .required();
  o.nmps = sub.add_option("--nmps", o.nmps_mm,
                          "Nominal maximum particle size in mm (default: Superpave definition)");
}

} // namespace mixdem::cli

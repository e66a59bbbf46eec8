#pragma once
// One declaration per subcommand file in host/cli/ (and host/cli/dem/ when the DEM engine is
// built).
#include "host/cli/command.hpp"

namespace mixdem::cli {
Command register_design(CLI::App& app);
Command register_optimize(CLI::App& app);
Command register_measure(CLI::App& app); // host/cli/dem/, DEM builds only
Command register_pack(CLI::App& app);    // host/cli/dem/, DEM builds only

Command register_clump(CLI::App& app); // clump.cpp: clump make, clump library

Command register_vma(CLI::App& app);      // host/cli/vma.cpp
Command register_classify(CLI::App& app); // host/cli/classify.cpp
Command register_fit_fv(CLI::App& app);   // host/cli/fit_fv.cpp
Command register_hirsch(CLI::App& app);
Command register_mastercurve(CLI::App& app);
Command register_flownumber(CLI::App& app);
Command register_compaction(CLI::App& app);
Command register_witczak(CLI::App& app); // host/cli/witczak_command.cpp
} // namespace mixdem::cli

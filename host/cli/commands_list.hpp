#pragma once
// One declaration per subcommand file in host/cli/ (and host/cli/dem/ when the DEM engine is
// built).
#include "host/cli/command.hpp"

namespace mixdem::cli {
Command register_design(Subcommand app);
Command register_optimize(Subcommand app);
Command register_report(Subcommand app);  // host/cli/report_command.cpp
Command register_serve(Subcommand app);   // host/cli/serve_command.cpp
Command register_measure(Subcommand app); // host/cli/dem/, DEM builds only
Command register_pack(Subcommand app);    // host/cli/dem/, DEM builds only
Command register_fv_dem(Subcommand app);  // host/cli/dem/fv_dem.cpp, DEM builds only

Command register_specimen(Subcommand app); // host/cli/dem/specimen.cpp, DEM builds only
Command register_emod(Subcommand app);     // host/cli/dem/emod.cpp, DEM builds only
Command register_strength(Subcommand app); // host/cli/dem/strength.cpp, DEM builds only

Command register_clump(Subcommand app); // clump.cpp: clump make, clump library

Command register_vma(Subcommand app);      // host/cli/vma.cpp
Command register_classify(Subcommand app); // host/cli/classify.cpp
Command register_fit_fv(Subcommand app);   // host/cli/fit_fv.cpp
Command register_hirsch(Subcommand app);
Command register_mastercurve(Subcommand app);
Command register_flownumber(Subcommand app);
Command register_compaction(Subcommand app);
Command register_witczak(Subcommand app);     // host/cli/witczak_command.cpp
Command register_contact(Subcommand app);     // host/cli/contact_command.cpp
Command register_burgers(Subcommand app);     // host/cli/burgers_command.cpp: burgers fit
Command register_witczak(Subcommand app);     // host/cli/witczak_command.cpp
Command register_volumetrics(Subcommand app); // host/cli/volumetrics.cpp
Command register_rut(Subcommand app);         // host/cli/rut_command.cpp: rut, rut fit
Command register_sweep(Subcommand app);       // host/cli/sweep_command.cpp
} // namespace mixdem::cli

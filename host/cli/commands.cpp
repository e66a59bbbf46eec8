#include "host/cli/command.hpp"
#include "host/cli/commands_list.hpp"

namespace mixdem::cli {

std::vector<Command> register_commands(Subcommand app) {
  std::vector<Command> c;
  // Mix design calculators and workflow: one line each, e.g. c.push_back(register_vma(app));
  c.push_back(register_design(app));
  c.push_back(register_optimize(app));
  c.push_back(register_report(app));
  c.push_back(register_serve(app));
  c.push_back(register_clump(app));
  c.push_back(register_vma(app));
  c.push_back(register_classify(app));
  c.push_back(register_fit_fv(app));
  c.push_back(register_hirsch(app));
  c.push_back(register_mastercurve(app));
  c.push_back(register_flownumber(app));
  c.push_back(register_compaction(app));
  c.push_back(register_witczak(app));
  c.push_back(register_contact(app));
  c.push_back(register_burgers(app));
  c.push_back(register_volumetrics(app));
  c.push_back(register_rut(app));
  c.push_back(register_sweep(app));

#if defined(MIXDEM_WITH_DEM)
  // DEM engine.
  c.push_back(register_measure(app));
  c.push_back(register_pack(app));
  c.push_back(register_fv_dem(app));
  c.push_back(register_specimen(app));
  c.push_back(register_emod(app));
  c.push_back(register_strength(app));

#endif
  return c;
}

} // namespace mixdem::cli

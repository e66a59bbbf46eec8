#pragma once
// The angularity packing study's summary (seed 9.3): per AI group, the mean and spread over the
// placement seeds of porosity (interior measurement spheres and lattice core), coordination per
// clump and mean contact force; the text table and the porosity-against-AI plot.
#include <nlohmann/json.hpp>

#include <filesystem>
#include <string>

namespace mixdem::dem {

// `runs`: the study's rows (group, clump_angularity_index, sphere_porosity or null,
// core_porosity, body_coordination_number, mean_contact_force_n, unbalanced_ratio). One entry
// per group in the rows' order: runs, clump AI (mean over its runs' beds), and for each figure its
// mean, sample standard deviation (n - 1; 0 for one run), min and max.
nlohmann::json summarise_angularity_groups(const nlohmann::json& runs);

// Fixed-width table of the summary: mean +- standard deviation per group.
std::string angularity_summary_table(const nlohmann::json& summary);

// <stem>.svg/.png: porosity against the group's clump AI, every run as a point and the group
// means as a line (interior spheres where measured, else the lattice core porosity).
void write_angularity_plot(const nlohmann::json& runs, const nlohmann::json& summary,
                           const std::filesystem::path& stem);

} // namespace mixdem::dem

#pragma once
// Response plots of a sweep (SVG + PNG through io::write_line_plot) in DIR/plots/: for a sweep of
// cases, each figure of merit against each numeric axis (porosity or |E*| against AI, passing,
// friction); for the vectorised design sweep, the mean, least and greatest |E*| at each level of
// each axis, as the seed's Figures 6-4 to 6-10 plot |E*| against the passing of one sieve.
#include "host/sweep/case_record.hpp"
#include "host/sweep/design_sweep.hpp"

#include <filesystem>
#include <vector>

namespace mixdem::sweep {

// A case metric of this name (a pack of clumps reports "/clump_angularity_index") is also an
// abscissa: every other metric is plotted against it, as AI groups are a choice axis.
inline constexpr const char* angularity_metric = "clump_angularity_index";

// Both return the stems written; io errors (no gnuplot) propagate.
std::vector<std::filesystem::path> plot_case_responses(const SweepDeck& deck,
                                                       const std::vector<CaseRecord>& records,
                                                       const std::filesystem::path& output);
std::vector<std::filesystem::path> plot_design_responses(const SweepDeck& deck,
                                                         const DesignSweepResult& result,
                                                         const std::filesystem::path& output);

} // namespace mixdem::sweep

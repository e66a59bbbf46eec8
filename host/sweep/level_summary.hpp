#pragma once
// The spread of a sweep's figures at each level of each axis, over the ok cases that share it
// (e.g. an AI group over its specimen seeds, seed Figures 9-17 and 9-19): count, mean, sample
// standard deviation, least and greatest per metric. One at a time, an axis's levels count only
// the base point and the cases varying that axis. DIR/summary.json: {"axes": [{"axis", "levels":
// [{"level", "count", "metrics": {name: {mean, std, least, greatest}}}]}]}.
#include "host/sweep/case_record.hpp"

#include <nlohmann/json.hpp>

#include <filesystem>
#include <vector>

namespace mixdem::sweep {

nlohmann::json level_summary(const SweepDeck& deck, const std::vector<CaseRecord>& records);
// Writes DIR/summary.json whole or not at all.
void write_level_summary(const SweepDeck& deck, const std::vector<CaseRecord>& records,
                         const std::filesystem::path& output);

} // namespace mixdem::sweep

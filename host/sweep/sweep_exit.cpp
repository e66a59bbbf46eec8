#include "host/sweep/sweep_exit.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace mixdem::sweep {

int sweep_exit_status(const SweepSummary& s) {
  if (s.interrupted) return 128 + s.stop_signal;
  if (s.ok > 0 || s.table.empty()) return 0;
  const bool all_bad_input = std::all_of(s.table.begin(), s.table.end(), [](const CaseRecord& r) {
    return r.status == CaseStatus::invalid || r.exit_status == 2;
  });
  return all_bad_input ? 2 : 3;
}

std::string failed_cases_line(const SweepSummary& s) {
  const std::size_t bad = s.failed + s.invalid;
  if (bad == 0) return "";
  const auto first = std::find_if(s.table.begin(), s.table.end(),
                                  [](const CaseRecord& r) { return r.status != CaseStatus::ok; });
  return fmt::format("{} of {} cases failed ({} failed, {} invalid){}", bad, s.cases, s.failed,
                     s.invalid,
                     first == s.table.end() || first->message.empty()
                         ? std::string()
                         : fmt::format("; case {}: {}", first->index, first->message));
}

} // namespace mixdem::sweep

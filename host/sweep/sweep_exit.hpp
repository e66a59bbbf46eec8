#pragma once
// The exit status of a sweep of cases, in the project's contract (README, "Exit status"): the
// sweep succeeds when at least one case gave results; when none did, it fails as its cases did.
#include "host/sweep/sweep_run.hpp"

#include <string>

namespace mixdem::sweep {

// 128 + signal when stopped; 0 when some case is ok (failed ones are counted in the summary);
// when no case is ok, 2 if every case was refused as bad input (invalid, or exit status 2), and
// 3 otherwise (a numerical failure, a crash).
int sweep_exit_status(const SweepSummary& s);

// "N of M cases failed (...)" for stderr, or "" when none failed.
std::string failed_cases_line(const SweepSummary& s);

} // namespace mixdem::sweep

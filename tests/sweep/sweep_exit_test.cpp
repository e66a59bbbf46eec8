// The exit status of a sweep of cases from what its cases did (README, "Exit status").
#include "host/sweep/sweep_exit.hpp"

#include <gtest/gtest.h>

using namespace mixdem::sweep;

namespace {

CaseRecord record(std::size_t index, CaseStatus status, int exit_status,
                  const std::string& message = "") {
  CaseRecord r;
  r.index = index;
  r.status = status;
  r.exit_status = exit_status;
  r.message = message;
  return r;
}

SweepSummary summary(const std::vector<CaseRecord>& records) {
  SweepSummary s;
  s.cases = records.size();
  s.table = records;
  for (const CaseRecord& r : records) {
    s.ok += r.status == CaseStatus::ok;
    s.failed += r.status == CaseStatus::failed;
    s.invalid += r.status == CaseStatus::invalid;
  }
  return s;
}

} // namespace

TEST(SweepExit, StatusFromTheCases) {
  const CaseRecord ok = record(0, CaseStatus::ok, 0);
  const CaseRecord bad_input = record(1, CaseStatus::failed, 2, "mixdem: error: x: bad");
  const CaseRecord invalid = record(2, CaseStatus::invalid, 0, "volumetrics.air_voids: 30");
  const CaseRecord numerical = record(3, CaseStatus::failed, 3, "mixdem: numerical failure");
  const CaseRecord crashed = record(4, CaseStatus::failed, 134, "killed by signal 6");
  const struct {
    std::vector<CaseRecord> cases;
    int status;
  } table[] = {
      {{ok, ok}, 0},
      {{ok, bad_input, numerical}, 0}, // some gave results: the failures are counted
      {{bad_input, bad_input}, 2},     // every case refused its input
      {{bad_input, invalid}, 2},       // invalid case decks are bad input too
      {{bad_input, numerical}, 3},     // none gave results, not all bad input
      {{crashed}, 3},
      {{}, 0},
  };
  for (const auto& t : table)
    EXPECT_EQ(sweep_exit_status(summary(t.cases)), t.status) << t.cases.size();
}

TEST(SweepExit, AStoppedSweepExitsWithTheSignal) {
  SweepSummary s = summary({record(0, CaseStatus::failed, 2)});
  s.interrupted = true;
  s.stop_signal = 15;
  EXPECT_EQ(sweep_exit_status(s), 143);
}

TEST(SweepExit, FailedCasesAreCountedAndTheFirstNamed) {
  EXPECT_EQ(failed_cases_line(summary({record(0, CaseStatus::ok, 0)})), "");
  EXPECT_EQ(failed_cases_line(summary({record(0, CaseStatus::ok, 0),
                                       record(1, CaseStatus::failed, 2, "mixdem: error: a: b"),
                                       record(2, CaseStatus::invalid, 0, "c")})),
            "2 of 3 cases failed (1 failed, 1 invalid); case 1: mixdem: error: a: b");
}

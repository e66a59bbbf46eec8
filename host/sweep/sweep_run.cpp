#include "host/sweep/sweep_run.hpp"

#include "host/io/atomic_file.hpp"
#include "host/sweep/results_table.hpp"
#include "host/sweep/stop_request.hpp"
#include "host/sweep/sweep_progress.hpp"
#include "math/error.hpp"

#include <fmt/format.h>

#include <deque>
#include <thread>

namespace mixdem::sweep {

namespace fs = std::filesystem;

namespace {
void write_record(const fs::path& directory, const CaseRecord& r) {
  io::write_file_atomically((directory / case_record_name()).string(), to_json(r).dump(1) + "\n");
}

void make_directory(const fs::path& p) {
  std::error_code ec;
  fs::create_directories(p, ec);
  if (ec || !fs::is_directory(p))
    throw InputError("--output", "cannot create '" + p.string() + "': " + ec.message());
}
} // namespace

PreparedSweep prepare_sweep(const SweepDeck& deck, const SweepOptions& options) {
  const std::vector<std::vector<AxisValue>> cases = plan_cases(deck);
  PreparedSweep p;
  std::size_t invalid = 0;
  for (std::size_t i = 0; i < cases.size(); ++i) {
    p.decks.push_back(build_case_deck(deck, i, cases[i]));
    invalid += p.decks.back().invalid.has_value();
  }
  if (invalid == cases.size())
    throw InputError(deck.file, fmt::format("every one of the {} cases is invalid, e.g. {}",
                                            cases.size(), *p.decks.front().invalid));
  std::error_code ec;
  if (fs::exists(options.output, ec) && !fs::is_directory(options.output, ec))
    throw InputError("--output", "'" + options.output.string() + "' exists and is not a folder");
  make_directory(options.output / "cases");
  io::write_file_atomically((options.output / "sweep.toml").string(), deck.text);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    const CaseDeck& c = p.decks[i];
    // Absolute: the case runs with its folder as working directory.
    p.directories.push_back(fs::absolute(case_directory(options.output, i, cases.size())));
    const fs::path& dir = p.directories.back();
    std::optional<CaseRecord> done = completed_record(dir, c.text);
    if (done && !(options.retry_failed && done->status == CaseStatus::failed)) {
      p.records.push_back(std::move(done));
      ++p.skipped;
      continue;
    }
    make_directory(dir);
    fs::remove(dir / case_record_name(), ec);
    io::write_file_atomically((dir / case_deck_name()).string(), c.text);
    if (c.invalid) {
      CaseRecord r;
      r.index = i;
      r.status = CaseStatus::invalid;
      r.message = *c.invalid;
      r.axes = c.applied;
      r.deck_text = c.text;
      write_record(dir, r);
      p.records.emplace_back(std::move(r));
    } else {
      p.records.emplace_back();
    }
  }
  return p;
}

SweepSummary run_sweep(const SweepDeck& deck, const SweepOptions& options, PreparedSweep& prepared,
                       Workers& workers) {
  StopRequest stop;
  SweepSummary s;
  s.cases = prepared.decks.size();
  s.skipped = prepared.skipped;
  SweepCounts counts;
  counts.total = s.cases;
  std::deque<std::size_t> queue;
  for (std::size_t i = 0; i < s.cases; ++i) {
    if (!prepared.records[i]) {
      queue.push_back(i);
      continue;
    }
    ++counts.done;
    counts.failed += prepared.records[i]->status != CaseStatus::ok;
  }
  SweepProgress progress(options.progress, workers.slots());
  while (!queue.empty() || workers.running() > 0) {
    if (stop.requested() && !s.interrupted) {
      s.interrupted = true;
      s.stop_signal = stop.signal_number();
      queue.clear();
      workers.interrupt();
    }
    bool busy = false;
    while (workers.free_slots() > 0 && !queue.empty()) {
      const std::size_t i = queue.front();
      queue.pop_front();
      workers.start(i,
                    {options.executable, deck.commands, prepared.directories[i], options.threads});
      busy = true;
    }
    for (const FinishedCase& f : workers.poll()) {
      busy = true;
      if (s.interrupted && f.exit.exit_status != 0) continue; // stopped by us: run again on restart
      const CaseDeck& c = prepared.decks[f.index];
      CaseRecord r =
          finish_case(deck, f.index, c.text, c.applied, prepared.directories[f.index], f.exit);
      write_record(prepared.directories[f.index], r);
      ++counts.done;
      ++counts.run_this_time;
      counts.failed += r.status != CaseStatus::ok;
      prepared.records[f.index] = std::move(r);
    }
    counts.running = workers.running();
    progress.update(counts);
    if (!busy) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  progress.finish(counts);
  std::vector<CaseRecord>& table = s.table;
  for (const auto& r : prepared.records) {
    if (!r) continue;
    table.push_back(*r);
    s.ok += r->status == CaseStatus::ok;
    s.failed += r->status == CaseStatus::failed;
    s.invalid += r->status == CaseStatus::invalid;
  }
  s.run = counts.run_this_time;
  write_results(deck, table, options.output);
  return s;
}

} // namespace mixdem::sweep

#include "host/sweep/mpi_workers.hpp"

#include "host/sweep/stop_request.hpp"

#include <fmt/format.h>
#include <mpi.h>
#include <signal.h>

#include <chrono>
#include <sstream>
#include <string>
#include <thread>

namespace mixdem::sweep {

namespace {
enum Tag { tag_case = 1, tag_stop = 2, tag_exit = 3, tag_interrupt = 4 };

// A case on the wire: "threads\ncommand command ...\ndirectory" (command names have no spaces).
std::string encode(const CaseLaunch& l) {
  return std::to_string(l.threads) + "\n" + fmt::format("{}", fmt::join(l.commands, " ")) + "\n" +
         l.directory.string();
}

CaseLaunch decode(const std::string& s, const std::string& executable) {
  const std::size_t a = s.find('\n'), b = s.find('\n', a + 1);
  std::vector<std::string> commands;
  std::istringstream names(s.substr(a + 1, b - a - 1));
  for (std::string c; names >> c;)
    commands.push_back(c);
  return {executable, commands, s.substr(b + 1), std::stoi(s.substr(0, a))};
}

// Runs one dealt case to its end, passing on an interrupt from rank 0 or this rank's signal. A
// child that cannot start is reported as exit status 127 (the shell's "cannot execute"), so rank
// 0 records the case as failed instead of waiting for it.
CaseExit run_dealt(const CaseLaunch& launch, const StopRequest& stop) {
  std::optional<CaseProcess> child;
  try {
    child.emplace(launch);
  } catch (const std::exception&) {
    return {127, false, 0.0};
  }
  bool signalled = false;
  while (true) {
    if (std::optional<CaseExit> e = child->poll()) return *e;
    int flag = 0;
    MPI_Iprobe(0, tag_interrupt, MPI_COMM_WORLD, &flag, MPI_STATUS_IGNORE);
    if ((flag || stop.requested()) && !signalled) {
      child->signal(SIGINT);
      signalled = true;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
}
} // namespace

MpiSession::MpiSession() {
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (!initialised) MPI_Init(nullptr, nullptr);
  MPI_Comm_rank(MPI_COMM_WORLD, &m_rank);
  MPI_Comm_size(MPI_COMM_WORLD, &m_size);
}

MpiSession::~MpiSession() {
  MPI_Finalize();
}

MpiWorkers::MpiWorkers(const MpiSession& session, std::size_t local_slots)
    : m_local(local_slots), m_busy(static_cast<std::size_t>(session.size())) {}

MpiWorkers::~MpiWorkers() {
  for (std::size_t r = 1; r < m_busy.size(); ++r)
    MPI_Send(nullptr, 0, MPI_CHAR, static_cast<int>(r), tag_stop, MPI_COMM_WORLD);
}

std::size_t MpiWorkers::free_slots() const {
  std::size_t n = m_local.free_slots();
  for (std::size_t r = 1; r < m_busy.size(); ++r)
    n += !m_busy[r];
  return n;
}

std::size_t MpiWorkers::running() const {
  std::size_t n = m_local.running();
  for (std::size_t r = 1; r < m_busy.size(); ++r)
    n += m_busy[r].has_value();
  return n;
}

void MpiWorkers::start(std::size_t index, const CaseLaunch& launch) {
  // Other ranks first: rank 0 also deals and gathers, so its own slot is the last to fill.
  for (std::size_t r = 1; r < m_busy.size(); ++r) {
    if (m_busy[r]) continue;
    const std::string msg = encode(launch);
    MPI_Send(msg.data(), static_cast<int>(msg.size()), MPI_CHAR, static_cast<int>(r), tag_case,
             MPI_COMM_WORLD);
    m_busy[r] = index;
    return;
  }
  m_local.start(index, launch);
}

std::vector<FinishedCase> MpiWorkers::poll() {
  std::vector<FinishedCase> done = m_local.poll();
  while (true) {
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(MPI_ANY_SOURCE, tag_exit, MPI_COMM_WORLD, &flag, &st);
    if (!flag) break;
    double e[3];
    MPI_Recv(e, 3, MPI_DOUBLE, st.MPI_SOURCE, tag_exit, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    const auto r = static_cast<std::size_t>(st.MPI_SOURCE);
    done.push_back({*m_busy[r], {static_cast<int>(e[0]), e[1] != 0.0, e[2]}});
    m_busy[r].reset();
  }
  return done;
}

void MpiWorkers::interrupt() {
  m_local.interrupt();
  for (std::size_t r = 1; r < m_busy.size(); ++r)
    if (m_busy[r])
      MPI_Send(nullptr, 0, MPI_CHAR, static_cast<int>(r), tag_interrupt, MPI_COMM_WORLD);
}

void serve_cases(const std::string& executable) {
  StopRequest stop;
  while (true) {
    MPI_Status st;
    MPI_Probe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &st);
    int n = 0;
    MPI_Get_count(&st, MPI_CHAR, &n);
    std::string msg(static_cast<std::size_t>(n), '\0');
    MPI_Recv(msg.data(), n, MPI_CHAR, 0, st.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
    if (st.MPI_TAG == tag_stop) return;
    if (st.MPI_TAG != tag_case) continue; // an interrupt that arrived after its case ended
    const CaseExit e = run_dealt(decode(msg, executable), stop);
    const double out[3] = {static_cast<double>(e.exit_status), e.signalled ? 1.0 : 0.0, e.seconds};
    MPI_Send(out, 3, MPI_DOUBLE, 0, tag_exit, MPI_COMM_WORLD);
  }
}

} // namespace mixdem::sweep

#include "host/sweep/case_process.hpp"

#include "math/error.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <vector>

extern char** environ;

namespace mixdem::sweep {

namespace {
// The environment with OMP_NUM_THREADS replaced when a thread count is asked for.
std::vector<std::string> child_environment(int threads) {
  std::vector<std::string> env;
  for (char** e = environ; *e; ++e)
    if (threads <= 0 || std::strncmp(*e, "OMP_NUM_THREADS=", 16) != 0) env.emplace_back(*e);
  if (threads > 0) env.push_back("OMP_NUM_THREADS=" + std::to_string(threads));
  return env;
}

std::vector<char*> pointers(std::vector<std::string>& s) {
  std::vector<char*> p;
  for (std::string& x : s)
    p.push_back(x.data());
  p.push_back(nullptr);
  return p;
}
} // namespace

std::string case_stdout_name(const std::vector<std::string>& commands, std::size_t i) {
  return commands.size() == 1 ? case_stdout_name() : "stdout_" + commands[i] + ".json";
}

CaseProcess::CaseProcess(const CaseLaunch& launch)
    : m_launch(launch), m_start(std::chrono::steady_clock::now()) {
  spawn();
}

void CaseProcess::spawn() {
  const CaseLaunch& launch = m_launch;
  const std::string dir = launch.directory.string();
  const std::string out =
      (launch.directory / case_stdout_name(launch.commands, m_running)).string();
  const std::string err = (launch.directory / case_stderr_name()).string();
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addchdir_np(&actions, dir.c_str());
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, out.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  const int append = m_running == 0 ? O_TRUNC : O_APPEND;
  posix_spawn_file_actions_addopen(&actions, 2, err.c_str(), O_WRONLY | O_CREAT | append, 0644);
  // The child starts with default SIGINT/SIGTERM handling even if this process catches them.
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  sigset_t defaults;
  sigemptyset(&defaults);
  sigaddset(&defaults, SIGINT);
  sigaddset(&defaults, SIGTERM);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGDEF);
  std::vector<std::string> args{launch.executable, launch.commands[m_running], case_deck_name(),
                                "--json"};
  // Several commands each write into their own folder, so that their results tables (the lab
  // tests' results.json) stay apart.
  if (launch.commands.size() > 1) args.insert(args.end(), {"--output", launch.commands[m_running]});
  std::vector<std::string> env = child_environment(launch.threads);
  const int rc = posix_spawn(&m_pid, launch.executable.c_str(), &actions, &attr,
                             pointers(args).data(), pointers(env).data());
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  if (rc != 0) {
    m_pid = -1;
    throw InputError(dir, "cannot start " + launch.executable + ": " + std::strerror(rc));
  }
}

CaseProcess::CaseProcess(CaseProcess&& other) noexcept
    : m_launch(std::move(other.m_launch)), m_running(other.m_running), m_pid(other.m_pid),
      m_start(other.m_start) {
  other.m_pid = -1;
}

CaseProcess::~CaseProcess() {
  if (m_pid <= 0) return;
  ::kill(m_pid, SIGTERM);
  int status = 0;
  while (::waitpid(m_pid, &status, 0) < 0 && errno == EINTR) {
  }
}

CaseExit CaseProcess::exited(int wait_status) {
  m_pid = -1;
  CaseExit e;
  e.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - m_start).count();
  if (WIFSIGNALED(wait_status)) {
    e.signalled = true;
    e.exit_status = 128 + WTERMSIG(wait_status);
  } else {
    e.exit_status = WEXITSTATUS(wait_status);
  }
  return e;
}

std::optional<CaseExit> CaseProcess::poll() {
  if (m_pid <= 0) return std::nullopt;
  int status = 0;
  const pid_t r = ::waitpid(m_pid, &status, WNOHANG);
  if (r != m_pid) return std::nullopt;
  const bool next =
      WIFEXITED(status) && WEXITSTATUS(status) == 0 && m_running + 1 < m_launch.commands.size();
  if (!next) return exited(status);
  ++m_running;
  try {
    spawn();
  } catch (const std::exception&) { // as a child that cannot start under MPI: "cannot execute"
    CaseExit e = exited(0);
    e.exit_status = 127;
    return e;
  }
  return std::nullopt;
}

void CaseProcess::signal(int sig) const {
  if (m_pid > 0) ::kill(m_pid, sig);
}

} // namespace mixdem::sweep

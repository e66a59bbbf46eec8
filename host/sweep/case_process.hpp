#pragma once
// One case run as a child process of the same mixdem binary: `mixdem <command> deck.toml --json`
// in the case folder, stdout to stdout.json, stderr to stderr.txt. A case of several commands
// (`command = ["emod", "strength"]`) runs them one after the other on the same deck, each while
// the one before exited 0, with `--output <c>`, command c's stdout to stdout_<c>.json, every
// stderr to stderr.txt. A
// child keeps a crashing or aborting case (a DEM run that dies, Kokkos that cannot initialise twice
// in one process) from taking the sweep down, and gives each case its own thread count; a case
// costs one process start (milliseconds, against seconds to hours of work; the vectorised engine
// covers the fast cases).
#include <sys/types.h>

#include <chrono>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace mixdem::sweep {

struct CaseLaunch {
  std::string executable;            // this mixdem (/proc/self/exe)
  std::vector<std::string> commands; // design, pack, ...; several run in turn
  std::filesystem::path directory;   // holds deck.toml; outputs go here
  int threads = 0;                   // OMP_NUM_THREADS of the child; 0 leaves the environment as is
};

struct CaseExit {
  int exit_status = 0; // the command's status, or 128 + signal when a signal ended it
  bool signalled = false;
  double seconds = 0;
};

class CaseProcess {
public:
  explicit CaseProcess(const CaseLaunch& launch); // InputError when the child cannot start
  CaseProcess(CaseProcess&& other) noexcept;
  CaseProcess& operator=(CaseProcess&&) = delete;
  CaseProcess(const CaseProcess&) = delete;
  ~CaseProcess(); // a child still running is stopped and reaped

  std::optional<CaseExit> poll(); // non-blocking; the exit once, when it has ended
  void signal(int sig) const;

private:
  CaseLaunch m_launch;
  std::size_t m_running = 0; // the command the child runs
  pid_t m_pid = -1;
  std::chrono::steady_clock::time_point m_start;
  void spawn();
  CaseExit exited(int wait_status);
};

// The file names in a case folder.
inline const char* case_deck_name() {
  return "deck.toml";
}
inline const char* case_stdout_name() {
  return "stdout.json";
}
// Command i's JSON: stdout.json when it is the case's only command, else stdout_<command>.json.
std::string case_stdout_name(const std::vector<std::string>& commands, std::size_t i);
inline const char* case_stderr_name() {
  return "stderr.txt";
}

} // namespace mixdem::sweep

#pragma once
// Runs one test of the current test program in a child process at a given OMP_NUM_THREADS and
// returns the text that test wrote to the file named by an environment variable (thread-count
// determinism tests: the state on 1 and 2 threads must be the same text).
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <unistd.h>

namespace mixdem::testing {

// `test` is a gtest filter ("Suite.Name"), `env` the variable the test reads for its output file.
inline std::string state_from_child(const std::string& test, const std::string& env, int threads,
                                    const std::string& temp_dir) {
  char self[4096] = {};
  if (readlink("/proc/self/exe", self, sizeof(self) - 1) <= 0)
    throw std::runtime_error("cannot find the test program");
  const std::string file = temp_dir + "mixdem_" + test + "_" + std::to_string(threads) + ".txt";
  const std::string command = env + "=" + file + " OMP_NUM_THREADS=" + std::to_string(threads) +
                              " OMP_PROC_BIND=false " + std::string(self) +
                              " --gtest_filter=" + test + " > /dev/null";
  if (std::system(command.c_str()) != 0) throw std::runtime_error("failed: " + command);
  std::ifstream in(file);
  std::stringstream s;
  s << in.rdbuf();
  std::remove(file.c_str());
  return s.str();
}

} // namespace mixdem::testing

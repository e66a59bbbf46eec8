#pragma once
// The subcommand contract: each file in host/cli/ registers one subcommand on the app and returns
// what to run once parsing succeeded. Options shared by all subcommands live in CliContext.
#include "host/cli/arguments.hpp"

#include <functional>
#include <string>
#include <vector>

namespace mixdem::cli {

struct CliContext {
  bool json = false; // --json: machine-readable JSON on stdout instead of the text report
};

struct Command {
  Subcommand app;
  std::function<int(const CliContext&)> run; // returns the exit status
};

// Registered in commands.cpp, one line per subcommand file.
std::vector<Command> register_commands(Subcommand app);

// Runs the whole CLI (used by main and by tests): parses, dispatches, maps errors to exit 2.
int run_cli(int argc, const char* const* argv);

} // namespace mixdem::cli

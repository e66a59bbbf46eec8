#pragma once
// CLI11's own parse errors (an unknown option, a missing value, a number that does not convert)
// in the project's one-line error format, naming the subcommand whose options were at fault.
#include <CLI/CLI.hpp>

#include <string>

namespace mixdem::cli {

// "<subcommand path>: <CLI11's message> (see mixdem <subcommand path> --help)" on one line;
// without the path when no subcommand was reached.
std::string parse_error_line(const CLI::App& app, const CLI::ParseError& e);

} // namespace mixdem::cli

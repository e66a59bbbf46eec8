#include "host/cli/parse_error.hpp"

#include <fmt/format.h>

namespace mixdem::cli {

namespace {

// The names of the subcommands parsed so far, outermost first ("emod calibrate").
std::string parsed_path(const CLI::App& app) {
  std::string path;
  const CLI::App* at = &app;
  for (;;) {
    const std::vector<const CLI::App*> sub =
        at->get_subcommands([](const CLI::App* s) { return s->parsed(); });
    if (sub.empty()) return path;
    at = sub.front();
    path += (path.empty() ? "" : " ") + at->get_name();
  }
}

} // namespace

std::string parse_error_line(const CLI::App& app, const CLI::ParseError& e) {
  const std::string path = parsed_path(app);
  if (path.empty()) return fmt::format("{} (see mixdem --help)", e.what());
  return fmt::format("{}: {} (see mixdem {} --help)", path, e.what(), path);
}

} // namespace mixdem::cli

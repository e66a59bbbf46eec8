#include "host/cli/command.hpp"

#include <CLI/CLI.hpp>

#include "host/cli/output.hpp"
#include "host/cli/parse_error.hpp"
#include "host/cli/version.hpp"
#include "math/error.hpp"
#include "mixdesign/text_file.hpp"

#include <cstdio>
#include <exception>
#include <filesystem>
#include <new>

namespace mixdem::cli {

int run_cli(int argc, const char* const* argv) {
  CLI::App app{"MixDEM: performance-based asphalt mix design and discrete element simulation of "
               "aggregate packing, dynamic modulus and strength."};
  app.require_subcommand(0, 1);
  app.fallthrough();
  CliContext ctx;
  app.add_flag("--json", ctx.json, "Print results as one JSON object (all subcommands)");
  app.set_version_flag("--version", version_banner(),
                       "Print version, Kokkos backend and build type");
  const std::vector<Command> commands = register_commands(Subcommand(&app));
  const mix::InputFileScope inputs; // outputs may not replace what this run reads
  try {
    app.parse(argc, argv);
    for (const Command& c : commands)
      if (c.app.parsed()) {
        const int status = c.run(ctx);
        if (std::fflush(stdout) != 0) throw_stdout_error();
        return status;
      }
    print_all(app.help());
    return 0;
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "mixdem: error: %s\n", parse_error_line(app, e).c_str());
    return 2;
  } catch (const InputError& e) {
    std::fprintf(stderr, "mixdem: error: %s\n", e.what());
    return 2;
  } catch (const NumericalError& e) {
    std::fprintf(stderr, "mixdem: numerical failure: %s\n", e.what());
    return 3;
  } catch (const std::bad_alloc&) {
    // Sizes a user sets are bounded before allocating; this is what is left (a run too big for
    // this machine's memory).
    std::fprintf(stderr, "mixdem: error: out of memory: the input asks for more memory than this "
                         "machine has; make the model smaller\n");
    return 2;
  } catch (const std::filesystem::filesystem_error& e) {
    const std::string path = e.path1().empty() ? "file system" : e.path1().string();
    std::fprintf(stderr, "mixdem: error: %s: %s\n", path.c_str(), e.code().message().c_str());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mixdem: internal error: %s\n", e.what());
    return 4;
  }
}

} // namespace mixdem::cli

#include "host/cli/command.hpp"

#include <CLI/CLI.hpp>

#include "host/cli/version.hpp"
#include "math/error.hpp"

#include <cstdio>
#include <exception>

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
  try {
    app.parse(argc, argv);
    for (const Command& c : commands)
      if (c.app.parsed()) return c.run(ctx);
    std::fputs(app.help().c_str(), stdout);
    return 0;
  } catch (const CLI::Success& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  } catch (const InputError& e) {
    std::fprintf(stderr, "mixdem: error: %s\n", e.what());
    return 2;
  } catch (const NumericalError& e) {
    std::fprintf(stderr, "mixdem: numerical failure: %s\n", e.what());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "mixdem: internal error: %s\n", e.what());
    return 4;
  }
}

} // namespace mixdem::cli

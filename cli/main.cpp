// seahop: reachability, trajectory optimisation and system identification for series-elastic hoppers.
#include <iostream>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "seahop/models/errors.h"
#include "seahop/models/validate.h"
#include "seahop/ocp/ipopt_solver.h"

int main(int argc, char** argv) {
  CLI::App app{"seahop: reachable apex sets, optimal actuator motions and system identification for "
               "series-elastic hopping robots (actuated lossy SLIP).\nRun 'seahop COMMAND --help' for a command."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "seahop 0.1.0");
  seahop::cli::add_registered_commands(app);
  seahop::ocp::retain_freed_heap_memory();  // Ipopt/MUMPS reallocate every iteration (ipopt_solver.h)
  if (argc > 1 && argv[1][0] != '-') {  // CLI11 alone would say "A subcommand is required"
    std::string known;
    bool found = false;
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
      known += (known.empty() ? "" : ", ") + sub->get_name();
      found = found || sub->get_name() == argv[1];
    }
    if (!found) {
      std::cerr << "seahop: unknown command '" << seahop::printable(argv[1]) << "' (expected one of: " << known
                << "; see seahop --help)\n";
      return 2;
    }
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "seahop: " << seahop::printable(e.what(), 4000) << "\n";
    return 2;
  } catch (const seahop::InputError& e) {
    std::cerr << "seahop: " << seahop::printable(e.what(), 4000) << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "seahop: error: " << seahop::printable(e.what(), 4000) << "\n";
    return 1;
  }
  return 0;
}

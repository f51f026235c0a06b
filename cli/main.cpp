// seahop: reachability, trajectory optimisation and system identification for series-elastic hoppers.
#include <iostream>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "seahop/models/errors.h"
#include "seahop/ocp/ipopt_solver.h"

int main(int argc, char** argv) {
  CLI::App app{"seahop: reachable apex sets, optimal actuator motions and system identification for "
               "series-elastic hopping robots (actuated lossy SLIP).\nRun 'seahop COMMAND --help' for a command."};
  app.require_subcommand(1);
  app.set_version_flag("--version", "seahop 0.1.0");
  seahop::cli::add_registered_commands(app);
  seahop::ocp::retain_freed_heap_memory();  // Ipopt/MUMPS reallocate every iteration (ipopt_solver.h)
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::cerr << "seahop: " << e.what() << "\n";
    return 2;
  } catch (const seahop::InputError& e) {
    std::cerr << "seahop: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "seahop: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}

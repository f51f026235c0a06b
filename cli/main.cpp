// seahop: reachability, trajectory optimisation and system identification for series-elastic hoppers.
#include <iostream>

#include <CLI/CLI.hpp>

#include "app.h"
#include "seahop/base/errors.h"
#include "seahop/base/validate.h"
#include "seahop/ocp/ipopt_solver.h"

int main(int argc, char** argv) {
  const auto app = seahop::cli::make_app();
  seahop::ocp::retain_freed_heap_memory();  // Ipopt/MUMPS reallocate every iteration (ipopt_solver.h)
  seahop::cli::OutputSession session;  // the command's files appear when it has returned, all or none
  try {
    seahop::cli::run_command(*app, std::vector<std::string>(argv + 1, argv + argc), session);
  } catch (const CLI::CallForHelp& e) {
    return app->exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app->exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app->exit(e);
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
  std::cout << session.take_text();
  std::cerr << session.take_note();
  return 0;
}

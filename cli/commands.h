#pragma once
// The subcommand registry. Each cli/cmd_*.cpp adds its subcommands with
//   static const bool registered = seahop::cli::register_commands(&add_my_commands);
// so a module plugs into `seahop` by adding one file (cli/CMakeLists.txt globs them).
#include <functional>

namespace CLI {
class App;
}

namespace seahop::cli {

using CommandAdder = void (*)(CLI::App& app);
bool register_commands(CommandAdder adder);
void add_registered_commands(CLI::App& app);

}  // namespace seahop::cli

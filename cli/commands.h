#pragma once
// The subcommands of `seahop`, one adder per cli/cmd_*.cpp. make_app() (app.cpp) calls them in the order
// `seahop --help` lists them; a new command is one file and one line there.
namespace CLI {
class App;
}

namespace seahop::cli {

void add_apex_commands(CLI::App& app);      // apex, neutral
void add_deadbeat_command(CLI::App& app);
void add_design_commands(CLI::App& app);
void add_hopper_b_commands(CLI::App& app);
void add_reach_commands(CLI::App& app);     // reach, precompression
void add_region_commands(CLI::App& app);
void add_run_command(CLI::App& app);
void add_sweep_command(CLI::App& app);
void add_symmetry_command(CLI::App& app);
void add_sysid_commands(CLI::App& app);
void add_viability_command(CLI::App& app);

}  // namespace seahop::cli

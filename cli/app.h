#pragma once
// The whole `seahop` command line as a library: main() and the Python module build the same CLI11 app and
// run a command through the same code, so defaults, validation and messages are one.
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "output_session.h"

namespace CLI {
class App;
}

namespace seahop::cli {

// A fresh app with every registered command (each call has its own option storage).
std::unique_ptr<CLI::App> make_app();

// Runs `seahop ARGS...` (ARGS without the program name) with `session` as the calling thread's output
// session, then commits the command's files. An unknown command name is an InputError
// ("unknown command 'X' (expected one of: ...)"). Throws what the command throws: CLI::Error for the command
// line (help and version included), InputError (OutputError), std::exception.
void run_command(CLI::App& app, const std::vector<std::string>& args, OutputSession& session);

// Every runnable command with its options, for the Python module: [{"path": ["hopper-b", "step"],
// "help": ..., "options": [{"name": "current", "flag": false, "positional": false, "required": false,
// "repeatable": false, "default": "...", "help": "..."}, ...]}, ...].
nlohmann::json describe_commands();

}  // namespace seahop::cli

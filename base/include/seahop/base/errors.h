#pragma once
// Errors at the I/O boundary. Numerics never throw for "infeasible" or "no take-off": they return a status.
#include <stdexcept>
#include <string>

namespace seahop {

// Bad user input (config key, CLI value, CSV line, ...). The message names the file/line/key and what was
// expected; the command line turns it into one line on stderr and exit code 2.
struct InputError : std::runtime_error {
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

}  // namespace seahop

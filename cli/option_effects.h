#pragma once
// Options that take effect only under other options' values ("--t0 only with --motion unit|ramp|accel"):
// one given where it would change nothing is a parse error (exit 2) naming the option, what it was given
// with, and what would give it effect, instead of a run that silently ignores it.
#include <functional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace seahop::cli {

// `option` of `cmd` takes effect only when `other` has one of `values` (its default counts when it is not
// given). Example: only_with(cmd, "--t0", "--motion", {"unit", "ramp", "accel"}) makes `apex --t0 0.05` an
// error: "--t0: has no effect with --motion none (it takes effect with --motion unit|ramp|accel)".
void only_with(CLI::App* cmd, const std::string& option, const std::string& other, const std::vector<std::string>& values);

// `option` takes effect only when the flag or option `other` is given.
void only_with(CLI::App* cmd, const std::string& option, const std::string& other);

// The general form: `option` takes effect only when `in_effect(cmd)`; `needs` says what gives it effect
// ("with --random-terrain or --policy") and `given` what it was given with ("with --terrain"), both for
// the message.
void only_when(CLI::App* cmd, const std::string& option, const std::string& needs,
               std::function<bool(const CLI::App&)> in_effect, std::function<std::string(const CLI::App&)> given);

// The value an option has in this parse: the last one given, else its default ("" for none).
std::string option_value(const CLI::App& cmd, const std::string& option);

}  // namespace seahop::cli

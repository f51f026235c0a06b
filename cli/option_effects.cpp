#include "option_effects.h"

#include <algorithm>

#include <CLI/CLI.hpp>

namespace seahop::cli {

std::string option_value(const CLI::App& cmd, const std::string& option) {
  const CLI::Option* o = cmd.get_option_no_throw(option);
  if (!o) return "";
  if (o->count() > 0) return o->results().empty() ? "" : o->results().back();
  return o->get_default_str();
}

// The check is a validator of `option`: CLI11 runs it only for an option that was given, after the whole
// command line is read (so `other` is known wherever it stands) and before the command runs. It has no
// description, so --help stays as it is.
void only_when(CLI::App* cmd, const std::string& option, const std::string& needs,
               std::function<bool(const CLI::App&)> in_effect, std::function<std::string(const CLI::App&)> given) {
  cmd->get_option(option)->check(CLI::Validator(
      [cmd, needs, in_effect, given](std::string&) -> std::string {
        if (in_effect(*cmd)) return "";
        return "has no effect " + given(*cmd) + " (it takes effect " + needs + ")";
      },
      ""));
}

void only_with(CLI::App* cmd, const std::string& option, const std::string& other, const std::vector<std::string>& values) {
  std::string needs;
  for (const auto& v : values) needs += (needs.empty() ? "" : "|") + v;
  only_when(
      cmd, option, "with " + other + " " + needs,
      [other, values](const CLI::App& c) {
        return std::find(values.begin(), values.end(), option_value(c, other)) != values.end();
      },
      [other](const CLI::App& c) {
        const std::string v = option_value(c, other);
        return "with " + other + " " + (v.empty() ? "unset" : v);
      });
}

void only_with(CLI::App* cmd, const std::string& option, const std::string& other) {
  only_when(
      cmd, option, "with " + other, [other](const CLI::App& c) { return c.count(other) > 0; },
      [other](const CLI::App&) { return "without " + other; });
}

}  // namespace seahop::cli

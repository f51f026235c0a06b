#pragma once
// Parameter configuration: a preset, then a YAML file, then KEY=VALUE overrides, applied in that order.
#include <string>
#include <vector>

#include "seahop/base/input_file.h"
#include "seahop/models/params.h"

namespace seahop {

// Reads a YAML mapping of parameter keys (any subset, see param_keys(); an optional `preset: NAME` selects
// the base instead of `base`) and applies it over `base`. Throws InputError naming the file, line and key.
Params load_config(const std::string& path, const Params& base);
// The same from text already read (`source` names it in messages; for tests and the fuzz target).
Params parse_config(const std::string& text, const std::string& source, const Params& base);

// The preset a config file names (`preset: NAME`), or "" when it names none. Throws InputError as load_config.
std::string config_preset(const std::string& path);

// Applies "KEY=VALUE" overrides in order. Throws InputError naming the override.
void apply_overrides(Params& p, const std::vector<std::string>& overrides);

// preset -> optional config file -> overrides -> validate. The one entry point the command line uses.
Params resolve_params(const std::string& preset_name, const std::string& config_path,
                      const std::vector<std::string>& overrides);

}  // namespace seahop

#pragma once
// Parameter configuration: a preset, then a YAML file, then KEY=VALUE overrides, applied in that order.
#include <functional>
#include <string>
#include <vector>

#include "seahop/models/params.h"

namespace seahop {

// Reads a YAML mapping of parameter keys (any subset, see param_keys(); an optional `preset: NAME` selects
// the base instead of `base`) and applies it over `base`. Throws InputError naming the file, line and key.
Params load_config(const std::string& path, const Params& base);
// The same from text already read (`source` names it in messages; for tests and the fuzz target).
Params parse_config(const std::string& text, const std::string& source, const Params& base);

// Applies "KEY=VALUE" overrides in order. Throws InputError naming the override.
void apply_overrides(Params& p, const std::vector<std::string>& overrides);

// preset -> optional config file -> overrides -> validate. The one entry point the command line uses.
Params resolve_params(const std::string& preset_name, const std::string& config_path,
                      const std::vector<std::string>& overrides);

// One `key: value` of a YAML mapping file, with its place for messages ("FILE:LINE: key 'K'").
struct YamlEntry {
  std::string key, value, where;
};
// Reads a YAML file that must hold a mapping of keys to scalars (`what` names them in messages); an empty
// file gives no entries. Throws InputError naming the file (and line) for a missing file, malformed YAML, a
// non-mapping or a non-scalar value.
std::vector<YamlEntry> read_yaml_mapping(const std::string& path, const std::string& what);
std::vector<YamlEntry> parse_yaml_mapping(const std::string& text, const std::string& source, const std::string& what);
// Runs `apply()` and makes any InputError it throws name the entry's file, line and key.
void apply_yaml_entry(const YamlEntry& e, const std::function<void()>& apply);

// The whole content of an input file, with a leading UTF-8 byte-order mark removed. Throws InputError
// "PATH: cannot open WHAT: why" for a missing file, a directory, a symlink loop, an unreadable or an
// oversized file. Every reader (YAML, CSV, JSON) goes through it.
std::string read_input_file(const std::string& path, const std::string& what);

// `text` without a leading UTF-8 byte-order mark (every reader skips it alike, YAML and CSV).
std::string strip_utf8_bom(const std::string& text);

// Text without leading and trailing blanks (spaces, tabs, CR): for CSV fields and lines.
std::string trim(const std::string& s);

// Parses a finite double; throws InputError("<what>: expected a number, got '<text>'").
double parse_number(const std::string& text, const std::string& what);

}  // namespace seahop

#pragma once
// Reading what users give seahop: every input file goes through one reader (size, type and encoding checked
// alike), YAML mappings are read strictly with their line numbers for messages, and numbers are parsed
// in one way. Errors are InputError naming the file, line and key.
#include <functional>
#include <string>
#include <vector>

namespace seahop {

// One `key: value` of a YAML mapping file, with its place for messages ("FILE:LINE: key 'K'").
struct YamlEntry {
  std::string key, value, where;
};
// Reads a YAML file that must hold a mapping of keys to scalars (`what` names them in messages); an empty
// file gives no entries. Throws InputError naming the file (and line) for a missing file, malformed YAML, a
// non-mapping or a non-scalar value.
std::vector<YamlEntry> read_yaml_mapping(const std::string& path, const std::string& what);
std::vector<YamlEntry> parse_yaml_mapping(const std::string& text, const std::string& source, const std::string& what);
// Applies "KEY=VALUE" overrides (--set) in order through set(key, value). Throws InputError naming the
// override: "--set 'TEXT': expected KEY=VALUE" or "--set TEXT: <what set() said>".
void apply_key_value_overrides(const std::vector<std::string>& overrides,
                               const std::function<void(const std::string& key, double value)>& set);

// Runs `apply()` and makes any InputError it throws name the entry's file, line and key.
void apply_yaml_entry(const YamlEntry& e, const std::function<void()>& apply);

// A path ending in .json given where YAML is expected (fit.json and the other results are JSON): throws
// InputError saying which file to pass instead, rather than failing on the first non-number.
void reject_json_result(const std::string& path, const std::string& what);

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

#pragma once
// Reading what users give seahop: every input file goes through one reader (size, type and encoding checked
// alike), YAML mappings are read strictly with their line numbers for messages, and numbers are parsed
// in one way. Errors are InputError naming the file, line and key.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "seahop/base/validate.h"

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

// The whole content of an input file, with a leading UTF-8 byte-order mark removed. Regular files only.
// Throws InputError "PATH: cannot open WHAT: why" for a missing file, a directory, a FIFO, a device or a
// socket (a FIFO would block the command forever), a symlink loop, an unreadable file, a read that fails
// (/proc/self/mem) and a file of more than max_bytes (checked before reading, and while reading for files
// whose size the system does not know). Every reader (YAML, CSV, JSON) goes through it.
std::string read_input_file(const std::string& path, const std::string& what,
                            std::size_t max_bytes = limits::kMaxInputBytes);

// Why `path` cannot be read by read_input_file, checked without opening it ("no such file", "is a FIFO
// (expected a regular file)", ...), or "" for a regular file: for readers that check the files
// a list names before reading any (a manifest's logs).
std::string input_file_problem(const std::string& path);

// `text` without a leading UTF-8 byte-order mark (every reader skips it alike, YAML and CSV).
std::string strip_utf8_bom(const std::string& text);

// Text without leading and trailing blanks (spaces, tabs, CR): for CSV fields and lines.
std::string trim(const std::string& s);

// Parses a finite double; throws InputError("<what>: expected a finite number, got '<text>'"), followed by
// the reason where there is one beyond "not a number": a magnitude beyond the double range, or a nonzero
// magnitude below the smallest normal double (a subnormal like 1e-320: it has lost precision, and dividing by
// it overflows to inf).
double parse_number(const std::string& text, const std::string& what);
// Reads `text` as parse_number does, without throwing: false when it is no finite number, and then *why is
// the reason beyond that, " (...)", or "" where "not a finite number" says it all (the command line's checks
// give the same reasons).
bool read_number(const std::string& text, double* v, std::string* why);

}  // namespace seahop

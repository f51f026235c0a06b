// Reading input files: one reader for every file, strict YAML mappings with line numbers (input_file.h).
#include "seahop/base/input_file.h"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "seahop/base/errors.h"
#include "seahop/base/validate.h"
#include "seahop/base/yaml_strict.h"

namespace seahop {

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

double parse_number(const std::string& text, const std::string& what) {
  size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  // Trailing garbage ("1.0x") and "nan"/"inf" are rejected alike.
  if (used == 0 || used != text.size() || !std::isfinite(v))
    throw InputError(what + ": expected a finite number, got '" + printable(text) + "'");
  return v;
}

std::string read_input_file(const std::string& path, const std::string& what) {
  namespace fs = std::filesystem;
  const std::string name = printable(path, 200);
  auto fail = [&](const std::string& why) -> void { throw InputError(name + ": cannot open " + what + ": " + why); };
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);  // follows symlinks: a loop is an error here
  if (ec && ec != std::errc::no_such_file_or_directory) fail(ec.message());
  if (!fs::exists(st)) fail("no such file");
  if (fs::is_directory(st)) fail("is a directory (expected a file)");
  if (fs::is_regular_file(st)) {
    const auto size = fs::file_size(path, ec);
    if (!ec && size > limits::kMaxInputBytes) fail("larger than 256 MiB");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) fail("read error");
  std::string s = text.str();
  if (s.size() > limits::kMaxInputBytes) fail("larger than 256 MiB");
  return strip_utf8_bom(s);
}

std::string strip_utf8_bom(const std::string& text) {
  return text.rfind("\xEF\xBB\xBF", 0) == 0 ? text.substr(3) : text;
}

void reject_json_result(const std::string& path, const std::string& what) {
  if (path.size() >= 5 && path.compare(path.size() - 5, 5, ".json") == 0)
    throw InputError(printable(path, 200) + ": a JSON result is not a parameter file: --config expects YAML of " +
                     what + " (after `seahop sysid fit`, pass DIR/fitted.yaml, written next to fit.json)");
}

std::vector<YamlEntry> read_yaml_mapping(const std::string& path, const std::string& what) {
  reject_json_result(path, what);
  return parse_yaml_mapping(read_input_file(path, "YAML file"), path, what);
}

std::vector<YamlEntry> parse_yaml_mapping(const std::string& text, const std::string& source, const std::string& what) {
  const std::string name = printable(source, 200);
  const YAML::Node root = load_yaml_strict(text, name);
  std::vector<YamlEntry> entries;
  if (root.IsNull()) return entries;
  if (!root.IsMap()) throw InputError(name + ": expected a mapping of " + what);
  for (const auto& kv : root) {
    const std::string key = kv.first.Scalar();  // load_yaml_strict: every key is a plain scalar
    const std::string where = name + ":" + yaml_line(kv.first) + ": key '" + printable(key) + "'";
    if (!kv.second.IsScalar()) throw InputError(where + ": expected a number");
    entries.push_back({key, kv.second.Scalar(), where});
  }
  return entries;
}

void apply_key_value_overrides(const std::vector<std::string>& overrides,
                               const std::function<void(const std::string& key, double value)>& set) {
  for (const auto& o : overrides) {
    const auto eq = o.find('=');
    if (eq == std::string::npos || eq == 0) throw InputError("--set '" + printable(o) + "': expected KEY=VALUE");
    try {
      set(o.substr(0, eq), parse_number(o.substr(eq + 1), "value"));
    } catch (const InputError& e) {
      throw InputError("--set " + printable(o) + ": " + e.what());
    }
  }
}

void apply_yaml_entry(const YamlEntry& e, const std::function<void()>& apply) {
  try {
    apply();
  } catch (const InputError& err) {
    const std::string msg = err.what();
    throw InputError(msg.rfind(e.where, 0) == 0 ? msg : e.where + ": " + msg);
  }
}

}  // namespace seahop

#include "seahop/models/config.h"

#include <cmath>
#include <fstream>
#include <iostream>

#include <yaml-cpp/yaml.h>

#include "seahop/models/errors.h"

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
    throw InputError(what + ": expected a finite number, got '" + text + "'");
  return v;
}

std::vector<YamlEntry> read_yaml_mapping(const std::string& path, const std::string& what) {
  if (path.size() >= 5 && path.compare(path.size() - 5, 5, ".json") == 0)
    throw InputError(path + ": a JSON result is not a parameter file: --config expects YAML of " + what +
                     " (after `seahop sysid fit`, pass DIR/fitted.yaml, written next to fit.json)");
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open file");
  YAML::Node root;
  try {
    root = YAML::Load(in);
  } catch (const YAML::Exception& e) {
    throw InputError(path + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + e.msg);
  }
  std::vector<YamlEntry> entries;
  if (root.IsNull()) return entries;
  if (!root.IsMap()) throw InputError(path + ": expected a mapping of " + what);
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    const std::string where = path + ":" + std::to_string(kv.first.Mark().line + 1) + ": key '" + key + "'";
    if (!kv.second.IsScalar()) throw InputError(where + ": expected a number");
    entries.push_back({key, kv.second.Scalar(), where});
  }
  return entries;
}

void apply_yaml_entry(const YamlEntry& e, const std::function<void()>& apply) {
  try {
    apply();
  } catch (const InputError& err) {
    const std::string msg = err.what();
    throw InputError(msg.rfind(e.where, 0) == 0 ? msg : e.where + ": " + msg);
  }
}

Params load_config(const std::string& path, const Params& base) {
  const auto entries = read_yaml_mapping(path, "parameter keys to numbers");
  Params p = base;
  for (const auto& e : entries)  // the base preset first, wherever the key stands
    if (e.key == "preset") apply_yaml_entry(e, [&] { p = preset(e.value); });
  for (const auto& e : entries) {
    if (e.key == "preset") continue;
    if (e.key == "c_k" || e.key == "F_k") {  // spring losses of a drop fit (fitted.yaml): hopper-b only
      std::cerr << e.where << ": spring " << (e.key == "c_k" ? "damping" : "friction")
                << " is not part of the SLIP model (its stance is lossless); not used\n";
      continue;
    }
    apply_yaml_entry(e, [&] { set_param(p, e.key, parse_number(e.value, e.where)); });
  }
  return p;
}

void apply_overrides(Params& p, const std::vector<std::string>& overrides) {
  for (const auto& o : overrides) {
    const auto eq = o.find('=');
    if (eq == std::string::npos || eq == 0)
      throw InputError("--set '" + o + "': expected KEY=VALUE");
    const std::string key = o.substr(0, eq);
    set_param(p, key, parse_number(o.substr(eq + 1), "--set " + key));
  }
}

Params resolve_params(const std::string& preset_name, const std::string& config_path,
                      const std::vector<std::string>& overrides) {
  Params p = preset(preset_name);
  if (!config_path.empty()) p = load_config(config_path, p);
  apply_overrides(p, overrides);
  validate(p, config_path.empty() ? "parameters" : config_path);
  return p;
}

}  // namespace seahop

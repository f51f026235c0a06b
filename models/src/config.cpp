#include "seahop/models/config.h"

#include <cmath>
#include <fstream>

#include <yaml-cpp/yaml.h>

#include "seahop/models/errors.h"

namespace seahop {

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

Params load_config(const std::string& path, const Params& base) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open config file");
  YAML::Node root;
  try {
    root = YAML::Load(in);
  } catch (const YAML::Exception& e) {
    throw InputError(path + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + e.msg);
  }
  if (root.IsNull()) return base;
  if (!root.IsMap()) throw InputError(path + ": expected a mapping of parameter keys to numbers");
  Params p = base;
  if (root["preset"]) p = preset(root["preset"].as<std::string>());
  for (const auto& kv : root) {
    const std::string key = kv.first.as<std::string>();
    if (key == "preset") continue;
    const std::string where = path + ":" + std::to_string(kv.first.Mark().line + 1) + ": key '" + key + "'";
    if (!kv.second.IsScalar()) throw InputError(where + ": expected a number");
    try {
      set_param(p, key, parse_number(kv.second.Scalar(), where));
    } catch (const InputError& e) {
      const std::string msg = e.what();
      throw InputError(msg.rfind(path, 0) == 0 ? msg : where + ": " + msg);
    }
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

#include "seahop/models/config.h"

#include <cmath>
#include <iostream>

#include "seahop/base/errors.h"
#include "seahop/base/validate.h"
#include "seahop/base/yaml_strict.h"

namespace seahop {

Params load_config(const std::string& path, const Params& base) {
  reject_json_result(path, "parameter keys to numbers");
  return parse_config(read_input_file(path, "YAML file", limits::kMaxYamlBytes), path, base);
}

Params parse_config(const std::string& text, const std::string& source, const Params& base) {
  const auto entries = parse_yaml_mapping(text, source, "parameter keys to numbers");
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

std::string config_preset(const std::string& path) {
  std::string name;
  for (const auto& e : parse_yaml_mapping(read_input_file(path, "YAML file", limits::kMaxYamlBytes), path,
                                          "parameter keys to numbers"))
    if (e.key == "preset") name = e.value;
  return name;
}

void apply_overrides(Params& p, const std::vector<std::string>& overrides) {
  apply_key_value_overrides(overrides, [&](const std::string& key, double value) { set_param(p, key, value); });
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

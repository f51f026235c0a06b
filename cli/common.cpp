#include "common.h"

#include <filesystem>
#include <iostream>
#include <sstream>

#include "seahop/models/config.h"
#include "seahop/base/errors.h"
#include "seahop/base/io.h"
#include "seahop/base/provenance.h"
#include "seahop/models/simulator.h"
#include "seahop/base/validate.h"

namespace seahop::cli {

void add_progress_option(CLI::App* cmd, std::string* mode) {
  cmd->add_option("--progress", *mode, "progress line on stderr (done/total, elapsed, ETA): on|off|auto (auto: on "
                                       "when stderr is a terminal)")
      ->capture_default_str();
}

void ParamOptions::add_to(CLI::App* cmd) {
  std::string presets;
  for (const auto& n : preset_names()) presets += (presets.empty() ? "" : "|") + n;
  preset_option_ = cmd->add_option("--preset", preset, "parameter preset (" + presets + ")")->capture_default_str();
  cmd->add_option("--config", config, "YAML file of parameter keys applied over the preset");
  cmd->add_option("--set", overrides, "override KEY=VALUE (repeatable); keys and ranges: " + param_key_help())->allow_extra_args(false);
}

Params ParamOptions::resolve() const {
  // A config that names its preset replaces --preset's parameters: a --preset given with it has no effect.
  if (preset_option_ && preset_option_->count() > 0 && preset_used() != preset)
    throw InputError("--preset " + preset + ": has no effect with --config " + printable(config, 200) +
                     ", which names preset " + preset_used() + " (leave --preset out, or the config's preset line)");
  return resolve_params(preset, config, overrides);
}

std::string ParamOptions::preset_used() const {
  const std::string named = config.empty() ? "" : config_preset(config);
  return named.empty() ? preset : named;
}

std::string ParamOptions::set_label() const {
  if (config.empty()) return preset + " set";
  return preset_used() + " set, config " + std::filesystem::path(config).filename().string();
}

std::vector<double> parse_list(const std::string& text, const std::string& option, size_t expected) {
  std::vector<double> out;
  if (!text.empty() && text.back() == ',')
    throw InputError(option + " '" + printable(text) + "': trailing comma (expected comma-separated numbers)");
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) out.push_back(parse_number(item, option));
  if (out.empty() || (expected && out.size() != expected))
    throw InputError(option + " '" + text + "': expected " +
                     (expected ? std::to_string(expected) + " comma-separated numbers" : "comma-separated numbers"));
  return out;
}

bool parse_on_off(const std::string& text, const std::string& option) {
  if (text == "on") return true;
  if (text == "off") return false;
  throw InputError(option + " '" + text + "': expected on or off");
}

double parse_angle_deg(const std::string& text, const std::string& option, bool* is_number) {
  if (text == "neutral") {
    *is_number = false;
    return 0.0;
  }
  *is_number = true;
  return parse_number(text, option + " (degrees or 'neutral')");
}

double resolve_touchdown_angle(const Params& p, double xdot, double y, const std::string& text) {
  bool is_number = false;
  const double deg = parse_angle_deg(text, "--alpha-td", &is_number);
  if (is_number) {
    return check_touchdown_deg(deg, "--alpha-td") * M_PI / 180;
  }
  const NeutralResult n = neutral_touchdown_angle(p, xdot, y);
  if (!n.ok) throw InputError("--alpha-td neutral: " + n.message);
  return n.alpha_td;
}

void write_json_result(const nlohmann::json& result, const std::string& dir, const std::string& name,
                       bool also_stdout) {
  nlohmann::json j = result;
  add_provenance(j);  // seahop_version, git_commit, command_line (seahop/base/provenance.h)
  // A result that is not plainly a success says so on stderr too, not only inside the JSON (which --json
  // or a script may never show to a person).
  if (j.contains("status") && j["status"].is_string()) {
    const std::string st = j["status"];
    if (st != "ok" && st != "completed" && st != "converged")
      output().note_once("status: " + st);
  }
  output().set_result(j);
  if (!dir.empty()) output().stage(dir, name, dump_json(j));
  if (also_stdout) output().text() << dump_json(j);
}

void print_json_result(const nlohmann::json& j) { write_json_result(j, "", "", true); }

void write_text_file(const std::string& dir, const std::string& name, const std::string& content) {
  output().stage(dir, name, content);
}

void write_output_file(const std::string& path, const std::string& content) { output().stage_file(path, content); }

std::ostream& cli_stdout() { return output().text(); }
std::ostream& cli_stderr() { return output().note(); }

}  // namespace seahop::cli

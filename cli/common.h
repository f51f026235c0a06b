#pragma once
// Options and output plumbing shared by the subcommands (no physics here).
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "seahop/models/params.h"

namespace seahop::cli {

// --preset, --config, --set KEY=VALUE (repeatable), applied in that order.
struct ParamOptions {
  std::string preset = "initial";
  std::string config;
  std::vector<std::string> overrides;
  void add_to(CLI::App* cmd);
  Params resolve() const;  // throws InputError naming the key
};

// "a,b,c" -> numbers; throws InputError naming the option and the expected count (0 = any).
std::vector<double> parse_list(const std::string& text, const std::string& option, size_t expected = 0);

// Angle option: degrees, or "neutral" -> returns false in *is_number.
double parse_angle_deg(const std::string& text, const std::string& option, bool* is_number);

// Writes DIR/NAME (atomically, creating DIR) and, if `also_stdout`, prints the JSON.
void write_json_result(const nlohmann::json& j, const std::string& dir, const std::string& name,
                       bool also_stdout);
void write_text_file(const std::string& dir, const std::string& name, const std::string& content);

}  // namespace seahop::cli

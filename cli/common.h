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

// --alpha-td: degrees in (0, 180), or "neutral" (the neutral touchdown angle of the passive map at this
// apex start). Returns radians; throws InputError.
double resolve_touchdown_angle(const Params& p, double xdot, double y, const std::string& text);

// Options shared by every `seahop reach --method M`. A method adds its own options and runner through
// register_reach_method (cmd_reach.cpp has "sample"; the OCP method registers "ocp").
struct ReachArgs {
  ParamOptions params;
  std::string method = "sample";
  std::string apex = "1.0,0.7";
  std::string alpha = "neutral";
  std::string spring_limit;  // on|off|both; empty: the method's default
  std::string out = "out/reach";
  bool json = false;
  std::string format = "json";  // json | csv: also the points/vertices as CSV
  bool summary = false;         // areas and statuses only, no point lists
};
using ReachOptionsAdder = void (*)(CLI::App* reach_cmd);
using ReachRunner = void (*)(const ReachArgs& args);
bool register_reach_method(const std::string& name, ReachOptionsAdder add_options, ReachRunner run);
struct ReachMethod {
  std::string name;
  ReachOptionsAdder add_options;
  ReachRunner run;
};
const std::vector<ReachMethod>& reach_methods();

// Writes DIR/NAME (atomically, creating DIR) and, if `also_stdout`, prints the JSON.
void write_json_result(const nlohmann::json& j, const std::string& dir, const std::string& name,
                       bool also_stdout);
void write_text_file(const std::string& dir, const std::string& name, const std::string& content);

}  // namespace seahop::cli

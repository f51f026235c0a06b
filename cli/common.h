#pragma once
// Options and output plumbing shared by the subcommands (no physics here).
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "output_session.h"
#include "seahop/models/params.h"

namespace seahop::cli {

// --preset, --config, --set KEY=VALUE (repeatable), applied in that order.
struct ParamOptions {
  std::string preset = "initial";
  std::string config;
  std::vector<std::string> overrides;
  void add_to(CLI::App* cmd);
  Params resolve() const;  // throws InputError naming the key
  // The preset the parameters start from: a config's `preset: NAME` (a fitted.yaml names hopper-b) over
  // --preset. Results name it as "preset", so that they say which parameter set was used.
  std::string preset_used() const;
  // "hopper-b set, config fitted.yaml" (or "initial set"): the parameter set, for titles.
  std::string set_label() const;

 private:
  CLI::Option* preset_option_ = nullptr;  // to tell a given --preset from the default
};

// --progress on|off|auto (default auto: on when stderr is a terminal) into *mode; the command passes it to
// output().progress(mode) for its sink.
void add_progress_option(CLI::App* cmd, std::string* mode);

// "a,b,c" -> numbers; throws InputError naming the option and the expected count (0 = any).
std::vector<double> parse_list(const std::string& text, const std::string& option, size_t expected = 0);

// "on" -> true, "off" -> false; throws InputError naming the option.
bool parse_on_off(const std::string& text, const std::string& option);

// Angle option: degrees, or "neutral" -> returns false in *is_number.
double parse_angle_deg(const std::string& text, const std::string& option, bool* is_number);

// --alpha-td: degrees in (0, 180), or "neutral" (the neutral touchdown angle of the passive map at this
// apex start). Returns radians; throws InputError.
double resolve_touchdown_angle(const Params& p, double xdot, double y, const std::string& text);

// Options shared by every `seahop reach --method M`. Each method adds its own options and has a runner
// (cmd_reach.cpp lists them: "sample" there, "ocp" in cmd_reach_ocp.cpp).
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
  std::string progress = "auto";
};
using ReachOptionsAdder = void (*)(CLI::App* reach_cmd);
using ReachRunner = void (*)(const ReachArgs& args);
struct ReachMethod {
  std::string name;
  ReachOptionsAdder add_options;
  ReachRunner run;
};

// Everything a command writes goes through the output session of its thread (output_session.h): files
// are staged and appear together when the command has returned; its result JSON is kept for the Python
// module; its text is held until then.
//
// Stages DIR/NAME with the JSON, records it as the command's result and, if `also_stdout`, prints it.
// An empty DIR records and prints only.
void write_json_result(const nlohmann::json& j, const std::string& dir, const std::string& name,
                       bool also_stdout);
// The command's result printed as JSON on stdout (no file).
void print_json_result(const nlohmann::json& j);
// Stages DIR/NAME, or PATH.
void write_text_file(const std::string& dir, const std::string& name, const std::string& content);
void write_output_file(const std::string& path, const std::string& content);
// The command's stdout and stderr text (printed by the CLI once its files are in place).
std::ostream& cli_stdout();
std::ostream& cli_stderr();

}  // namespace seahop::cli

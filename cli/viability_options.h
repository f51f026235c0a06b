#pragma once
// The options of `seahop viability` (cmd_viability.cpp): their declarations and help texts, and their
// checks into the viability problem's options.
#include <string>

#include <CLI/CLI.hpp>

#include "common.h"
#include "farm_command.h"
#include "seahop/viability/viability.h"

namespace seahop::cli {

struct ViabilityArgs {
  ParamOptions params;
  std::string coords = "apex";
  std::string range;  // default: by coords (add_viability_command)
  std::string grid = "41x41";
  double energy = NAN;
  std::string alpha = "90:120:31";
  std::string motion = "accel";
  std::string family_grid = "11x11";
  std::string t0_range;
  std::string amp_range = "-0.1,0.1";
  double terrain = 0.05;
  int terrain_grid = 9;
  bool sensed = false;
  bool allow_reversal = false;
  std::string spring_limit = "on";
  std::string edges = "fail";
  std::string target;
  bool max_terrain = false;
  double max_terrain_hi = 0.25;
  FarmCommandOptions farm;  // --threads, --engine, --worker-timeout as for `seahop sweep`
  bool resume = false;
  std::string out = "out/viability";
  bool json = false;
  std::string progress = "auto";
  FigureArgs figure;
};

void add_viability_options(CLI::App* cmd, ViabilityArgs& args);

// The problem's options from the parsed arguments (cmd: which options were given); throws InputError naming
// the option. Workers and progress are left to the command.
viability::ViabilityOptions viability_options(const ViabilityArgs& args, const CLI::App& cmd, const Params& p);

}  // namespace seahop::cli

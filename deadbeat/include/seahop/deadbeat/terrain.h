#pragma once
// Multi-hop runs of the deadbeat controller over foothold heights (paper Sec. II-B, docs/model.md §1 "Terrain").
//
// Hop i lands on foothold i at ground height h_i (h_0 = 0 under the start apex). The change
// dh_i = h_i - h_(i-1) is unsensed: the touchdown angle stays the committed one (the neutral angle of the
// target apex), the apex above the new ground is y_(i-1) - dh_i, and at TD the controller solves for the
// command that puts the next apex on the target above foothold i. A hop with no such command ends the run.
#include <cstdint>
#include <string>
#include <vector>

#include "seahop/models/params.h"
#include "seahop/base/progress.h"
#include "seahop/plot/svg.h"
#include "seahop/deadbeat/deadbeat.h"

namespace seahop {

// Terrain CSV: one foothold height [m] per line (footholds 1, 2, ...; foothold 0 is at 0), an optional
// header line `height_m`, blank lines and lines starting with '#' ignored; a second column is not allowed.
// Throws InputError "FILE:LINE: ..." for anything else (non-numbers, NaN/inf, no heights at all).
std::vector<double> read_terrain_csv(const std::string& path);
// The same from text already read (`source` names it in messages; for tests and the fuzz target).
std::vector<double> parse_terrain_csv(const std::string& text, const std::string& source);
// n foothold heights of a random walk with N(0, sigma^2) steps (deterministic for a seed; own Box-Muller so
// the sequence does not depend on the standard library's distribution).
std::vector<double> random_terrain(int n, double sigma, std::uint64_t seed);

struct HopRecord {
  int hop = 0;                 // 1-based
  double ground = 0, dh = 0;   // foothold height and its change [m]
  double xdot_in = 0, y_in = 0;  // apex before the hop, height above the NEW ground [m/s], [m]
  DeadbeatCommand cmd;
  double foot_x = 0;           // foothold position [m] (from the start apex); NaN without touchdown
};

// completed: every hop reached the target; beyond_reachable_set: a hop found no command (message says which).
enum class RunStatus { completed, beyond_reachable_set, no_neutral_angle };
std::string to_string(RunStatus s);

struct RunResult {
  RunStatus status = RunStatus::completed;
  std::string message;               // which hop failed and why
  double alpha_td = 0;               // [rad]
  double xdot_target = 0, y_target = 0;
  std::vector<HopRecord> hops;       // completed hops, plus the failed one last (if any)
  int hops_completed = 0;
  std::vector<Point2> com_path;      // COM [x, y] (world frame, ground 0 = start) through flight and stance
  double max_apex_error = 0;         // over the completed hops: max |apex - target| [m/s or m]
  double fail_x = 0;                 // world x of the apex before the failed hop [m]
};

struct RunOptions {
  DeadbeatOptions controller;  // the deadbeat controller of every hop
  Progress progress;           // optional: "hops" done of the heights given
};

// The deadbeat controller aiming at the target (xt, yt) above each foothold, hop after hop over the foothold
// heights, from the target apex on the first ground.
RunResult run_terrain(const Params& p, const std::vector<double>& heights, double xt, double yt,
                      const RunOptions& o = {});

// CSV per hop: hop,ground_m,dh_m,apex_in_xdot_mps,apex_in_y_m,t0_s,A_m,status,apex_x_m,apex_xdot_mps,
// apex_y_m,residual,min_spring_length_m,foot_x_m (empty fields where a failed hop has no value).
std::string run_csv(const RunResult& r);
// Picture: the COM path over the foothold heights.
std::string run_svg(const RunResult& r, const FigureOptions& fig = {});

}  // namespace seahop

#pragma once
// Deadbeat terrain tolerance (paper Sec. II-B, last paragraph; docs/model.md §1 "Terrain").
//
// The controller commits to a touchdown angle in flight (the neutral angle of the target apex on flat
// ground). The ground under the next foothold is dh higher than assumed (unsensed), so the hopper touches
// down from an apex y - dh above the new foothold. At TD it knows the actual TD state and picks the command
// (t0, A) of its actuator step class so that the next apex is the target (xdot*, y*) measured from the new
// foothold: a 2-D root solve of  F(t0, A) = (xdot - xdot*, y - y*) = 0  over the command box
// t0 in [0, passive stance time], A in [La_min, La_max], with the spring limit as an extra condition.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "seahop/models/actuator.h"
#include "seahop/models/params.h"
#include "seahop/base/progress.h"
#include "seahop/models/simulator.h"

namespace seahop {

enum class DeadbeatStatus {
  ok,                 // a command hits the target to `tol`
  no_touchdown,       // the apex above the new ground is below the touchdown height (rise too large)
  no_solution,        // no command in the box hits the target (beyond the reachable set)
  only_bottomed_out,  // commands hit the target, but every one found bottoms out the spring (limit on)
  no_neutral_angle,   // the target apex has no neutral touchdown angle
};
std::string to_string(DeadbeatStatus s);

struct DeadbeatOptions {
  MotionClass motion = MotionClass::accel;
  bool spring_limit = true;   // a command must keep L_k >= Lk_min
  double tol = 1e-9;          // max(|xdot - xdot*| [m/s], |y - y*| [m])
  int scan_t0 = 16, scan_A = 16;  // seed scan of the command box
  int seeds = 5;              // Newton starts of each kind from the scan (see deadbeat_command)
  int max_iter = 40;          // Newton iterations per start
  double fd_step = 1e-6;      // forward-difference step for the Jacobian [s], [m]
  StepOptions step;           // simulator tolerances
};

struct DeadbeatCommand {
  DeadbeatStatus status = DeadbeatStatus::no_solution;
  double t0 = 0, A = 0;       // the command [s], [m] (status ok), else the best attempt
  double residual = 0;        // max-norm of F at (t0, A)
  double t0_max = 0;          // upper end of the t0 box: the passive stance time [s]
  int iterations = 0;         // Newton iterations over all starts
  int simulations = 0;        // apex_step calls
  StepResult step;            // the step at (t0, A)
};

// One deadbeat decision: TD from apex (xdot, y) [above the new foothold] at alpha_td, target (xt, yt).
// Newton starts: the `hints` (t0, A) first (e.g. the previous hop's command, or the solution at a nearby
// dh: continuation; when one converges no scan is made), then the best points of a scan of the command box
// (the best of each t0 column first, then the rest; `seeds` of each kind).
DeadbeatCommand deadbeat_command(const Params& p, double xdot, double y, double alpha_td, double xt, double yt,
                                 const DeadbeatOptions& opt = {},
                                 const std::vector<std::pair<double, double>>& hints = {});

// The profile of a command (the class of `opt.motion` with the preset's v_max, a_max).
ActuatorProfile deadbeat_profile(const Params& p, const DeadbeatOptions& opt, double t0, double A);

struct ToleranceOptions {
  double bisect_tol = 1e-4;   // dh brackets narrower than this [m]
  // Outward steps before bisection [m]; 0: the method's, 0.005 for the step classes and 0.01 for the true
  // limits (each step is an OCP solve); at most search_limit. Gaps narrower than the step can be missed.
  double search_step = 0;
  double search_limit = 0.5;  // |dh| searched at most [m]
  double grid_lo = -0.15, grid_hi = 0.15;  // the reported dh grid [m]
  int grid_count = 31;
  Progress progress;  // optional: "dh_max search", "dh_min search" (solves), "dh grid" (nodes)
};

struct ToleranceEntry {
  double dh = 0;
  DeadbeatCommand cmd;
};

// What every terrain-tolerance search reports, whatever chooses the commands (step classes or the OCP).
struct ToleranceEdges {
  DeadbeatStatus status = DeadbeatStatus::ok;  // not ok: the target is not held on flat ground (dh = 0)
  double alpha_td = 0;        // the committed (neutral) touchdown angle [rad]
  double xdot_target = 0, y_target = 0;
  // Largest verified drop (dh_min <= 0) and rise (dh_max >= 0) the controller absorbs: dh_max is reachable,
  // dh_max + bracket is not (bracket <= bisect_tol); likewise for dh_min. `*_at_search_limit`: still
  // reachable at the search limit (then the value is that limit, not a bound).
  double dh_min = 0, dh_max = 0;
  double dh_min_bracket = 0, dh_max_bracket = 0;
  DeadbeatStatus beyond_min = DeadbeatStatus::ok, beyond_max = DeadbeatStatus::ok;  // why just beyond fails
  bool dh_min_at_search_limit = false, dh_max_at_search_limit = false;
  double search_step = 0;     // [m] the outward step the searches used
};
// Sets the target and the committed touchdown angle (the target's neutral angle); false, with status
// no_neutral_angle, when there is none.
bool init_edges(ToleranceEdges& t, const Params& p, double xt, double yt);
// The JSON keys of ToleranceEdges (dh_min, dh_max, brackets, statuses, search settings).
nlohmann::json edges_json(const ToleranceEdges& t, const ToleranceOptions& topt);

struct TerrainTolerance : ToleranceEdges {
  std::vector<ToleranceEntry> grid;
  int simulations = 0;
};

// Reachability of the target after an unsensed height change dh (positive = higher ground).
DeadbeatCommand deadbeat_for_dh(const Params& p, double alpha_td, double xt, double yt, double dh,
                                const DeadbeatOptions& opt = {},
                                const std::vector<std::pair<double, double>>& hints = {});

// The step-class controller's tolerance: the edge searches and the grid of ToleranceOptions, each dh solved by
// the controller of `controller`.
struct TerrainToleranceOptions : ToleranceOptions {
  DeadbeatOptions controller;
};
TerrainTolerance terrain_tolerance(const Params& p, double xt, double yt, const TerrainToleranceOptions& o = {});

nlohmann::json to_json(const DeadbeatCommand& c);
nlohmann::json to_json(const TerrainTolerance& t, const TerrainToleranceOptions& o);

}  // namespace seahop

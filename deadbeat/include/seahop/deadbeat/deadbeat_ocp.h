#pragma once
// Deadbeat terrain tolerance for the "true" limits (docs/model.md §2): at each TD the stance OCP of ocp/ is
// solved with the target apex as an end constraint (xdot = xdot*, y = y*; no objective), any L_a(t) within
// the class's limits (travel; + speed; + acceleration), L_a(0) = L_a'(0) = 0 at TD. A command exists when
// Ipopt converges and the re-simulated motion (ActuatorProfile::hermite through the knots) reaches the
// apex the collocation predicted (ocp::Verification::ok: 1e-4) without breaking a limit.
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "seahop/ocp/stance_ocp.h"
#include "seahop/deadbeat/deadbeat.h"

namespace seahop {

struct DeadbeatOcpOptions {
  ocp::StanceOcpOptions ocp;  // limits, mesh, spring limit, solver
  int max_attempts = 4;       // guesses tried per dh
  // Worker processes for terrain_tolerance_ocp (1: all in the calling process). The result does not depend
  // on it (docs/deadbeat.md). More than 1 forks the calling process: call it from a single-threaded one.
  int workers = 1;
};

struct DeadbeatOcpResult {
  DeadbeatStatus status = DeadbeatStatus::no_solution;
  std::string solver_status;       // Ipopt's status of the last attempt (or why none ran)
  double residual = 0;             // max |re-simulated apex - target| [m/s, m]
  double duration = 0;             // stance time [s]
  int attempts = 0, iterations = 0;
  double time_s = 0;
  ocp::StanceTrajectory trajectory;  // the solution (status ok)
};

// One decision after an unsensed change dh. `warm`: solutions at nearby dh, tried first (continuation).
DeadbeatOcpResult deadbeat_ocp_for_dh(const Params& p, double alpha_td, double xt, double yt, double dh,
                                      const DeadbeatOcpOptions& opt,
                                      const std::vector<ocp::StanceTrajectory>& warm = {});

struct OcpToleranceEntry {
  double dh = 0;
  DeadbeatOcpResult result;
};

struct OcpTolerance : ToleranceEdges {
  std::vector<OcpToleranceEntry> grid;
  int solves = 0;
  double time_s = 0;
};

// The flat-ground solve, then one batch of o.controller.workers worker processes: the dh_max search, the dh_min
// search (each continuing from its own last reachable dh) and the grid nodes (each from the flat-ground
// solution only). Progress: with one worker the stages of the step-class search ("dh_max search", "dh_min
// search", "dh grid"); with workers, "dh solves" (tasks done of 2 + grid), from the calling thread.
struct OcpToleranceOptions : ToleranceOptions {
  DeadbeatOcpOptions controller;
};
OcpTolerance terrain_tolerance_ocp(const Params& p, double xt, double yt, const OcpToleranceOptions& o);

nlohmann::json to_json(const OcpTolerance& t, const OcpToleranceOptions& o);

}  // namespace seahop

#pragma once
// A kernel's policy in closed loop: the angle committed at each apex, the stance motion chosen once
// touchdown has revealed the ground, and its checks.
//
// At an apex anywhere in the grid's box (not only at a node) the policy takes an angle that keeps every
// kernel corner of the apex's cell in the kernel (the one with the most such neighbours on its weaker side),
// or, where the corners share none, the angle of the nearest kernel node; at touchdown it tries every motion of the family and keeps, of those whose next apex lands in
// a cell inside the kernel, the one deepest inside it (the most grid steps to the nearest node outside the
// kernel, or outside the box). So a run started in the kernel stays in it as long as some motion keeps it
// there, and says so when none does.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "seahop/base/progress.h"
#include "seahop/models/params.h"
#include "seahop/viability/viability.h"

namespace seahop::viability {

struct KernelPolicy {
  Params params;
  Coords coords = Coords::apex;
  StateGrid grid;
  std::vector<uint8_t> kernel;                  // conservative, per node
  std::vector<int> depth;                       // grid steps to the nearest node outside (0 outside)
  std::vector<double> alpha_td;                 // per node [rad], NaN outside the kernel
  std::vector<double> angles;                   // the angle grid [rad]
  std::vector<uint8_t> viable;                  // per node and angle (row-major): the angle keeps it in the kernel
  MotionClass motion = MotionClass::accel;
  std::vector<std::array<double, 2>> controls;  // (t0, A)
  double terrain = 0;                           // the D the kernel was computed for [m]
  int terrain_grid = 1;                         // ... and its number of dh values
  bool spring_limit = true, allow_reversal = false;
  StepOptions step;
};

KernelPolicy policy_of(const Params& p, const ViabilityResult& r);
// From viability.json (its parameters, grid, kernel, policy and motions); InputError names the file and
// the key that is missing or malformed.
KernelPolicy read_policy(const std::string& path);

// One step of the policy from the apex (xdot, y) above the current ground onto ground dh higher.
struct PolicyStep {
  int node = -1;         // the kernel node whose angle was taken (-1: none in the box)
  double alpha_td = 0;   // [rad]
  double t0 = 0, A = 0;  // the motion chosen [s], [m]
  StepResult step;       // the apex step (status ok when a motion succeeded)
  bool in_kernel = false;  // the next apex lands in a cell inside the kernel
  int candidates = 0;    // motions that landed inside the kernel
};
PolicyStep policy_step(const KernelPolicy& k, double xdot, double y, double dh);

// Closed loop over foothold heights drawn uniformly within +-D of the last one (unlike a random walk of
// normal steps, every change is within the kernel's bound).
struct PolicyRunOptions {
  double xdot = 1.0, y = 0.7;  // the start apex [m/s, m]
  double terrain = 0;          // D [m]
  int steps = 1000;
  std::uint64_t seed = 1;
  Progress progress;           // "hops"
};
// completed: every hop succeeded and landed in the kernel; left_kernel: every hop succeeded, but some
// next apex left the kernel; step_failed: a hop failed (the run ends there).
enum class PolicyRunStatus { completed, left_kernel, step_failed };
std::string to_string(PolicyRunStatus s);
struct PolicyHop {
  int hop = 0;
  double ground = 0, dh = 0;       // foothold height and its change [m]
  double xdot_in = 0, y_in = 0;    // apex before the hop, above the ground it left
  double alpha_td = 0, t0 = 0, A = 0;
  StepStatus status = StepStatus::ok;
  double xdot_out = 0, y_out = 0;  // next apex above the new ground
  bool in_kernel = false;
};
struct PolicyRun {
  PolicyRunStatus status = PolicyRunStatus::completed;
  bool start_in_kernel = false;    // the start apex lies in a cell inside the kernel
  int hops_completed = 0;
  int left_kernel = 0;             // hops whose next apex left the kernel (the run goes on while it can)
  std::vector<PolicyHop> hops;
};
PolicyRun run_policy(const KernelPolicy& k, const PolicyRunOptions& o);
nlohmann::json to_json(const PolicyRun& r);
std::string policy_run_csv(const PolicyRun& r);

// The policy checked at a finer terrain grid than the kernel's (factor times as many dh values over [-D, D]):
// for every kernel node, its policy angle first, then its other viable angles by margin, the first angle for
// which every finer dh has a motion that keeps the next apex in the kernel; the nodes where none has.
struct PolicyCheck {
  int factor = 4;
  std::vector<double> dh;
  std::vector<int> failing;      // nodes
  std::vector<double> alpha_td;  // per node: the angle that passed [rad] (NaN: failing or outside)
  long transitions = 0;
};
PolicyCheck check_policy(const KernelPolicy& k, int factor, int workers = 1);

}  // namespace seahop::viability

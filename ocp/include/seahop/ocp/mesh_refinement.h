#pragma once
// Accuracy control of a stance OCP solution: mesh refinement until the discretisation error of the optimal
// apex is estimated below a tolerance, and that estimate.
//
// Why this method (docs/ocp.md, "Accuracy"): the optimal L_a'' is bang-bang (+-a_max, 0 while cruising at
// v_max or resting on a travel limit), and a switch that falls inside a mesh interval is smeared over it:
// the first-order hold cannot jump there, so the optimum of a mesh lies inside the true set by O(w^2) per
// switch interval of width w, while the smooth body dynamics are integrated to 4th order. So the intervals
// that hold a switch (transition_intervals) are split, and the rest of the mesh is left alone.
//
// The estimate is Richardson's comparison of two nested meshes: the solution on mesh M and the solution on
// bisect_all(M), every interval halved. With an error that falls at least by half per bisection (second
// order at the switches, fourth elsewhere) the finer mesh's error is at most the difference of the two, and
// the coarser one's at most twice it. Both modes report twice the difference (a safety factor: path
// constraints are sampled at knots and midpoints, so a finer mesh may also be *more* constrained and the
// errors need not have one sign). Adaptive reports the finer solution; uniform keeps its own mesh. Tests
// check the estimate against much finer uniform meshes.
#include <string>
#include <vector>

#include "seahop/ocp/stance_ocp.h"

namespace seahop::ocp {

enum class MeshMode { adaptive, uniform };
std::string to_string(MeshMode m);
// "adaptive" | "uniform"; throws InputError naming `option` otherwise.
MeshMode parse_mesh_mode(const std::string& name, const std::string& option = "mesh");

struct AccuracyOptions {
  MeshMode mode = MeshMode::adaptive;
  double tol = 1e-5;          // [apex units: m, m/s] on the estimated error of every optimum
  bool estimate = true;       // uniform mode: false skips the estimate (and its second solve)
  int max_refinements = 10;   // adaptive rounds at most
  int max_intervals = 1024;   // no mesh finer than this
  int split = 4;              // a transition interval is split into this many equal parts per round
  // ... and the starting mesh's switch intervals into this many (1: as above); 0: by limits, 8 for the
  // accelerated limits and 4 for the others (first_split_for, docs/ocp.md "Accuracy").
  int first_split = 0;
  double resolve_mu_init = 1e-6;  // Ipopt's initial barrier for re-solves on a nested mesh
  // ... and for the bisection (every interval halved) that gives the estimate; 0: by limits, 1e-8 for the
  // accelerated and ramp limits and resolve_mu_init for the unit limits (bisection_mu_init_for).
  double bisection_mu_init = 0;
};

// The first split of the starting mesh's switch intervals that `acc` asks for with these limits.
int first_split_for(const AccuracyOptions& acc, ActuatorLimits limits);
// The initial barrier of the bisection solve that `acc` asks for with these limits.
double bisection_mu_init_for(const AccuracyOptions& acc, ActuatorLimits limits);

// How the error of an optimum is measured (both bound the distance of the optimum to the true boundary).
enum class ErrorMeasure {
  apex_distance,  // |(xdot, y) fine - coarse| (a point constrained to a line, e.g. a ray: the shift along it)
  objective,      // the objective's change per unit of its direction (an extreme, a sweep line's height)
};

struct RefinedSolution {
  StanceSolution solution;  // the reported optimum (on `mesh`)
  std::vector<double> mesh; // its normalised knot times
  double error_estimate = NAN;  // [apex units]; NaN: not estimated (the finer solve failed, or estimate off)
  bool converged = false;   // error_estimate <= tol
  int refinements = 0;      // adaptive rounds that refined the mesh
  int solves = 0;           // extra solves made here (beyond the given one)
  int iterations = 0;       // Ipopt iterations of those
  double time_s = 0;
  std::string message;      // why not converged
};

// From an accepted solution `coarse` of `ocp` (on ocp's mesh), refines as `acc` says. Never throws for
// numerical trouble: a failed finer solve ends the refinement with the last good solution and a message.
RefinedSolution refine_to_tolerance(const StanceOcp& ocp, const ApexGoal& goal, const StanceSolution& coarse,
                                    const AccuracyOptions& acc, ErrorMeasure measure);

// The error measure between two optima of `goal`.
double apex_change(const ApexGoal& goal, ErrorMeasure measure, const std::array<double, 3>& a,
                   const std::array<double, 3>& b);

// Every interval halved.
std::vector<double> bisect_all(const std::vector<double>& tau);
// Intervals with flag set split into `parts` equal pieces.
std::vector<double> split_intervals(const std::vector<double>& tau, const std::vector<bool>& flag, int parts);
// Intervals over which the highest-order limited quantity sweeps more than 5 % of its range, i.e. where the
// motion switches inside the interval: L_a'' (accel), L_a' (ramp), L_a (unit limits).
std::vector<bool> transition_intervals(const StanceTrajectory& t, const Params& p);
// ... and, for accel and unit limits, the two intervals around a knot where the control jumps by as much
// (a switch that the mesh pinned to that knot).
std::vector<bool> switch_intervals(const StanceTrajectory& t, const Params& p);

}  // namespace seahop::ocp

#pragma once
// Shared by the two boundary tracers (trace.cpp: rays, slices.cpp: the epsilon-constraint tracer):
// initial guesses, one optimisation with retries from other guesses, the apex goals and the bookkeeping.
#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "seahop/ocp/mesh_refinement.h"
#include "seahop/ocp/stance_ocp.h"
#include "seahop/reach/boundary.h"

namespace seahop::boundary_detail {

std::string fmt(double v);  // %.3g

// How far the boundary curve bulges beyond the chord b-c, in apex units (xdot, y): the chord length times
// the angles it makes with the tangents at b and c (estimated by the secants a-c and b-d), over 8. Exact to
// leading order for a circular arc, and it vanishes as the chord shrinks, so bisection converges.
double chord_sag(Point2 a, Point2 b, Point2 c, Point2 d);
// What the polygon reports: the height of the triangle that the chord b-c and the two tangents (the same
// secants) enclose, L / (cot t1 + cot t2), in which a convex arc with those end tangents lies; twice the
// leading-order sag for small angles, which the secants' error on a coarse polygon needs (a 24-vertex
// polygon's edges were cut by up to 1.4x the leading-order sag, tests/reach/test_boundary.cpp).
double chord_sag_bound(Point2 a, Point2 b, Point2 c, Point2 d);

struct Guess {
  std::string name;
  ocp::StanceTrajectory motion;
  bool warm = false;  // close to the solution: start Ipopt with a small barrier
};

// A few motions of the class's own family, spread over start time and amplitude: initial guesses that are
// far from the passive motion, for solves that fail from the nearer guesses.
std::vector<Guess> family_guesses(const ocp::StanceOcp& ocp, const Params& p, ocp::ActuatorLimits lim);

struct Attempted {
  BoundarySolve record;
  ocp::StanceSolution solution;
  // The accepted optimum's apex on the starting mesh, before any refinement: comparing two solves of one
  // goal on that mesh decides which one is better without refining both.
  std::array<double, 3> coarse_apex{NAN, NAN, NAN};
};

// How an accepted optimum is brought to the stated accuracy (mesh_refinement.h); null: not at all (probes,
// feasibility checks: no vertex).
struct Accuracy {
  const ocp::AccuracyOptions* options = nullptr;
  ocp::ErrorMeasure measure = ocp::ErrorMeasure::apex_distance;
  bool structure = false;  // BoundaryOptions::structure_vertices
};

// Tries the guesses in order until one solve converges and survives re-simulation; every rejected attempt
// is recorded with its reason. With `accuracy`, the accepted optimum is then refined to its tolerance
// (record.error_estimate, record.intervals; a failed refinement keeps the coarser optimum, unestimated).
Attempted solve_with_retries(const ocp::StanceOcp& ocp, const ocp::ApexGoal& goal, const std::vector<Guess>& guesses,
                             int max_attempts, Accuracy accuracy = {});

// Refines an accepted, not yet refined optimum of `goal` on `ocp`'s mesh as `accuracy` says (see above); the
// record's apex, verification and accuracy fields follow. Depends only on its arguments, so that a batch
// of such refinements can run in worker processes.
void refine_attempt(const ocp::StanceOcp& ocp, const ocp::ApexGoal& goal, Attempted& a, Accuracy accuracy);
// The record's apex and verification fields from a.solution.
void set_outcome(Attempted& a);
// An accepted optimum that no refinement has touched yet (no rounds, no estimate).
bool awaits_refinement(const BoundarySolve& s);
// 0: max xdot, 1: max y, 2: min xdot, 3: min y.
ocp::ApexGoal extreme_goal(int i);
// The angle of the apex (xdot, y) seen from c in the plane scaled by s [rad].
double scaled_angle(Point2 c, std::array<double, 2> s, double xdot, double y);
// Feasibility: the apex (xdot, y) exactly.
ocp::ApexGoal point_goal(double xdot, double y);

// The four extremes (extreme_goal order), each retried over passive, the extremes solved before it and the
// family guesses; then every extreme that another extreme's apex beats is re-solved from that motion. Every
// solve is appended to *records (in the order made).
std::vector<Attempted> solve_extremes(const ocp::StanceOcp& ocp, const Guess& passive, const std::vector<Guess>& family,
                                      int max_attempts, const ocp::AccuracyOptions* accuracy, int workers,
                                      std::vector<BoundarySolve>* records);

// The common start of both tracers: r.alpha_td (o.alpha_td, or the neutral angle when NaN), the stance OCP,
// the initial guesses and the four extremes (their solves accounted in r). `ok` is false, with r.status set,
// when there is no neutral angle or no touchdown.
struct TraceStart {
  TraceStart(const Params& p, const BoundaryOptions& o, BoundaryResult& r);
  bool ok = false;
  std::unique_ptr<ocp::StanceOcp> ocp;
  Guess passive;
  std::vector<Guess> family;
  std::vector<Attempted> extremes;  // extreme_goal order
};

// The boundary polygon from verified vertices in boundary order: near-duplicates (an extreme that a ray or
// sweep line hit exactly) dropped, r.vertices / ray_apex / ray_motions / region / area set, and the sweep-line
// check run. `not_simple_why` says what a self-intersecting polygon means for this tracer.
// errors: the error estimate of each vertex (NaN: none), and its mesh's interval count.
void set_polygon(BoundaryResult& r, const std::vector<std::array<double, 3>>& apex,
                 std::vector<ocp::StanceTrajectory> motions, const std::vector<double>& errors,
                 const std::string& not_simple_why);
// Indices of the vertices kept in boundary order: a vertex within 1e-7 (in the plane scaled by `scale`) of
// the one kept before it is dropped, and so is a last vertex on top of the first.
std::vector<size_t> distinct_vertices(const std::vector<std::array<double, 3>>& apex, std::array<double, 2> scale);

// Adds a solve record to the result (iterations, and the verification maxima of accepted solves).
void account(BoundaryResult& r, const BoundarySolve& s);
// The verification maxima again from r.solves (after records were replaced by their refined solves).
void recount_verification(BoundaryResult& r);
// A warning for an accepted vertex whose refinement stopped short of the tolerance.
void note_unestimated(BoundaryResult& r, const BoundarySolve& s);

}  // namespace seahop::boundary_detail

#pragma once
// The true boundary of the reachable next-apex set (xdot, y) under the limits of one motion class, traced by
// optimal control (ocp/stance_ocp.h) instead of sampling a two-parameter family.
//
// Method: ray shooting. Four extreme solves (min/max xdot, min/max y) give the region's extent and an
// interior centre; for each of `points` directions theta, the ray from the centre in the scaled plane
// ((xdot - cx)/sx, (y - cy)/sy) is followed as far as any admissible motion reaches:
//   maximise r  s.t.  apex on the ray, r = distance along it,
// warm-started from the neighbouring ray. A ray whose solve fails or whose solution does not survive
// re-simulation is retried from other initial guesses (nearest extreme, passive motion, family steps) and
// reported with all its attempts, never silently dropped. The region is star-shaped from the centre only if
// every ray's segment is reachable: optionally each ray is probed at half its radius (a feasibility solve),
// and a failed probe or a non-simple boundary polygon is reported as a warning.
//
// Second method (slice_boundary below): the slice tracer, an epsilon-constraint method: the lowest and the
// highest apex per apex speed. The command line and the JSON call it `sweep` (`--trace sweep`, the keys
// `sweep`, `sweep_lines`); the code says slices, since `sweep` is the design sweep (seahop/sweep/).
// docs/ocp.md explains both, the targeted refinement, branch propagation and the cross-check.
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "seahop/models/params.h"
#include "seahop/base/progress.h"
#include "seahop/ocp/mesh_refinement.h"
#include "seahop/ocp/stance_ocp.h"
#include "seahop/region/region.h"

namespace seahop {

struct BoundaryOptions {
  ocp::StanceOcpOptions ocp;    // limits, spring limit, starting mesh, solver
  // Every vertex (extremes, rays, sweep lines) refined until its estimated discretisation error is below
  // accuracy.tol (adaptive), or estimated on the fixed mesh (uniform); probes and the centre check are
  // feasibility checks on the starting mesh.
  ocp::AccuracyOptions accuracy;
  // Accelerated and ramp limits: each vertex by its switching structure (ocp/switching.h: the arcs read
  // from the starting-mesh optimum, their durations optimised, Pontryagin's conditions checked), exact to
  // the integrator; where the structure is not certified, the mesh refinement above.
  bool structure_vertices = false;
  int points = 64;              // rays
  double xdot = 1.0, y = 0.7;   // apex in (docs/model.md §3)
  double alpha_td = NAN;        // [rad]; NaN: the neutral touchdown angle
  bool probe = true;            // feasibility probe at half radius on every ray (star-shapedness check)
  int max_attempts = 5;         // initial guesses tried per solve
  // Targeted refinement: apexes known to be reachable under the same limits (e.g. the admitted points of
  // the sampled families of these limits). After the base trace, every target outside the polygon by more
  // than refine_tol gets a ray of its own (from the centre through it, warm-started from the bracketing
  // vertices; per round one ray per polygon gap, the worst target there, solved as one batch); the new
  // verified vertices are inserted and the check repeated, for at most refine_rounds rounds and
  // refine_budget extra rays. A vertex so found is an optimum verified by re-simulation like any
  // other: the polygon stays the OCP boundary, not a hull of the targets.
  std::vector<Point2> refine_targets;
  // Optional, parallel to refine_targets: a motion that reaches each target (e.g. the sweep's vertex
  // motions); a refinement ray is then first warm-started from it. Missing or empty entries: none.
  std::vector<ocp::StanceTrajectory> refine_motions;
  double refine_tol = 1e-9;     // [apex units] outside distance below which a target is not refined
  int refine_budget = 64;       // extra rays at most (each also probed when `probe`)
  int refine_rounds = 6;
  // Branch propagation after each refinement vertex: neighbours re-solved from its motion, at most this
  // many per side (each an extra solve on the starting mesh; refined only where it reaches farther there).
  int propagate_steps = 8;
  // Worker processes for the independent solves (extremes, ray chains, sag-ray batches, the refinement of
  // every vertex to tol, probes, the sweep's two chains and its probes, refinement rounds); the vertices
  // do not depend on it (docs/ocp.md, "Every core").
  int workers = 1;
  Progress progress;  // optional: stage, done, total
};

// What the targeted refinement did.
struct BoundaryRefinement {
  int targets = 0;              // refine_targets given
  int outside_before = 0;       // targets outside the base polygon by more than refine_tol
  int outside_after = 0;        // ... and after refinement
  double max_outside_before = 0, max_outside_after = 0;  // largest outside distance [apex units]
  int rays = 0;                 // extra rays shot
  int failed_rays = 0;          // of those, failed (their vertices left out)
  int short_rays = 0;           // accepted rays whose vertex stops short of their target (target still outside)
  int propagated = 0;           // neighbouring vertices moved outward by re-solving from a refinement vertex
  int extra_solves = 0;         // solve records added (rays, finer-mesh re-solves, propagation, probes)
  int rounds = 0;
  bool budget_exhausted = false;
  double tol = 0;               // refine_tol used
};

// One optimisation of the trace (an extreme, the centre check, a ray or a probe).
struct BoundarySolve {
  std::string role;        // "extreme", "center", "ray", "refine" (a targeted-refinement ray), "propagate"
                           // (a neighbour re-solved from a refinement vertex), "probe", "sweep_max",
                           // "sweep_min", "sweep_probe"
  int index = 0;           // ray index (rays, probes) or extreme index
  double angle = 0;        // ray angle in the scaled plane [rad]
  bool ok = false;         // Ipopt converged and the re-simulation agrees
  std::string status;      // Ipopt status of the accepted (or last) attempt
  std::string guess;       // which initial guess produced it
  int attempts = 0;        // solves tried (1 = first guess worked)
  std::vector<std::string> failed_attempts;  // "guess: status" of every rejected attempt
  int iterations = 0;      // over all attempts
  double time_s = 0;       // over all attempts
  std::array<double, 3> apex{NAN, NAN, NAN};  // optimised next apex [x, xdot, y]
  double apex_error = NAN;       // vs re-simulation
  double limit_violation = NAN;  // of the replayed motion
  double constraint_violation = NAN;
  // Accuracy (vertices only): estimated discretisation error of the apex [apex units] (NaN: not estimated),
  // intervals of the reported mesh, refinement rounds and the extra solves they took.
  double error_estimate = NAN;
  int intervals = 0;
  int refinements = 0;
  int refine_solves = 0;
  std::string accuracy_note;  // why the refinement stopped short of tol (empty: it did not)
  // A vertex by its certified switching structure (structure_vertices): its arcs, e.g. "bang+ 0.031,
  // cruise+ 0.052, bang- 0.1"; its error_estimate is then the re-simulation's distance. Empty: collocation.
  std::string structure;
};

// How accurate the polygon is (BoundaryOptions::accuracy).
struct BoundaryAccuracy {
  double tol = 0;
  std::string method = "adaptive";
  bool estimated = true;           // false: uniform mesh without an estimate
  // The polygon's estimate: the larger of max_vertex_error and max_chord_sag (NaN: some vertex has none).
  double max_error_estimate = NAN;
  double max_vertex_error = NAN;   // over the vertices (NaN: some vertex has none)
  // How far the true curve may bulge beyond an edge, estimated from the turning of the neighbouring edges
  // (exact to leading order on a smooth arc; it overstates at a corner of the set) [apex units].
  double max_chord_sag = NAN;
  int intervals_min = 1 << 30, intervals_max = 0;  // of the vertices' meshes
  int refinements = 0;             // the most refinement rounds any solve took
};

// One apex speed of the slice tracer (JSON: an entry of `sweep_lines`).
struct SpeedSlice {
  double xdot = 0;               // [m/s]
  bool ok_min = false, ok_max = false;
  double y_min = NAN, y_max = NAN;  // [m] lowest and highest apex reachable at this speed
  bool probed = false;           // the middle of [y_min, y_max] was checked
  bool gap = false;              // ... and is unreachable: the line cuts the region twice
};

// What became of a boundary. ok_with_uncertain_arcs: both tracers ran and disagree somewhere by more than
// their arc tolerance (true_boundary.h); infeasible: no admissible motion reaches a next apex.
enum class BoundaryStatus { ok, ok_with_uncertain_arcs, no_touchdown, no_neutral_angle, infeasible };
std::string to_string(BoundaryStatus s);

struct BoundaryResult {
  std::string trace = "rays";  // "rays" (trace_boundary) or "sweep" (slice_boundary; the JSON's name)
  BoundaryStatus status = BoundaryStatus::ok;
  double alpha_td = 0;        // [rad]
  Region region;              // the traced polygon (empty unless status ok and >= 3 rays)
  std::vector<Point2> vertices;  // (xdot, y) per successful ray and per extreme, in angle order
  double area = 0;
  Point2 center{0, 0};
  std::array<double, 2> scale{1, 1};
  std::vector<BoundarySolve> solves;
  std::vector<ocp::StanceTrajectory> ray_motions;  // optimal motion per vertex (same order as vertices)
  std::vector<std::array<double, 3>> ray_apex;     // [x, xdot, y] per vertex
  std::vector<double> vertex_error;                // estimated discretisation error per vertex (NaN: none)
  BoundaryAccuracy accuracy;
  std::vector<std::string> warnings;               // non-star-shaped, failed rays, ...
  int failed_rays = 0;
  BoundaryRefinement refinement;
  std::vector<SpeedSlice> slices;  // slice_boundary only
  // Apex speeds where a vertical line cuts the traced polygon in more than one interval (both tracers).
  std::vector<double> cut_twice_at;
  double max_apex_error = 0;       // over accepted solves
  double max_limit_violation = 0;  // over accepted solves
  double time_s = 0;
  int iterations = 0;
};

BoundaryResult trace_boundary(const Params& p, const BoundaryOptions& o);

using ocp::ray_goal;  // the goal of one ray (ocp/stance_ocp.h)

// The slice tracer, the second one: the min- and max-speed extremes bound the speeds; at `lines` speeds
// between them (cosine-spaced, denser towards the pointed ends) the lowest and the highest
// reachable apex, each warm-started from the same bound on the neighbouring line and retried like a ray.
// Vertices: min-speed extreme, the highest apexes by rising speed, max-speed extreme, the lowest by falling
// speed. With o.probe the middle of each line's [y_min, y_max] is checked: an unreachable middle means the
// line cuts the region twice (reported as a gap and a warning). refine_targets are not used.
BoundaryResult slice_boundary(const Params& p, const BoundaryOptions& o, int lines);

// Which tracers `--trace auto` (the default) runs for a limit set: "both" for the unit limits, "rays" for the
// accelerated and ramp limits; any other `trace` ("rays", "sweep", "both") is returned as it is. The unit
// limits' optimal L_a(t) is a sequence of jumps with several branches of local optima, and there the slice
// tracer's vertices, fed to the rays as targets, lift them onto better branches (docs/ocp.md, the twelve
// cases). With the accelerated and ramp limits it found no state beyond the rays alone on any of the six
// feasible cases (it adds vertices within the rays' chord sag), and it costs two thirds of the time.
std::string resolve_trace(const std::string& trace, ocp::ActuatorLimits limits);

// The tracers that a resolved `trace` ("rays", "sweep" or "both") names, as `seahop reach --method ocp` runs
// them. `slices` holds the slice tracer's result with "both" and is empty otherwise. With both, the slice
// tracer (o.points/2 speeds, two vertices each) runs first; with feed_slices its verified vertices, and their
// motions as first warm starts, join o.refine_targets, so that a ray that stopped in a local optimum short of
// a slice vertex gets a refinement ray through it.
struct TracedBoundary {
  BoundaryResult boundary;
  BoundaryResult slices;
};
TracedBoundary run_tracers(const Params& p, BoundaryOptions o, const std::string& trace, bool feed_slices);

// Apex speeds c at which the vertical line xdot = c cuts a simple polygon in more than one interval (one c
// per stretch between consecutive distinct vertex speeds); empty for a polygon monotone in xdot.
std::vector<double> vertical_lines_cutting_twice(const std::vector<Point2>& ring);

// Step length at an interior apex (xdot, y): the min and max apex x over all admissible motions reaching it.
struct StepLengthRange {
  double xdot = 0, y = 0;
  bool ok = false;
  double x_min = NAN, x_max = NAN;  // [m] from the TD foothold
  std::string status_min, status_max;
  double apex_error = NAN;          // worst re-simulation error of the two
};
// Targets: the centre and halfway to four vertices of the traced boundary (or `targets` if non-empty).
std::vector<StepLengthRange> step_length_ranges(const Params& p, const BoundaryOptions& o, const BoundaryResult& b,
                                                std::vector<Point2> targets = {});

nlohmann::json to_json(const BoundarySolve& s);
// {trace, status, boundary {vertices, area, polygon_status, vertex_order}, center, scale, solves, verification
// {max_apex_error, max_limit_violation, accepted/failed/retried solves, failed_rays}, refinement {targets,
// outside_before, outside_after, max_outside_before, max_outside_after, rays, failed_rays, short_rays,
// propagated, extra_solves, rounds, budget_exhausted, tol}, sweep_lines (sweep only), sweep_check
// {polygon_lines_cutting_twice_at_xdot, monotone_in_xdot, probed_lines_cutting_twice}, warnings, star_shaped,
// time_s, iterations}
nlohmann::json to_json(const BoundaryResult& r);
nlohmann::json to_json(const StepLengthRange& s);

}  // namespace seahop

#pragma once
// The true reachable next-apex set as one library call: what `seahop reach --method ocp` computes and what
// the design sweep's `ocp_area` metric uses. The steps, in order:
//   1. the sampled families whose motions satisfy the limits (admissible_families), from the same apex and
//      touchdown angle, when they are compared with the boundary or used as refinement targets;
//   2. the tracers (run_tracers: rays, the slice tracer, or both, the second feeding its
//      vertices to the first), with the families' admitted apexes as targets: each one left outside gets a
//      ray of its own;
//   3. with both tracers, where they still disagree (uncertain arcs, status ok_with_uncertain_arcs);
//   4. each family against the boundary (inclusion, distance of the points outside, area ratio);
//   5. optionally, the step-length range at interior apexes.
// Numerical failures are statuses in the result, never exceptions.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "seahop/plot/svg.h"
#include "seahop/reach/boundary.h"
#include "seahop/reach/boundary_compare.h"
#include "seahop/reach/families.h"
#include "seahop/region/region.h"

namespace seahop {

struct TrueBoundaryOptions {
  BoundaryOptions boundary;  // limits, spring limit, apex, angle, rays, accuracy, workers, progress
  std::string trace = "auto";  // rays | sweep | both | auto (resolve_trace: both for unit limits, else rays)
  bool refine = true;          // the families' admitted apexes as refinement targets (with both tracers, the
                               // slice tracer's vertices too)
  bool compare = true;         // compare each admissible family with the boundary
  FamilyGrid compare_grid;     // the families' (t0, A) grid (41 x 41)
  double arc_tol = 1e-3;       // [m, m/s] with both tracers: farther apart than this is an uncertain arc
  bool step_length = true;     // the step-length range at interior apexes
};

struct TrueBoundaryResult {
  std::string trace_used;              // "rays", "sweep" or "both"
  TracedBoundary traced;               // .boundary: the polygon reported; .slices: with both tracers
  BoundaryStatus status = BoundaryStatus::ok;  // the boundary's, or ok_with_uncertain_arcs
  std::vector<FamilyRegions> families;          // the admissible families (when compared or refined)
  std::vector<FamilyComparison> comparisons;    // one per family (compare)
  std::optional<RegionComparison> cross_check;  // rays against the slice tracer (both)
  std::vector<UncertainArc> uncertain_arcs;     // (both)
  std::vector<StepLengthRange> step_lengths;    // (step_length)
};

// The sampled classes whose motions satisfy a limit set: accelerated steps satisfy all three, ramp steps the
// ramp and unit limits, unit steps only the unit (travel) limits.
std::vector<MotionClass> admissible_families(ocp::ActuatorLimits l);

TrueBoundaryResult true_boundary(const Params& p, const TrueBoundaryOptions& o);

// boundary.json without the command's own keys (preset, parameters, options): the boundary (to_json of
// BoundaryResult, with each vertex's optimal motion), the slice tracer (key `sweep`) and the cross-check
// with both, the family comparisons (inclusion, area_ratio, family_comparison) and step_length.
nlohmann::json to_json(const TrueBoundaryResult& r, double arc_tol);

// The picture: each admissible family, the boundary (black) and, with both tracers, the slice tracer
// (dashed).
SvgPlot true_boundary_figure(const TrueBoundaryResult& r, const TrueBoundaryOptions& o, const std::string& title);

// boundary.csv: index, xdot_mps, y_m, x_m, stance_duration_s per vertex.
std::string boundary_csv(const BoundaryResult& b);
// Each vertex's optimal stance (t_s, L_m, Ldot_mps, alpha_deg, alphadot_degps, La_m, dLa_mps), as CSV text in
// vertex order (vertex_NNN.csv).
std::vector<std::string> vertex_trajectory_csv(const BoundaryResult& b);

}  // namespace seahop

#pragma once
// The stance OCP (stance_ocp.h) by its switching structure: the optimal actuator motions are bang-bang
// (docs/ocp.md, "Accuracy"), so a motion is a short sequence of arcs, each with one level of the limited
// quantity, and the only unknowns are the arc durations. Where the collocation can switch only at mesh knots
// and smears every switch over an interval (an O(w^2) error per switch), an arc sequence switches at its exact
// times: its L_a(t) is an exact piecewise polynomial, its limits hold exactly, and the stance under it is
// integrated to the integrator's accuracy, not the mesh's.
//
// Accelerated limits (L_a'' the control):
//   bang   L_a'' = sign a_max;
//   cruise L_a'' = 0 at L_a' = sign v_max (entered at that speed: a junction condition);
//   rest   L_a'' = 0 at L_a = La_max (sign +1) or La_min (-1), L_a' = 0 (entered there at rest).
// Ramp limits (L_a' the control, free to jump; release_unbounded_start, so from L_a'(0+) on):
//   bang   L_a' = sign v_max;
//   rest   L_a' = 0 at a travel limit (entered there).
// Either may end on a travel limit at take-off (ArcSequence::end_at_limit), at any speed.
// Unit limits are not represented (their motions jump in L_a itself).
//
// What the structure solve does not know: which structure is optimal. It optimises the durations of a given
// sequence (read from a coarse collocation optimum, read_arcs) and checks that the result is a local optimum
// of the full problem within that structure (durations positive, every limit and inequality satisfied,
// second-order condition); certify() checks the structure itself against Pontryagin's conditions.
#include <array>
#include <string>
#include <vector>

#include "seahop/models/actuator.h"
#include "seahop/models/params.h"
#include "seahop/ocp/stance_ocp.h"

namespace seahop::ocp {

enum class ArcKind { bang, cruise, rest };
std::string to_string(ArcKind k);

struct Arc {
  ArcKind kind = ArcKind::bang;
  int sign = 1;           // +1 / -1: the level's sign (rest: the upper or lower travel limit)
  double duration = 0;    // [s]
};

struct ArcSequence {
  ActuatorLimits limits = ActuatorLimits::accel;  // accel or ramp
  std::vector<Arc> arcs;  // from touchdown (t = 0) to take-off
  // The stance ends with L_a on a travel limit (the transcription bounds L_a(T) too, and a motion that
  // would carry L_a on past the limit after take-off is free to end there at speed): +1 La_max, -1 La_min,
  // 0 free.
  int end_at_limit = 0;
  double duration() const;                    // T [s], the sum of the arcs
  std::vector<double> switch_times() const;   // the ends of every arc but the last
  std::string describe() const;               // e.g. "bang+ 0.031, cruise+ 0.052, bang- 0.1"
};

// The actuator motion of an arc sequence from rest at L_a = 0: one polynomial piece per arc, L_a held after
// the last arc. Exact, not sampled: the level of every arc holds on the whole arc.
ActuatorProfile arc_profile(const ArcSequence& s, const Params& p);

// The arc sequence of a solved collocation motion (accel or ramp): the motion sampled densely, every sample
// given the level it sits at (or none, inside a smeared switch), runs of one level merged, and each switch
// put halfway between the runs it separates. Approximate switch times: a starting point for solve_switching.
struct ArcReading {
  bool ok = false;
  ArcSequence sequence;
  std::string message;  // why not
};
ArcReading read_arcs(const StanceTrajectory& t, const Params& p);

struct SwitchingOptions {
  double step = 5e-4;       // [s] largest RK4 step of the stance integration (per arc: ceil(duration / step) steps)
  int max_iterations = 30;  // Newton-KKT iterations
  double tol = 1e-11;       // on the KKT residual (gradient of the Lagrangian, constraint values), max norm
  double min_arc = 1e-7;    // [s] an arc shorter than this after the solve: the structure is wrong
  double apex_tol = 1e-8;   // re-simulation must land this close (max over x, xdot, y) to be accepted
  StepOptions simulation;   // for the re-simulation
};

// The structure vertex: the durations of `start`'s arcs that minimise the goal's objective subject to its
// equality rows (inequality rows must hold at the optimum, inactive: no active-set changes), take-off at
// the spring's stop at T and the arcs' junction conditions, by Newton's method on the KKT conditions with
// exact second derivatives (nested ceres::Jet through a fixed-step RK4 of the templated stance rhs).
struct SwitchingSolution {
  bool ok = false;          // converged, a local optimum of the structure, limits exact, re-simulated
  std::string message;      // why not
  ArcSequence sequence;     // the optimal durations
  std::array<double, 3> apex{0, 0, 0};  // next apex [x, xdot, y] of the integrated stance
  double takeoff_vy = 0;    // COM vertical speed at take-off [m/s]
  double takeoff_spring_rate = 0;       // L_k'(T) [m/s], >= 0
  double kkt_residual = 0;  // at the last iterate
  double min_reduced_eigenvalue = 0;    // of the Lagrangian's Hessian on the constraints' null space (> 0)
  std::vector<double> multipliers;      // of the constraints, in order: junctions, take-off, equality rows
  int iterations = 0;
  int evaluations = 0;      // stance integrations (each with first and second derivatives)
  LimitViolation violation; // of arc_profile(sequence), exact per piece
  Verification verification;  // the event-located simulator under arc_profile(sequence)
  double time_s = 0;
};
SwitchingSolution solve_switching(const StanceOcp& ocp, const ApexGoal& goal, const ArcSequence& start,
                                  const SwitchingOptions& o = {});

// Pontryagin's conditions along a structure vertex, as a certificate of its structure. The adjoint of the
// structure's Lagrangian (objective, take-off, equality rows and end-on-limit condition with the solve's
// multipliers at T; the junction multipliers as jumps of the adjoint where their arcs begin) is integrated
// backward along the stance, and gives the switching function sigma(t) = dLagrangian / d(control at t):
// L_a'' under accelerated limits, L_a' under ramp limits. By the envelope theorem sigma(t) dt is the first-
// order change of the structure's optimum when a pulse of control is added at t and the durations are
// re-optimised. On an arc of sign s (a bang at +-its bound, a cruise at +-v_max, a rest on the upper or lower
// travel limit) the only admissible pulses point the other way, so the minimum principle asks
// s * sigma <= 0 on every arc, and sigma = 0 where two opposite bangs meet. A structure with an arc missing
// shows it as sigma with the wrong sign inside an arc (a switch missing in a bang, a final bang missing
// after a cruise). A first-order necessary condition: it does not compare structures (two certified ones
// are two local optima), and where a pulse would push a later cruise past v_max (not admissible after all)
// it asks more than the minimum principle, so a true optimum could be refused there.
struct Certificate {
  bool ok = false;
  std::string message;        // which condition failed, where
  double worst_sign = 0;      // max of s * sigma over every arc's RK4 nodes, over max |sigma| (<= ~0)
  double worst_switch = 0;    // max |sigma| at a switch between opposite bangs, over max |sigma|
  std::vector<double> t, sigma;  // sigma at the RK4 nodes, arc by arc (a switch time twice: either side)
  // The first arc with the wrong sign, and the span of its nodes where it is wrong [s] (-1: none).
  int wrong_arc = -1;
  double wrong_from = NAN, wrong_to = NAN;
};
// tol: on worst_sign and worst_switch (relative to max |sigma|; the adjoint is integrated by RK4 on the
// forward pass's nodes, so both hold to its accuracy).
Certificate certify(const StanceOcp& ocp, const ApexGoal& goal, const SwitchingSolution& s, double tol = 1e-6,
                    const SwitchingOptions& o = {});

// The structure vertex from a solved collocation optimum of the same goal (on a coarse mesh): the arc
// sequence read from it (read_arcs), solved and certified; while the best candidate is not certified, its
// local variants that a coarse mesh hides are solved too, and the best certified one is kept (else the best
// accepted one, else the first one's failure). Variants:
//  - where the switching function has the wrong sign on part of a bang arc, the opposite bang there (a
//    switch the coarse mesh missed: the initial set's ray at 3.5 rad, ramp limits, ends with a 0.3 ms
//    ramp back that gains 2.2e-6 along the ray);
//  - where the motion ends on a travel limit while moving onto it, a rest on that limit appended;
//  - where a bang breaks a limit at its end, the arc that holds it (accelerated limits: a cruise after a
//    bang past v_max; ramp limits: a rest after a ramp past a travel limit);
//  - where a solve shrank an arc to nothing, the same without that arc.
// `candidates` counts the solves (at most 8).
struct StructureSolution {
  SwitchingSolution best;
  Certificate certificate;  // of best
  int candidates = 0;
  double time_s = 0;        // all candidates and certificates, reading included
};
StructureSolution solve_structure(const StanceOcp& ocp, const ApexGoal& goal, const StanceTrajectory& coarse,
                                  const SwitchingOptions& o = {});

}  // namespace seahop::ocp

#pragma once
// The stance optimal-control problem of the actuated lossy SLIP (docs/model.md §1-2): from the fixed touchdown
// state, choose the actuator motion L_a(t) within the limits of one motion class and the free stance
// duration T, so that the next apex [x, xdot, y] (through the take-off and flight maps of dynamics.h)
// minimises a linear objective subject to linear apex constraints.
//
// Transcription (collocation.h): states z = [L, L', alpha, alpha', L_a, L_a'], control u = L_a'', first-order
// hold per interval. The L_a, L_a' equations are linear, so Hermite-Simpson integrates them exactly: the
// transcribed L_a(t) *is* the piecewise cubic Hermite through the knots (L_a,k, L_a',k) with L_a'' linear in
// each interval, which is what ActuatorProfile::hermite replays in the simulator. The limits therefore hold
// on the whole replayed motion, not only at knots:
//  - |L_a''| <= a_max (accel): L_a'' is linear per interval, so the bounds on u0, u1 bound it everywhere;
//  - |L_a'| <= v_max (ramp, accel): at the knots and on the middle Bernstein coefficient of the quadratic
//    L_a'(t) of each interval (convex-hull property: a sufficient, slightly conservative condition);
//  - travel: at the knots and on the two inner Bernstein coefficients of the cubic L_a(t) of each interval;
//  - unit limits (travel only): no rate limit, so L_a itself is the control (states L, L', alpha, alpha'),
//    linear per interval and free to jump at knots; a unit step is one such jump. The simulator replays a
//    jump as a cubic over 1e-9 s (ActuatorProfile::hermite needs increasing times). Take-off is a
//    retraction jump to La_min at T: L - L_f - La_min >= L_kmax + kJumpTakeoffMargin there, and the
//    apex follows with the foot picked up where it stands (leg = L), as in the simulator's jump take-off.
// Spring: Lk_min <= L_k <= L_kmax - stop_margin at every knot and Hermite-Simpson midpoint (L_k >= Lk_min only with
// spring_limit); take-off at the end: L_k(T) = L_kmax, L_k'(T) >= 0, COM vy at take-off > 0.
#include <array>
#include <string>
#include <vector>

#include "seahop/base/geometry.h"

#include "seahop/models/actuator.h"
#include "seahop/models/params.h"
#include "seahop/models/simulator.h"
#include "seahop/ocp/collocation.h"
#include "seahop/ocp/ipopt_solver.h"

namespace seahop::ocp {

// The limit sets of docs/model.md §2 on an arbitrary L_a(t).
enum class ActuatorLimits { unit, ramp, accel };
// "unit" | "ramp" | "accel"; throws InputError naming `option` otherwise.
ActuatorLimits parse_limits(const std::string& name, const std::string& option = "limits");
std::string to_string(ActuatorLimits l);
// The sampled family (MotionClass) with the same limits.
MotionClass motion_class(ActuatorLimits l);

struct StanceOcpOptions {
  ActuatorLimits limits = ActuatorLimits::accel;
  Scheme scheme = Scheme::hermite_simpson;
  int intervals = 32;
  // Normalised knot times 0 = tau_0 < ... < tau_N = 1 (mesh_refinement.h refines them); empty: uniform over
  // `intervals`.
  std::vector<double> mesh;
  bool spring_limit = false;       // enforce L_k >= Lk_min
  double min_duration = 0.01;      // [s]; the upper bound is Params::t_max
  double min_takeoff_vy = 1e-4;    // [m/s] the COM must leave the ground upwards
  // Before the end the spring must stay this far below its stop: docs/model.md takes off at the first instant
  // L_k >= L_kmax, so a stance that rests on the stop (the actuator retracting as fast as the leg
  // shortens) would take off in the simulator at once.
  double stop_margin = 1e-4;       // [m]
  // docs/model.md §2 starts every true set at rest: L_a(0) = 0, L_a'(0) = 0. Where a limit is absent that start
  // is no restriction in the limit (unit: a jump right after TD; ramp: L_a' at once at +-v_max), but the
  // transcription would enforce it over the first interval. true: free L_a(0+) (unit) and L_a'(0+) (ramp),
  // so that the sampled steps starting at t0 = 0 are representable; accel always starts at rest.
  bool release_unbounded_start = true;
  bool chain_rule_hessian = true;  // TranscriptionOptions::chain_rule_hessian (false: nested-Jet reference)
  SolverOptions solver;
  // Re-simulation: the spring constraint holds at knots and midpoints; between them the simulated L_k may dip
  // lower by O(h^2). When it does by more than spring_tol, the bound is tightened by the observed dip and the
  // problem re-solved from its solution (at most spring_rounds times).
  double spring_tol = 2e-7;  // [m]
  int spring_rounds = 8;
  StepOptions simulation;    // for the re-simulation
};

// Minimise minimise . [x, xdot, y] subject to lo <= a . [x, xdot, y] <= hi for every row.
struct ApexGoal {
  struct Row {
    std::array<double, 3> a;
    double lo, hi;
  };
  std::array<double, 3> minimise{0, 0, 0};
  std::vector<Row> rows;
};

// The goal of the ray from c at angle th in the apex plane scaled by s (xdot / s[0], y / s[1]): the apex on
// the ray, beyond c, as far as possible. The boundary tracer's vertex.
ApexGoal ray_goal(Point2 c, std::array<double, 2> s, double th);

// A stance motion on the collocation mesh.
struct StanceTrajectory {
  ActuatorLimits limits = ActuatorLimits::accel;  // which transcription it belongs to
  double duration = 0;                   // T [s]
  std::vector<double> tau;               // normalised knot times (N + 1, from 0 to 1)
  std::vector<std::array<double, 6>> z;  // knot states [L, L', alpha, alpha', L_a, L_a'], N+1 of them
  // At the start and end of each interval (N of them): L_a'' (accel, ramp), or L_a itself (unit limits,
  // where L_a is the control, linear per interval and free to jump at knots).
  std::vector<std::array<double, 2>> u;
  // Unit limits: at T the actuator jumps to this length (La_min), which takes off at once; NaN otherwise.
  double takeoff_jump_to = NAN;
  // Multipliers of the solve that produced it: a warm start for a neighbouring problem of the same shape.
  Multipliers duals;
  bool empty() const { return z.empty(); }
  int intervals() const { return static_cast<int>(u.size()); }
  double time(int k) const { return duration * (tau.empty() ? double(k) / intervals() : tau[k]); }
  double step(int k) const { return time(k + 1) - time(k); }  // length of interval k [s]
};

// The limits a replayed motion breaks, each as an amount >= 0 in its unit.
struct LimitViolation {
  double travel = 0;  // [m]
  double speed = 0;   // [m/s]
  double accel = 0;   // [m/s^2]
  double spring = 0;  // [m], only with the spring limit
  double max() const;
};

// Re-simulation of a solution through apex_step.
struct Verification {
  bool ran = false;
  StepStatus status = StepStatus::ok;
  std::array<double, 3> apex{0, 0, 0};  // simulated next apex [x, xdot, y]
  double apex_error = 0;                // max |simulated - optimised| over [x, xdot, y]
  double min_spring_length = 0;         // [m]
  double stance_time = 0;               // [s]
  LimitViolation violation;
  bool ok(double apex_tol = 1e-4, double limit_tol = 1e-6) const {
    return ran && status == StepStatus::ok && apex_error < apex_tol && violation.max() < limit_tol;
  }
};

struct StanceSolution {
  Summary summary;
  StanceTrajectory trajectory;
  std::array<double, 3> apex{0, 0, 0};  // next apex [x, xdot, y] predicted by the collocation
  double takeoff_vy = 0;                // COM vertical speed at take-off [m/s]
  double spring_margin = 0;             // final tightening of the spring bound [m]
  Verification verification;
  bool ok() const { return summary.success() && verification.ok(); }
};

class StanceOcp {
 public:
  // alpha_td [rad]; the touchdown state is fixed from touchdown(p, xdot, y, alpha_td).
  StanceOcp(const Params& p, double xdot, double y, double alpha_td, const StanceOcpOptions& o = {});

  bool has_touchdown() const { return td_.ok; }
  const Touchdown& touchdown_state() const { return td_; }
  const StanceOcpOptions& options() const { return opt_; }
  // The normalised knot times of this problem's mesh.
  const std::vector<double>& mesh() const { return tau_; }
  int intervals() const { return static_cast<int>(tau_.size()) - 1; }
  // The same problem on another mesh (normalised knot times, see StanceOcpOptions::mesh).
  StanceOcp on_mesh(std::vector<double> tau) const;
  const Params& params() const { return p_; }
  // The apex the stance starts from and the touchdown angle (for re-simulating a motion from it).
  double apex_speed() const { return xdot_; }
  double apex_height() const { return y_; }
  double alpha_td() const { return alpha_td_; }

  // A guess on this problem's mesh from simulating the stance with a given motion (fixed-step RK4 of
  // stance_rhs until the spring reaches its stop). Empty if that motion does not take off.
  StanceTrajectory guess(const ActuatorProfile& La) const;
  // The passive motion L_a = 0.
  StanceTrajectory passive_guess() const { return guess(ActuatorProfile::none()); }

  // Solves from a guess (resampled to this mesh if it has another number of intervals), then re-simulates.
  // Never throws for numerical trouble: see Summary::status and Verification.
  // warm_start: the guess is close to the solution (a neighbouring boundary point): start with a small barrier.
  // solver: options for this solve instead of options().solver (e.g. a re-solve's smaller barrier).
  StanceSolution solve(const ApexGoal& goal, const StanceTrajectory& guess, bool warm_start = false,
                       const SolverOptions* solver = nullptr) const;

  // The NLP this problem solves, for tests and benchmarks (spring bound tightened by margin).
  Nlp build_nlp(const ApexGoal& goal, const StanceTrajectory& guess, double spring_margin = 0) const;
  // Collocation apex [x, xdot, y, vy_TO] of a trajectory's last knot.
  std::array<double, 4> apex_of(const StanceTrajectory& t) const;

 private:
  Params p_;
  double xdot_, y_, alpha_td_;
  StanceOcpOptions opt_;
  Touchdown td_;
  std::vector<double> tau_;
};

// (1 - f) a + f b, knot by knot on a's mesh (b resampled onto it), duration likewise; no multipliers. A guess
// for a point between two solved apexes (a probe halfway between the centre and a vertex).
StanceTrajectory blend(const StanceTrajectory& a, const StanceTrajectory& b, double f);

// The motion the simulator replays: the cubic Hermite through the knots (t_k, L_a,k, L_a',k); for unit
// limits the piecewise-linear control, each jump replayed over kJumpDuration.
constexpr double kJumpDuration = 1e-9;  // [s]
// The take-off jump must carry the spring past its stop by this much [m] (the simulator needs "past").
constexpr double kJumpTakeoffMargin = 1e-7;
ActuatorProfile actuator_profile(const StanceTrajectory& t);
// Limits of `limits` broken by a replayed motion over [0, t_end], found exactly per cubic piece.
LimitViolation profile_violation(const ActuatorProfile& La, double t_end, const Params& p, ActuatorLimits limits);
// Re-simulates a trajectory from the apex (xdot, y) and compares with the predicted apex.
Verification resimulate(const Params& p, double xdot, double y, double alpha_td, ActuatorLimits limits,
                        bool spring_limit, const StanceTrajectory& t, const std::array<double, 3>& apex,
                        const StepOptions& sim = {});

}  // namespace seahop::ocp

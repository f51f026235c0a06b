// The stance NLP on top of the generic transcription: the hopper's stance as a system (stance_rhs from
// dynamics.h plus the actuator chain L_a' = v, v' = u), its limits, take-off and apex blocks, and one set-up
// for every limit set, with the unit limits' differences (L_a as the control, free to jump, take-off by a
// retraction jump) where they apply.
#include "stance_nlp.h"

#include <array>
#include <cmath>
#include <memory>
#include <string>
#include <vector>

#include "seahop/models/dynamics.h"
#include "seahop/ocp/autodiff_block.h"
#include "seahop/ocp/collocation.h"
#include "trajectory_resample.h"

namespace seahop::ocp::internal {
namespace {

// The body rows d/dt [L, L', alpha, alpha'] of both stance systems, for actuator length La (eqs. 3-4).
template <class T>
void body_rhs(const T* z, const T& La, const Params& p, T* zd) {
  const Vec4<T> d = stance_rhs<T>(Vec4<T>(z[0], z[1], z[2], z[3]), La, p);
  for (int i = 0; i < 4; ++i) zd[i] = d[i];
}

// z = [L, L', alpha, alpha', L_a, L_a'], u = L_a''; path output: the spring length.
struct HopperStance {
  static constexpr int kStates = 6, kControls = 1, kPath = 1;
  // Curved in [L, L', alpha, alpha'] only: L_a enters through the spring force, linear in it (Hooke), and
  // the spring length; L_a' and L_a'' as the rows d L_a = L_a', d L_a' = L_a''. The Hessian's nested Jets
  // then carry 4 inputs, not 7 (hermite_simpson_block.h); StanceOcp.ChainRuleHessianEqualsNestedJetHessian
  // fails should that ever stop being true.
  static constexpr int kCurvedInputs = 4;
  Params p;
  template <class T>
  void rhs(const T* z, const T* u, T* zd) const {
    body_rhs(z, z[4], p, zd);
    zd[4] = z[5];
    zd[5] = u[0];
  }
  template <class T>
  void path(const T* z, const T*, T* out) const {
    out[0] = spring_length<T>(z[0], z[4], p);
  }
};

// Unit limits (travel only): L_a itself is the control, linear in each interval and free to jump at knots,
// so a unit step is represented exactly; z = [L, L', alpha, alpha'].
struct HopperStanceDirect {
  static constexpr int kStates = 4, kControls = 1, kPath = 1;
  static constexpr int kCurvedInputs = 4;  // as HopperStance: affine in the control L_a
  Params p;
  template <class T>
  void rhs(const T* z, const T* u, T* zd) const {
    body_rhs(z, u[0], p, zd);
  }
  template <class T>
  void path(const T* z, const T* u, T* out) const {
    out[0] = spring_length<T>(z[0], u[0], p);
  }
};

// Inner Bernstein coefficients of the interval's cubic L_a and quadratic L_a' (inputs La_k, v_k, u0,
// La_k+1, v_k+1, T): the whole curve lies in the hull of its coefficients.
struct ActuatorHull {
  double fraction;  // h / T
  template <class T>
  void operator()(const T* in, T* out) const {
    const T h = in[5] * fraction;
    out[0] = in[0] + h * in[1] / 3.0;
    out[1] = in[3] - h * in[4] / 3.0;
    out[2] = in[1] + h * in[2] / 2.0;
  }
};

template <class T>
Vec4<T> apex_at(const T* z, const Params& p) {
  const Vec4<T> s(z[0], z[1], z[2], z[3]);
  const T leg = p.L_f + z[4] + p.Lk_max();  // docs/model.md §1: leg length at take-off
  return takeoff_to_apex<T>(s, leg, p);
}

// Unit limits take off by a retraction jump at T (see actuator_as_control): the foot is picked up where it
// stands, so the leg at take-off is the body's distance L from it (as in the simulator's jump take-off).
template <class T>
Vec4<T> apex_after_jump(const T* z, const Params& p) {
  const Vec4<T> s(z[0], z[1], z[2], z[3]);
  return takeoff_to_apex<T>(s, z[0], p);
}

// Unit-limits take-off at the last knot (inputs z_N = [L, L', alpha, alpha']): a full retraction there
// must carry the spring past its stop, and the COM must rise.
struct TakeoffByJump {
  static constexpr int kIn = 4, kOut = 2;
  Params p;
  template <class T>
  void operator()(const T* z, T* out) const {
    out[0] = z[0] - (p.L_f + p.La_min + p.Lk_max());  // spring length after the jump, minus its stop
    out[1] = apex_after_jump(z, p)[3];
  }
};

// Take-off at the last knot: spring on its stop, rising, and a flight.
struct Takeoff {
  static constexpr int kIn = 6, kOut = 3;
  Params p;
  template <class T>
  void operator()(const T* z, T* out) const {
    out[0] = spring_length<T>(z[0], z[4], p) - p.Lk_max();
    out[1] = z[1] - z[5];  // L_k' = L' - L_a'
    out[2] = apex_at(z, p)[3];
  }
};

// a . [x, xdot, y] of the next apex from the last knot: z = [L, L', alpha, alpha', L_a, L_a'], or for the
// unit limits' jump take-off (AfterJump) z = [L, L', alpha, alpha'].
template <bool AfterJump = false>
struct ApexLinear {
  static constexpr int kIn = AfterJump ? 4 : 6, kOut = 1;
  Params p;
  std::array<double, 3> a;
  template <class T>
  void operator()(const T* z, T* out) const {
    Vec4<T> apex;
    if constexpr (AfterJump)
      apex = apex_after_jump(z, p);
    else
      apex = apex_at(z, p);
    out[0] = a[0] * apex[0] + a[1] * apex[1] + a[2] * apex[2];
  }
};

// What every limit set shares: the mesh, the free duration, the body's state bounds and the spring's.
TranscriptionOptions shared_transcription(const StanceOcp& ocp, const StanceTrajectory& guess, double margin) {
  const Params& p = ocp.params();
  const StanceOcpOptions& opt = ocp.options();
  TranscriptionOptions o;
  o.scheme = opt.scheme;
  o.chain_rule_hessian = opt.chain_rule_hessian;
  o.intervals = ocp.intervals();
  o.mesh = ocp.mesh();
  o.duration_lo = opt.min_duration;
  o.duration_hi = p.t_max;
  o.duration_init = guess.empty() ? 0.2 : guess.duration;
  // L > 0 keeps eq. (3) finite; 0 < alpha < pi keeps the body above the ground.
  o.state_lo = {0.05 * p.L0, -kInf, 0.0, -kInf};
  o.state_hi = {2.0 * p.L0 + p.La_max, kInf, M_PI, kInf};
  o.path_lo = {opt.spring_limit ? p.Lk_min + margin : -kInf};
  o.path_hi = {p.Lk_max() - opt.stop_margin};
  return o;
}

// Accelerated and ramp limits: L_a and L_a' are states, bounded at the knots (between them by the actuator
// hull), and L_a'' is the control.
void actuator_as_states(TranscriptionOptions& o, const StanceOcp& ocp) {
  const Params& p = ocp.params();
  const bool a_bounded = ocp.options().limits == ActuatorLimits::accel;
  o.state_lo.insert(o.state_lo.end(), {p.La_min, -p.v_max});
  o.state_hi.insert(o.state_hi.end(), {p.La_max, p.v_max});
  o.control_lo = {a_bounded ? -p.a_max : -kInf};
  o.control_hi = {a_bounded ? p.a_max : kInf};
  o.path_first_knot = 1;                  // knot 0 is the fixed touchdown state
  o.path_last_knot = ocp.intervals() - 1;  // knot N is take-off, constrained below
  o.defect_power = {0, 0, 0, 0, 2, 1};    // L_a defect in m/s^2, L_a' defect in m/s^2 (see collocation.h)
}

// Unit limits: L_a itself is the control, within its travel and free to jump at knots.
void actuator_as_control(TranscriptionOptions& o, const StanceOcp& ocp) {
  const Params& p = ocp.params();
  o.control_lo = {p.La_min};
  o.control_hi = {p.La_max};
  // A jump at the touchdown instant (a unit step at t0 = 0) is the limit of admissible motions: with
  // release_unbounded_start L_a(0+) is free, and the spring must then leave its stop at once (knot 0's path).
  o.path_first_knot = ocp.options().release_unbounded_start ? 0 : 1;
  // Take-off is a retraction jump to La_min at T (docs/model.md allows jumps under unit limits; the simulator
  // takes off at once when a jump carries the spring past its stop). A take-off with the spring reaching
  // its stop by itself is the limit of these, and the jump keeps the replay from grazing the stop: before
  // T, up to and including T-, the spring stays below it.
  o.path_last_knot = ocp.intervals();
  o.path_both_sides = true;
}

// Fixed touchdown state, L_a(0) = 0, L_a'(0) = 0; where a limit is absent, release_unbounded_start frees
// the start that limit would otherwise force to take one interval.
void fix_touchdown(Nlp& nlp, const StanceLayout& l, const StanceOcp& ocp) {
  const Vec4<double>& td = ocp.touchdown_state().state;
  const StanceOcpOptions& opt = ocp.options();
  for (int i = 0; i < 4; ++i) nlp.set_bounds(l.state(0, i), td[i], td[i]);
  if (l.actuator_is_control()) {
    if (!opt.release_unbounded_start) nlp.set_bounds(l.input(0, 0), 0.0, 0.0);  // L_a(0) = 0
    return;
  }
  nlp.set_bounds(l.actuator(0), 0.0, 0.0);
  nlp.set_bounds(l.actuator_rate(0), 0.0, 0.0);
  // With unbounded L_a'' (ramp limits) any L_a'(0+) within v_max is the limit of admissible motions (a ramp
  // step at t0 = 0).
  const double v_max = ocp.params().v_max;
  if (opt.limits != ActuatorLimits::accel && opt.release_unbounded_start)
    nlp.set_bounds(l.actuator_rate(0), -v_max, v_max);
}

// Travel and rate limits between the knots, on the Bernstein coefficients of each interval's L_a and L_a'.
void add_actuator_hulls(Nlp& nlp, const StanceLayout& l, const StanceOcp& ocp) {
  const Params& p = ocp.params();
  const std::vector<double>& tau = ocp.mesh();
  std::shared_ptr<const Block> hull;
  for (int k = 0; k < l.intervals(); ++k) {
    if (!hull || k == 0 || tau[k + 1] - tau[k] != tau[k] - tau[k - 1])
      hull = make_autodiff_block<6, 3>(ActuatorHull{tau[k + 1] - tau[k]});
    nlp.add_constraint({"actuator_hull[" + std::to_string(k) + "]", hull, l.actuator_hull(k),
                        {p.La_min, p.La_min, -p.v_max}, {p.La_max, p.La_max, p.v_max}});
  }
}

void add_takeoff(Nlp& nlp, const StanceLayout& l, const StanceOcp& ocp) {
  const Params& p = ocp.params();
  const double vy = ocp.options().min_takeoff_vy;
  if (l.actuator_is_control())
    nlp.add_constraint({"takeoff", make_autodiff_block<TakeoffByJump::kIn, TakeoffByJump::kOut>(TakeoffByJump{p}),
                        l.takeoff(), {kJumpTakeoffMargin, vy}, {kInf, kInf}});
  else
    nlp.add_constraint({"takeoff", make_autodiff_block<Takeoff::kIn, Takeoff::kOut>(Takeoff{p}), l.takeoff(),
                        {0.0, 0.0, vy}, {0.0, kInf, kInf}});
}

// The apex rows and the objective, from the last knot (after the take-off jump under unit limits).
template <bool AfterJump>
void add_apex_goal(Nlp& nlp, const StanceLayout& l, const Params& p, const ApexGoal& goal) {
  using Apex = ApexLinear<AfterJump>;
  const std::vector<int> last = l.takeoff();
  for (size_t r = 0; r < goal.rows.size(); ++r)
    nlp.add_constraint({"apex_row[" + std::to_string(r) + "]",
                        make_autodiff_block<Apex::kIn, Apex::kOut>(Apex{p, goal.rows[r].a}), last,
                        {goal.rows[r].lo}, {goal.rows[r].hi}});
  nlp.add_cost({"apex_objective", make_autodiff_block<Apex::kIn, Apex::kOut>(Apex{p, goal.minimise}), last, 1.0});
}

}  // namespace

std::array<double, 4> collocation_apex(const StanceTrajectory& t, const Params& p) {
  const std::array<double, 6>& z = t.z.back();
  const Vec4<double> a = t.limits == ActuatorLimits::unit ? apex_after_jump(z.data(), p) : apex_at(z.data(), p);
  return {a[0], a[1], a[2], a[3]};
}

StanceNlp build_stance_nlp(const StanceOcp& ocp, const ApexGoal& goal, const StanceTrajectory& guess,
                           double spring_margin) {
  const Params& p = ocp.params();
  const ActuatorLimits limits = ocp.options().limits;
  const bool unit = limits == ActuatorLimits::unit;
  TranscriptionOptions o = shared_transcription(ocp, guess, spring_margin);
  Nlp nlp;
  Mesh m;
  if (unit) {
    actuator_as_control(o, ocp);
    m = transcribe(nlp, HopperStanceDirect{p}, o);
  } else {
    actuator_as_states(o, ocp);
    m = transcribe(nlp, HopperStance{p}, o);
  }
  const StanceLayout layout(m, limits);
  fix_touchdown(nlp, layout, ocp);
  if (!unit) add_actuator_hulls(nlp, layout, ocp);
  add_takeoff(nlp, layout, ocp);
  if (unit)
    add_apex_goal<true>(nlp, layout, p, goal);
  else
    add_apex_goal<false>(nlp, layout, p, goal);
  if (!guess.empty()) layout.start_from(nlp, resample(guess, ocp.mesh()));
  return {std::move(nlp), layout};
}

}  // namespace seahop::ocp::internal

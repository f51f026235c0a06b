// The stance OCP on top of the generic transcription: the hopper's system (stance_rhs from dynamics.h plus
// the actuator chain L_a' = v, v' = u), its limits, take-off and apex blocks.
#include "seahop/ocp/stance_ocp.h"

#include <algorithm>
#include <cmath>

#include "seahop/models/dynamics.h"
#include "seahop/base/errors.h"

namespace seahop::ocp {

ActuatorLimits parse_limits(const std::string& name, const std::string& option) {
  if (name == "unit") return ActuatorLimits::unit;
  if (name == "ramp") return ActuatorLimits::ramp;
  if (name == "accel") return ActuatorLimits::accel;
  throw InputError(option + ": expected accel, ramp or unit, got '" + name + "'");
}

std::string to_string(ActuatorLimits l) {
  switch (l) {
    case ActuatorLimits::unit: return "unit";
    case ActuatorLimits::ramp: return "ramp";
    case ActuatorLimits::accel: return "accel";
  }
  return "accel";
}

MotionClass motion_class(ActuatorLimits l) {
  switch (l) {
    case ActuatorLimits::unit: return MotionClass::unit;
    case ActuatorLimits::ramp: return MotionClass::ramp;
    case ActuatorLimits::accel: return MotionClass::accel;
  }
  return MotionClass::accel;
}

double LimitViolation::max() const { return std::max({travel, speed, accel, spring}); }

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

// Unit limits take off by a retraction jump at T (see build_nlp_unit): the foot is picked up where it
// stands, so the leg at take-off is the body's distance L from it (as in the simulator's jump take-off).
template <class T>
Vec4<T> apex_after_jump(const T* z, const Params& p) {
  const Vec4<T> s(z[0], z[1], z[2], z[3]);
  return takeoff_to_apex<T>(s, z[0], p);
}

// Unit-limits take-off at the last knot (inputs z_N = [L, L', alpha, alpha']): a full retraction there
// must carry the spring past its stop, and the COM must rise.
struct TakeoffByJump {
  Params p;
  template <class T>
  void operator()(const T* z, T* out) const {
    out[0] = z[0] - (p.L_f + p.La_min + p.Lk_max());  // spring length after the jump, minus its stop
    out[1] = apex_after_jump(z, p)[3];
  }
};


// Take-off at the last knot: spring on its stop, rising, and a flight.
struct Takeoff {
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

double lerp(double a, double b, double f) { return a + (b - a) * f; }

// Resamples a trajectory onto the mesh tau (normalised knot times): knot states linear in normalised time
// between the old knots, controls linear within the old interval (their first-order hold), so that a
// refined mesh starts from the same motion.
StanceTrajectory resample(const StanceTrajectory& g, const std::vector<double>& tau) {
  std::vector<double> old = g.tau;
  const int M = g.intervals();
  if (old.empty())
    for (int k = 0; k <= M; ++k) old.push_back(double(k) / M);
  if (old == tau) return g;
  StanceTrajectory r;
  r.limits = g.limits;
  r.duration = g.duration;
  r.tau = tau;
  r.takeoff_jump_to = g.takeoff_jump_to;
  // Interval of the old mesh holding s (the one that starts at s for a knot; `left`: the one that ends there).
  auto locate = [&](double s, bool left) {
    int i = static_cast<int>(std::upper_bound(old.begin(), old.end(), s) - old.begin()) - 1;
    if (left && i > 0 && old[i] >= s) --i;
    return std::clamp(i, 0, M - 1);
  };
  const int N = static_cast<int>(tau.size()) - 1;
  for (int k = 0; k <= N; ++k) {
    const int i = locate(tau[k], false);
    const double f = std::clamp((tau[k] - old[i]) / (old[i + 1] - old[i]), 0.0, 1.0);
    std::array<double, 6> z;
    for (int c = 0; c < 6; ++c) z[c] = lerp(g.z[i][c], g.z[i + 1][c], f);
    r.z.push_back(z);
  }
  auto control = [&](double s, bool left) {
    const int i = locate(s, left);
    const double f = std::clamp((s - old[i]) / (old[i + 1] - old[i]), 0.0, 1.0);
    return lerp(g.u[i][0], g.u[i][1], f);
  };
  for (int k = 0; k < N; ++k) r.u.push_back({control(tau[k], false), control(tau[k + 1], true)});
  return r;
}

}  // namespace

StanceTrajectory blend(const StanceTrajectory& a, const StanceTrajectory& b, double f) {
  if (a.empty() || b.empty() || a.limits != b.limits) return a;
  std::vector<double> tau = a.tau;
  if (tau.empty())
    for (int k = 0; k <= a.intervals(); ++k) tau.push_back(double(k) / a.intervals());
  StanceTrajectory r = resample(a, tau);
  const StanceTrajectory c = resample(b, tau);
  r.duration = lerp(a.duration, b.duration, f);
  for (size_t k = 0; k < r.z.size(); ++k)
    for (size_t i = 0; i < r.z[k].size(); ++i) r.z[k][i] = lerp(r.z[k][i], c.z[k][i], f);
  for (size_t k = 0; k < r.u.size(); ++k)
    for (size_t s = 0; s < r.u[k].size(); ++s) r.u[k][s] = lerp(r.u[k][s], c.u[k][s], f);
  r.duals = {};
  return r;
}

StanceOcp::StanceOcp(const Params& p, double xdot, double y, double alpha_td, const StanceOcpOptions& o)
    : p_(p), xdot_(xdot), y_(y), alpha_td_(alpha_td), opt_(o) {
  if (o.mesh.empty() && o.intervals < 2)
    throw InputError("intervals: expected at least 2, got " + std::to_string(o.intervals));
  TranscriptionOptions t;
  t.intervals = o.intervals;
  t.mesh = o.mesh;
  try {
    tau_ = knot_times(t);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("mesh: ") + e.what());
  }
  if (tau_.size() < 3) throw InputError("mesh: expected at least 2 intervals");
  td_ = touchdown(p, xdot, y, alpha_td);
}

StanceOcp StanceOcp::on_mesh(std::vector<double> tau) const {
  StanceOcpOptions o = opt_;
  o.mesh = std::move(tau);
  return StanceOcp(p_, xdot_, y_, alpha_td_, o);
}

StanceTrajectory StanceOcp::guess(const ActuatorProfile& La) const {
  StanceTrajectory g;
  if (!td_.ok) return g;
  const int N = intervals();
  const double dt = 2e-4;
  auto f = [&](double t, const Vec4<double>& s) { return stance_rhs<double>(s, La.position(t), p_); };
  std::vector<Vec4<double>> samples{td_.state};
  Vec4<double> s = td_.state;
  double t = 0, T = -1;
  while (t < p_.t_max) {
    const Vec4<double> k1 = f(t, s), k2 = f(t + dt / 2, s + dt / 2 * k1), k3 = f(t + dt / 2, s + dt / 2 * k2),
                       k4 = f(t + dt, s + dt * k3);
    const Vec4<double> s1 = s + dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    const double lk0 = spring_length(s[kL], La.position(t), p_), lk1 = spring_length(s1[kL], La.position(t + dt), p_);
    samples.push_back(s1);
    if (s1[kL] * std::sin(s1[kAlpha]) <= 0) return g;  // fell
    if (t > 10 * dt && lk1 >= p_.Lk_max()) {
      const double frac = lk1 > lk0 ? std::clamp((p_.Lk_max() - lk0) / (lk1 - lk0), 0.0, 1.0) : 1.0;
      T = t + frac * dt;
      break;
    }
    s = s1;
    t += dt;
  }
  if (T <= 0) return g;
  g.duration = T;
  g.tau = tau_;
  const bool v_bounded = opt_.limits != ActuatorLimits::unit;
  const bool a_bounded = opt_.limits == ActuatorLimits::accel;
  for (int k = 0; k <= N; ++k) {
    const double tk = T * tau_[k];
    const double q = tk / dt;
    const size_t i = std::min(static_cast<size_t>(q), samples.size() - 2);
    const double fr = std::clamp(q - i, 0.0, 1.0);
    const Vec4<double> sk = samples[i] + fr * (samples[i + 1] - samples[i]);
    double v = La.velocity(tk);
    if (v_bounded) v = std::clamp(v, -p_.v_max, p_.v_max);
    g.z.push_back({sk[0], sk[1], sk[2], sk[3], std::clamp(La.position(tk), p_.La_min, p_.La_max), v});
  }
  g.limits = opt_.limits;
  for (int k = 0; k < N; ++k) {
    if (opt_.limits == ActuatorLimits::unit) {  // the control is L_a itself
      g.u.push_back({std::clamp(La.position(T * tau_[k]), p_.La_min, p_.La_max),
                     std::clamp(La.position(T * tau_[k + 1] - 1e-12), p_.La_min, p_.La_max)});
      continue;
    }
    double u0 = La.acceleration(T * tau_[k]), u1 = La.acceleration(T * tau_[k + 1] - 1e-12);
    if (a_bounded) {
      u0 = std::clamp(u0, -p_.a_max, p_.a_max);
      u1 = std::clamp(u1, -p_.a_max, p_.a_max);
    }
    g.u.push_back({u0, u1});
  }
  return g;
}

Nlp StanceOcp::build_nlp_unit(const ApexGoal& goal, const StanceTrajectory& guess, double margin) const {
  const int N = intervals();
  Nlp nlp;
  TranscriptionOptions o;
  o.scheme = opt_.scheme;
  o.chain_rule_hessian = opt_.chain_rule_hessian;
  o.intervals = N;
  o.mesh = tau_;
  o.duration_lo = opt_.min_duration;
  o.duration_hi = p_.t_max;
  o.duration_init = guess.empty() ? 0.2 : guess.duration;
  o.state_lo = {0.05 * p_.L0, -kInf, 0.0, -kInf};
  o.state_hi = {2.0 * p_.L0 + p_.La_max, kInf, M_PI, kInf};
  o.control_lo = {p_.La_min};
  o.control_hi = {p_.La_max};
  o.path_lo = {opt_.spring_limit ? p_.Lk_min + margin : -kInf};
  o.path_hi = {p_.Lk_max() - opt_.stop_margin};
  // A jump at the touchdown instant (a unit step at t0 = 0) is the limit of admissible motions: with
  // release_unbounded_start L_a(0+) is free, and the spring must then leave its stop at once (knot 0's path).
  o.path_first_knot = opt_.release_unbounded_start ? 0 : 1;
  // Take-off is a retraction jump to La_min at T (docs/model.md allows jumps under unit limits; the simulator
  // takes off at once when a jump carries the spring past its stop). A take-off with the spring reaching
  // its stop by itself is the limit of these, and the jump keeps the replay from grazing the stop: before
  // T, up to and including T-, the spring stays below it.
  o.path_last_knot = N;
  o.path_both_sides = true;
  const Mesh m = transcribe(nlp, HopperStanceDirect{p_}, o);
  for (int i = 0; i < 4; ++i) nlp.set_bounds(m.state(0, i), td_.state[i], td_.state[i]);
  if (!opt_.release_unbounded_start) nlp.set_bounds(m.control(0, 0, 0), 0.0, 0.0);  // L_a(0) = 0

  std::vector<int> last;
  for (int i = 0; i < 4; ++i) last.push_back(m.state(N, i));
  nlp.add_constraint({"takeoff", make_autodiff_block<4, 2>(TakeoffByJump{p_}), last,
                      {kJumpTakeoffMargin, opt_.min_takeoff_vy}, {kInf, kInf}});
  for (size_t r = 0; r < goal.rows.size(); ++r)
    nlp.add_constraint({"apex_row[" + std::to_string(r) + "]",
                        make_autodiff_block<4, 1>(ApexLinear<true>{p_, goal.rows[r].a}), last, {goal.rows[r].lo},
                        {goal.rows[r].hi}});
  nlp.add_cost({"apex_objective", make_autodiff_block<4, 1>(ApexLinear<true>{p_, goal.minimise}), last, 1.0});
  if (!guess.empty()) {
    const StanceTrajectory g = resample(guess, tau_);
    for (int k = 0; k <= N; ++k)
      for (int i = 0; i < 4; ++i) nlp.set_initial(m.state(k, i), g.z[k][i]);
    for (int k = 0; k < N; ++k)
      for (int s = 0; s < 2; ++s)
        nlp.set_initial(m.control(k, s, 0), g.limits == ActuatorLimits::unit ? g.u[k][s] : g.z[k + s][4]);
    nlp.set_initial(m.duration, g.duration);
  }
  return nlp;
}

Nlp StanceOcp::build_nlp(const ApexGoal& goal, const StanceTrajectory& guess, double margin) const {
  if (opt_.limits == ActuatorLimits::unit) return build_nlp_unit(goal, guess, margin);
  const int N = intervals();
  const bool v_bounded = opt_.limits != ActuatorLimits::unit;
  const bool a_bounded = opt_.limits == ActuatorLimits::accel;
  Nlp nlp;
  TranscriptionOptions o;
  o.scheme = opt_.scheme;
  o.chain_rule_hessian = opt_.chain_rule_hessian;
  o.intervals = N;
  o.mesh = tau_;
  o.duration_lo = opt_.min_duration;
  o.duration_hi = p_.t_max;
  o.duration_init = guess.empty() ? 0.2 : guess.duration;
  // L > 0 keeps eq. (3) finite; 0 < alpha < pi keeps the body above the ground.
  o.state_lo = {0.05 * p_.L0, -kInf, 0.0, -kInf, p_.La_min, v_bounded ? -p_.v_max : -kInf};
  o.state_hi = {2.0 * p_.L0 + p_.La_max, kInf, M_PI, kInf, p_.La_max, v_bounded ? p_.v_max : kInf};
  o.control_lo = {a_bounded ? -p_.a_max : -kInf};
  o.control_hi = {a_bounded ? p_.a_max : kInf};
  o.path_lo = {opt_.spring_limit ? p_.Lk_min + margin : -kInf};
  o.path_hi = {p_.Lk_max() - opt_.stop_margin};
  o.path_first_knot = 1;      // knot 0 is the fixed touchdown state
  o.path_last_knot = N - 1;   // knot N is take-off, constrained below
  o.defect_power = {0, 0, 0, 0, 2, 1};  // L_a defect in m/s^2, L_a' defect in m/s^2 (see collocation.h)
  const Mesh m = transcribe(nlp, HopperStance{p_}, o);

  // Fixed touchdown state, L_a(0) = 0, L_a'(0) = 0; with unbounded L_a'' (ramp limits) any L_a'(0+) within
  // v_max is the limit of admissible motions (a ramp step at t0 = 0), so release_unbounded_start frees it.
  const std::array<double, 6> z0{td_.state[0], td_.state[1], td_.state[2], td_.state[3], 0.0, 0.0};
  for (int i = 0; i < 6; ++i) nlp.set_bounds(m.state(0, i), z0[i], z0[i]);
  if (!a_bounded && opt_.release_unbounded_start) nlp.set_bounds(m.state(0, 5), -p_.v_max, p_.v_max);

  const double big = kInf;
  std::shared_ptr<const Block> hull;
  for (int k = 0; k < N; ++k) {
    if (!hull || k == 0 || tau_[k + 1] - tau_[k] != tau_[k] - tau_[k - 1])
      hull = make_autodiff_block<6, 3>(ActuatorHull{tau_[k + 1] - tau_[k]});
    nlp.add_constraint({"actuator_hull[" + std::to_string(k) + "]", hull,
                        {m.state(k, 4), m.state(k, 5), m.control(k, 0, 0), m.state(k + 1, 4), m.state(k + 1, 5),
                         m.duration},
                        {p_.La_min, p_.La_min, v_bounded ? -p_.v_max : -big},
                        {p_.La_max, p_.La_max, v_bounded ? p_.v_max : big}});
  }

  std::vector<int> last;
  for (int i = 0; i < 6; ++i) last.push_back(m.state(N, i));
  nlp.add_constraint({"takeoff", make_autodiff_block<6, 3>(Takeoff{p_}), last, {0.0, 0.0, opt_.min_takeoff_vy},
                      {0.0, kInf, kInf}});
  for (size_t r = 0; r < goal.rows.size(); ++r)
    nlp.add_constraint({"apex_row[" + std::to_string(r) + "]",
                        make_autodiff_block<6, 1>(ApexLinear<>{p_, goal.rows[r].a}), last, {goal.rows[r].lo},
                        {goal.rows[r].hi}});
  nlp.add_cost({"apex_objective", make_autodiff_block<6, 1>(ApexLinear<>{p_, goal.minimise}), last, 1.0});

  if (!guess.empty()) {
    const StanceTrajectory g = resample(guess, tau_);
    for (int k = 0; k <= N; ++k)
      for (int i = 0; i < 6; ++i) nlp.set_initial(m.state(k, i), g.z[k][i]);
    // A unit-limits trajectory carries L_a, not L_a'', in u: start from zero acceleration then.
    for (int k = 0; k < N; ++k)
      for (int s = 0; s < 2; ++s)
        nlp.set_initial(m.control(k, s, 0), g.limits == ActuatorLimits::unit ? 0.0 : g.u[k][s]);
    nlp.set_initial(m.duration, g.duration);
  }
  return nlp;
}

std::array<double, 4> StanceOcp::apex_of(const StanceTrajectory& t) const {
  const std::array<double, 6>& z = t.z.back();
  const Vec4<double> a = t.limits == ActuatorLimits::unit ? apex_after_jump(z.data(), p_) : apex_at(z.data(), p_);
  return {a[0], a[1], a[2], a[3]};
}

StanceSolution StanceOcp::solve(const ApexGoal& goal, const StanceTrajectory& guess_in, bool warm_start,
                                const SolverOptions* solver) const {
  StanceSolution sol;
  if (!td_.ok) {
    sol.summary.status = SolveStatus::infeasible;
    sol.summary.ipopt_status = "no_touchdown";
    return sol;
  }
  StanceTrajectory start = guess_in.empty() ? passive_guess() : guess_in;
  if (start.empty()) {
    sol.summary.status = SolveStatus::numerical_error;
    sol.summary.ipopt_status = "no_initial_guess";
    return sol;
  }
  const int N = intervals();
  double margin = 0;
  int iterations = 0;
  double time_s = 0;
  for (int round = 0;; ++round) {
    const Nlp nlp = build_nlp(goal, start, margin);
    SolverOptions so = solver ? *solver : opt_.solver;
    so.warm_start = so.warm_start || warm_start || round > 0;
    std::vector<double> x;
    Multipliers duals;
    // Multipliers only with a warm start: far from the solution they mislead more than they help.
    const bool same_mesh = start.intervals() == N && (start.tau.empty() ? opt_.mesh.empty() : start.tau == tau_);
    const Multipliers* warm_duals = so.warm_start && same_mesh ? &start.duals : nullptr;
    sol.summary = ocp::solve(nlp, so, &x, &duals, warm_duals);
    iterations += sol.summary.iterations;
    time_s += sol.summary.time_s;
    sol.spring_margin = margin;
    if (x.size() != static_cast<size_t>(nlp.num_variables())) break;
    // Layout of transcribe(): states, then controls, then T.
    StanceTrajectory& tr = sol.trajectory;
    const bool unit = opt_.limits == ActuatorLimits::unit;
    const int nx = unit ? 4 : 6;
    tr.limits = opt_.limits;
    tr.tau = tau_;
    tr.z.assign(N + 1, {});
    tr.u.assign(N, {});
    for (int k = 0; k <= N; ++k)
      for (int i = 0; i < nx; ++i) tr.z[k][i] = x[k * nx + i];
    const int uoff = (N + 1) * nx;
    for (int k = 0; k < N; ++k) tr.u[k] = {x[uoff + 2 * k], x[uoff + 2 * k + 1]};
    tr.duration = x[uoff + 2 * N];
    tr.takeoff_jump_to = unit ? p_.La_min : NAN;
    tr.duals = std::move(duals);
    if (unit)  // knot L_a and L_a' (right-hand values; the last knot: left-hand) for plots and guesses
      for (int k = 0; k <= N; ++k) {
        const int i = std::min(k, N - 1);
        const double slope = (tr.u[i][1] - tr.u[i][0]) / tr.step(i);
        tr.z[k][4] = k < N ? tr.u[k][0] : tr.u[N - 1][1];
        tr.z[k][5] = slope;
      }
    const auto a = apex_of(tr);
    sol.apex = {a[0], a[1], a[2]};
    sol.takeoff_vy = a[3];
    if (!sol.summary.success()) break;
    sol.verification = resimulate(p_, xdot_, y_, alpha_td_, opt_.limits, opt_.spring_limit, tr, sol.apex,
                                  opt_.simulation);
    const double dip = sol.verification.violation.spring;
    if (!opt_.spring_limit || !sol.verification.ran || dip <= opt_.spring_tol || round >= opt_.spring_rounds)
      break;
    margin += dip + 0.5 * opt_.spring_tol;
    start = tr;
  }
  sol.summary.iterations = iterations;
  sol.summary.time_s = time_s;
  return sol;
}

}  // namespace seahop::ocp

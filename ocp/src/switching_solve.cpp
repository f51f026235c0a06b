// The structure vertex: Newton's method on the KKT conditions of the arc durations (switching.h).
//
// Why Newton-KKT and not Ipopt: the problem has a handful of variables (the arc durations) and a handful of
// equality constraints (junctions, take-off, the goal's equality rows), all dense; the inequalities (limits,
// positive durations, the goal's inequality rows, take-off upwards) are inactive at the optimum of a correct
// structure, and a structure whose optimum needs one active is the wrong structure, not a problem to solve
// with an active set. Started from a coarse collocation optimum, a few full Newton steps with exact second
// derivatives converge quadratically.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>

#include <Eigen/Dense>

#include "seahop/ocp/switching.h"
#include "switching_stance.h"

namespace seahop::ocp {
namespace {

constexpr int kMaxArcs = 8;  // the nested Jets' size; a sequence of more arcs is not solved
using J1 = ceres::Jet<double, kMaxArcs>;
using J2 = ceres::Jet<J1, kMaxArcs>;

// Objective and constraints with gradients and Hessians at one point.
struct Eval {
  double f = 0;
  Eigen::VectorXd g;                // objective gradient
  Eigen::MatrixXd Hf;               // objective Hessian
  Eigen::VectorXd c;                // constraints
  Eigen::MatrixXd J;                // their Jacobian
  std::vector<Eigen::MatrixXd> Hc;  // their Hessians
  std::array<double, 4> apex{};     // [x, xdot, y, vy_TO]
  double spring_rate = 0, min_spring = 0;
};

struct Problem {
  const StanceOcp& ocp;
  const ApexGoal& goal;
  ArcSequence seq;
  std::vector<int> steps;
  std::vector<size_t> eq_rows;  // goal rows with lo == hi

  Eval eval(const Eigen::VectorXd& d) const {
    const int n = static_cast<int>(d.size());
    std::array<J2, kMaxArcs> x;
    for (int i = 0; i < n; ++i) {
      x[i].a = J1(d[i], i);
      x[i].v.setConstant(J1(0.0));
      x[i].v[i] = J1(1.0);
    }
    const internal::ArcStanceEnd<J2> e =
        internal::integrate_arcs<J2>(ocp.params(), ocp.touchdown_state().state, seq, x.data(), steps);
    auto linear = [&](const std::array<double, 3>& a) { return a[0] * e.apex[0] + a[1] * e.apex[1] + a[2] * e.apex[2]; };
    std::vector<J2> cons = e.junctions;
    cons.push_back(e.spring_gap);
    for (size_t r : eq_rows) cons.push_back(linear(goal.rows[r].a) - goal.rows[r].lo);
    Eval out;
    auto unpack = [&](const J2& y, double& val, Eigen::Ref<Eigen::VectorXd> grad, Eigen::MatrixXd& H) {
      val = y.a.a;
      H.resize(n, n);
      for (int i = 0; i < n; ++i) {
        grad[i] = y.a.v[i];
        for (int j = 0; j < n; ++j) H(i, j) = y.v[j].v[i];
      }
    };
    out.g.resize(n);
    unpack(linear(goal.minimise), out.f, out.g, out.Hf);
    const int m = static_cast<int>(cons.size());
    out.c.resize(m);
    out.J.resize(m, n);
    out.Hc.resize(m);
    Eigen::VectorXd row(n);
    for (int k = 0; k < m; ++k) {
      unpack(cons[k], out.c[k], row, out.Hc[k]);
      out.J.row(k) = row.transpose();
    }
    for (int i = 0; i < 4; ++i) out.apex[i] = e.apex[i].a.a;
    out.spring_rate = e.spring_rate.a.a;
    out.min_spring = e.min_spring;
    return out;
  }
};

double kkt_residual(const Eval& e, const Eigen::VectorXd& lam) {
  const double stat = (e.g + e.J.transpose() * lam).lpNorm<Eigen::Infinity>();
  return std::max(stat, e.c.size() ? e.c.lpNorm<Eigen::Infinity>() : 0.0);
}

Eigen::MatrixXd lagrangian_hessian(const Eval& e, const Eigen::VectorXd& lam) {
  Eigen::MatrixXd W = e.Hf;
  for (int k = 0; k < lam.size(); ++k) W += lam[k] * e.Hc[k];
  return W;
}

}  // namespace

SwitchingSolution solve_switching(const StanceOcp& ocp, const ApexGoal& goal, const ArcSequence& start,
                                  const SwitchingOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  SwitchingSolution sol;
  sol.sequence = start;
  auto finish = [&](std::string why) {
    sol.message = std::move(why);
    sol.ok = sol.message.empty();
    sol.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return sol;
  };
  const Params& p = ocp.params();
  const StanceOcpOptions& oo = ocp.options();
  if (!ocp.has_touchdown()) return finish("no touchdown");
  if (start.limits != oo.limits || start.limits == ActuatorLimits::unit)
    return finish("the sequence's limits are not the problem's (accel or ramp)");
  if (start.limits == ActuatorLimits::ramp && !oo.release_unbounded_start)
    return finish("ramp arcs start at +-v_max at once: needs release_unbounded_start");
  const int n = static_cast<int>(start.arcs.size());
  if (n < 1 || n > kMaxArcs) return finish("expected 1 to " + std::to_string(kMaxArcs) + " arcs, got " + std::to_string(n));
  Problem prob{ocp, goal, start, {}, {}};
  for (size_t r = 0; r < goal.rows.size(); ++r)
    if (goal.rows[r].lo == goal.rows[r].hi) prob.eq_rows.push_back(r);
  Eigen::VectorXd d(n);
  for (int i = 0; i < n; ++i) {
    d[i] = start.arcs[i].duration;
    if (!(d[i] > 0)) return finish("arc " + std::to_string(i) + " has no positive duration");
    prob.steps.push_back(std::max(2, static_cast<int>(std::ceil(d[i] / o.step))));
  }
  Eval e = prob.eval(d);
  ++sol.evaluations;
  const int m = static_cast<int>(e.c.size());
  if (m > n) return finish("more conditions (" + std::to_string(m) + ") than arcs (" + std::to_string(n) + ")");
  // Starting multipliers: least squares of the stationarity condition.
  Eigen::VectorXd lam = m ? Eigen::VectorXd(e.J.transpose().colPivHouseholderQr().solve(-e.g)) : Eigen::VectorXd();
  double res = kkt_residual(e, lam);
  while (res > o.tol && sol.iterations < o.max_iterations) {
    ++sol.iterations;
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n + m, n + m);
    K.topLeftCorner(n, n) = lagrangian_hessian(e, lam);
    K.topRightCorner(n, m) = e.J.transpose();
    K.bottomLeftCorner(m, n) = e.J;
    Eigen::VectorXd rhs(n + m);
    rhs << -e.g, -e.c;
    const Eigen::VectorXd step = K.fullPivLu().solve(rhs);
    const Eigen::VectorXd dd = step.head(n), dlam = step.tail(m) - lam;
    // Durations stay positive; then halve until the KKT residual falls (from a coarse optimum the full step
    // is taken at once; the halving guards a start far from the structure's optimum).
    double alpha = 1;
    for (int i = 0; i < n; ++i)
      if (d[i] + alpha * dd[i] <= 0) alpha = std::min(alpha, 0.5 * d[i] / -dd[i]);
    Eval trial;
    double trial_res = INFINITY;
    for (int halving = 0; halving < 12; ++halving, alpha *= 0.5) {
      trial = prob.eval(d + alpha * dd);
      ++sol.evaluations;
      trial_res = kkt_residual(trial, lam + alpha * dlam);
      if (trial_res < res) break;
    }
    if (!(trial_res < res)) break;
    d += alpha * dd;
    lam += alpha * dlam;
    e = std::move(trial);
    res = trial_res;
  }
  for (int i = 0; i < n; ++i) sol.sequence.arcs[i].duration = d[i];
  sol.apex = {e.apex[0], e.apex[1], e.apex[2]};
  sol.takeoff_vy = e.apex[3];
  sol.takeoff_spring_rate = e.spring_rate;
  sol.kkt_residual = res;
  sol.multipliers.assign(lam.data(), lam.data() + m);
  // Second-order condition on the null space of the constraints' Jacobian.
  sol.min_reduced_eigenvalue = INFINITY;
  if (m < n) {
    const Eigen::MatrixXd Z = Eigen::FullPivLU<Eigen::MatrixXd>(m ? e.J : Eigen::MatrixXd::Zero(1, n)).kernel();
    if (Z.cols() > 0 && Z.norm() > 0) {
      const Eigen::MatrixXd R = Z.transpose() * lagrangian_hessian(e, lam) * Z;
      sol.min_reduced_eigenvalue = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(0.5 * (R + R.transpose())).eigenvalues().minCoeff();
    }
  }
  const ActuatorProfile La = arc_profile(sol.sequence, p);
  const double T = sol.sequence.duration();
  sol.violation = profile_violation(La, T, p, start.limits);
  // The event-located simulator under the exact motion, from the same apex.
  const StepResult r = apex_step(p, ocp.apex_speed(), ocp.apex_height(), ocp.alpha_td(), La, o.simulation);
  Verification& ver = sol.verification;
  ver.ran = true;
  ver.status = r.status;
  ver.apex = {r.x, r.xdot, r.y};
  ver.stance_time = r.stance_time;
  ver.min_spring_length = r.min_spring_length;
  ver.apex_error = r.status == StepStatus::ok ? std::max({std::abs(r.x - sol.apex[0]), std::abs(r.xdot - sol.apex[1]),
                                                          std::abs(r.y - sol.apex[2])})
                                              : INFINITY;
  ver.violation = sol.violation;
  if (oo.spring_limit) ver.violation.spring = std::max(0.0, p.Lk_min - std::min(r.min_spring_length, e.min_spring));
  // Acceptance: a KKT point of this structure at which nothing the structure leaves out is violated.
  if (!(res <= o.tol)) return finish("Newton-KKT stopped at residual " + std::to_string(res));
  for (int i = 0; i < n; ++i)
    if (d[i] < o.min_arc) return finish("arc " + std::to_string(i) + " shrank to " + std::to_string(d[i]) + " s");
  if (T < oo.min_duration || T > p.t_max) return finish("stance duration " + std::to_string(T) + " s out of bounds");
  if (sol.takeoff_spring_rate < 0) return finish("the spring reaches its stop moving back (L_k'(T) < 0)");
  if (sol.takeoff_vy < oo.min_takeoff_vy) return finish("no upward take-off");
  for (const ApexGoal::Row& row : goal.rows) {
    const double g = row.a[0] * sol.apex[0] + row.a[1] * sol.apex[1] + row.a[2] * sol.apex[2];
    if (row.lo != row.hi && (g < row.lo - 1e-9 || g > row.hi + 1e-9)) return finish("an inequality row of the goal is violated");
  }
  if (!(sol.min_reduced_eigenvalue > 0))
    return finish("not a minimum of the structure (reduced Hessian eigenvalue " + std::to_string(sol.min_reduced_eigenvalue) + ")");
  if (ver.violation.max() > 1e-12) return finish("limits violated by " + std::to_string(ver.violation.max()));
  if (ver.status != StepStatus::ok || ver.apex_error > o.apex_tol)
    return finish("re-simulation: " + to_string(ver.status) + ", apex error " + std::to_string(ver.apex_error));
  return finish("");
}

}  // namespace seahop::ocp

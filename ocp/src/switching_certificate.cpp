// Pontryagin's conditions along a structure vertex (switching.h, certify): the adjoint integrated backward,
// the switching function's sign on every arc and its zeros at the switches between opposite bangs.
#include <algorithm>
#include <cmath>
#include <string>

#include <Eigen/Core>

#include "seahop/ocp/switching.h"
#include "switching_stance.h"

namespace seahop::ocp {
namespace {

using internal::arc_accel;
using internal::arc_rate;
using internal::travel_limit;

// Adjoint state: [lambda_q (Cartesian body, 4), lambda_La, lambda_v] (lambda_v only with L_a' a state).
using Adj = Eigen::Matrix<double, 6, 1>;

// d/dt of the adjoint at body state q and actuator length La: -A^T lambda, A the Jacobian of
// [stance_rhs_cartesian(q, La), L_a' = v, v' = u] in [q, La, v].
Adj adjoint_rhs(const Vec4<double>& q, double La, const Adj& lam, const Params& p, bool accel) {
  using J = ceres::Jet<double, 5>;
  Vec4<J> qj;
  for (int i = 0; i < 4; ++i) qj[i] = J(q[i], i);
  const Vec4<J> f = stance_rhs_cartesian<J>(qj, J(La, 4), p);
  Adj d = Adj::Zero();
  for (int c = 0; c < 5; ++c) {
    double s = 0;
    for (int r = 0; r < 4; ++r) s += f[r].v[c] * lam[r];
    d[c] = -s;
  }
  if (accel) d[5] = -lam[4];  // L_a' = v
  return d;
}

// The terminal part of the structure's Lagrangian as a function of [q, La, v] at T: the objective, the
// take-off condition and the equality rows with their multipliers (in solve_switching's order, after the
// junctions), and the end-on-limit condition.
struct Terminal {
  const Params& p;
  const ApexGoal& goal;
  std::vector<size_t> eq_rows;
  double mu_end, mu_gap;
  std::vector<double> mu_rows;
  template <class T>
  T operator()(const T* x) const {
    const Vec4<T> q(x[0], x[1], x[2], x[3]);
    const Vec4<T> s = polar_from_cartesian(q);
    const Vec4<T> apex = takeoff_to_apex<T>(s, p.L_f + x[4] + p.Lk_max(), p);
    auto linear = [&](const std::array<double, 3>& a) { return a[0] * apex[0] + a[1] * apex[1] + a[2] * apex[2]; };
    T L = linear(goal.minimise) + mu_gap * (spring_length(s[kL], x[4], p) - p.Lk_max());
    for (size_t k = 0; k < eq_rows.size(); ++k) L += mu_rows[k] * (linear(goal.rows[eq_rows[k]].a) - goal.rows[eq_rows[k]].lo);
    return L + mu_end * x[4];  // the condition is La - limit; the constant does not matter here
  }
};

}  // namespace

Certificate certify(const StanceOcp& ocp, const ApexGoal& goal, const SwitchingSolution& sol, double tol,
                    const SwitchingOptions& o) {
  Certificate c;
  const Params& p = ocp.params();
  const ArcSequence& seq = sol.sequence;
  const bool accel = seq.limits == ActuatorLimits::accel;
  const size_t n = seq.arcs.size();
  // The multipliers in solve_switching's order: per arc its junctions, the end-on-limit, take-off, rows.
  std::vector<std::vector<double>> jump(n);  // per arc: [d lambda_La, d lambda_v] at its start
  size_t m = 0;
  auto next = [&]() { return m < sol.multipliers.size() ? sol.multipliers[m++] : NAN; };
  for (size_t i = 0; i < n; ++i) {
    const Arc& a = seq.arcs[i];
    double dLa = 0, dv = 0;
    if (accel && a.kind == ArcKind::cruise) dv = next();
    if (a.kind == ArcKind::rest) {
      dLa = next();
      if (accel) dv = next();
    }
    jump[i] = {dLa, dv};
  }
  Terminal term{p, goal, {}, seq.end_at_limit != 0 ? next() : 0.0, next(), {}};
  for (size_t r = 0; r < goal.rows.size(); ++r)
    if (goal.rows[r].lo == goal.rows[r].hi) {
      term.eq_rows.push_back(r);
      term.mu_rows.push_back(next());
    }
  if (m != sol.multipliers.size() || !std::isfinite(term.mu_gap)) {
    c.message = "the multipliers do not match the structure";
    return c;
  }
  // Forward: the body state at every RK4 node (the integration of switching_stance.h, in double).
  struct ArcPath {
    double t0, h, La0, v0, u;
    std::vector<Vec4<double>> q;
  };
  std::vector<ArcPath> path(n);
  Vec4<double> q = cartesian_from_polar(ocp.touchdown_state().state);
  double La = 0, v = 0, t = 0;
  for (size_t i = 0; i < n; ++i) {
    const Arc& a = seq.arcs[i];
    const int steps = std::max(2, static_cast<int>(std::ceil(a.duration / o.step)));
    if (!accel) v = arc_rate(a, p);
    ArcPath& P = path[i];
    P = {t, a.duration / steps, La, v, accel ? arc_accel(a, p) : 0.0, {q}};
    auto La_at = [&](double s) { return P.La0 + s * (P.v0 + 0.5 * P.u * s); };
    auto rhs = [&](const Vec4<double>& x, double s) { return stance_rhs_cartesian<double>(x, La_at(s), p); };
    const double h = P.h;
    for (int k = 0; k < steps; ++k) {
      const double s = h * k;
      const Vec4<double> k1 = rhs(q, s), k2 = rhs(q + 0.5 * h * k1, s + 0.5 * h), k3 = rhs(q + 0.5 * h * k2, s + 0.5 * h),
                         k4 = rhs(q + h * k3, s + h);
      q += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      P.q.push_back(q);
    }
    La = La_at(a.duration);
    v += P.u * a.duration;
    t += a.duration;
  }
  // Terminal adjoint: the gradient of the terminal Lagrangian.
  Adj lam;
  {
    using J = ceres::Jet<double, 6>;
    std::array<J, 6> x;
    for (int i = 0; i < 4; ++i) x[i] = J(q[i], i);
    x[4] = J(La, 4);
    x[5] = J(v, 5);
    const J L = term(x.data());
    for (int i = 0; i < 6; ++i) lam[i] = L.v[i];
  }
  // Backward, arc by arc: RK4 on the adjoint, the body state between nodes by cubic Hermite interpolation
  // (4th order, like the forward pass). The switching function is lambda_v (accel) or lambda_La (ramp).
  std::vector<std::vector<double>> sig(n), ts(n);
  const int ci = accel ? 5 : 4;
  for (size_t ii = n; ii-- > 0;) {
    const ArcPath& P = path[ii];
    const int steps = static_cast<int>(P.q.size()) - 1;
    auto La_at = [&](double s) { return P.La0 + s * (P.v0 + 0.5 * P.u * s); };
    auto f = [&](int k) { return stance_rhs_cartesian<double>(P.q[k], La_at(P.h * k), p); };
    sig[ii].assign(steps + 1, 0.0);
    ts[ii].assign(steps + 1, 0.0);
    sig[ii][steps] = lam[ci];
    ts[ii][steps] = P.t0 + P.h * steps;
    for (int k = steps; k > 0; --k) {
      const double h = P.h, s1 = h * k, sm = s1 - 0.5 * h, s0 = s1 - h;
      const Vec4<double> qm = 0.5 * (P.q[k] + P.q[k - 1]) + h / 8 * (f(k - 1) - f(k));
      auto g = [&](const Vec4<double>& x, double s, const Adj& l) { return adjoint_rhs(x, La_at(s), l, p, accel); };
      const Adj k1 = g(P.q[k], s1, lam), k2 = g(qm, sm, lam - 0.5 * h * k1), k3 = g(qm, sm, lam - 0.5 * h * k2),
                k4 = g(P.q[k - 1], s0, lam - h * k3);
      lam -= h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
      sig[ii][k - 1] = lam[ci];
      ts[ii][k - 1] = P.t0 + s0;
    }
    lam[4] += jump[ii][0];  // into the arc before: the junction conditions at this arc's start
    lam[5] += jump[ii][1];
  }
  double scale = 0;
  for (size_t i = 0; i < n; ++i)
    for (double s : sig[i]) scale = std::max(scale, std::abs(s));
  if (!(scale > 0)) {
    c.message = "the switching function vanishes";
    return c;
  }
  std::string why;
  for (size_t i = 0; i < n; ++i) {
    c.t.insert(c.t.end(), ts[i].begin(), ts[i].end());
    c.sigma.insert(c.sigma.end(), sig[i].begin(), sig[i].end());
    const Arc& a = seq.arcs[i];
    for (size_t k = 0; k < sig[i].size(); ++k) {
      const double w = a.sign * sig[i][k] / scale;
      if (w > c.worst_sign) c.worst_sign = w;
      if (w > tol && (c.wrong_arc < 0 || c.wrong_arc == static_cast<int>(i))) {
        if (c.wrong_arc < 0) c.wrong_from = ts[i][k];
        c.wrong_arc = static_cast<int>(i);
        c.wrong_to = ts[i][k];
      }
    }
    if (c.wrong_arc == static_cast<int>(i))
      why = "arc " + std::to_string(i) + " (" + to_string(a.kind) + (a.sign > 0 ? "+" : "-") +
            "): the switching function has the wrong sign over t = " + std::to_string(c.wrong_from) + " .. " +
            std::to_string(c.wrong_to) + " s";
    if (i + 1 < n && seq.arcs[i + 1].kind == ArcKind::bang && seq.arcs[i + 1].sign != a.sign) {
      const double z = std::abs(sig[i].back()) / scale;
      c.worst_switch = std::max(c.worst_switch, z);
      if (z > tol && why.empty()) why = "no zero of the switching function at the switch after arc " + std::to_string(i);
    }
  }
  c.message = why;
  c.ok = why.empty();
  return c;
}

}  // namespace seahop::ocp

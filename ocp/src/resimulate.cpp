// Re-simulation of optimised motions through the event-located simulator, and exact limit checks of the
// replayed piecewise cubic.
#include <algorithm>
#include <cmath>

#include "seahop/ocp/stance_ocp.h"

namespace seahop::ocp {

ActuatorProfile actuator_profile(const StanceTrajectory& tr) {
  std::vector<double> t, La, dLa;
  if (tr.limits == ActuatorLimits::unit) {
    const int N = tr.intervals();
    for (int k = 0; k < N; ++k) {
      const double slope = (tr.u[k][1] - tr.u[k][0]) / tr.step(k);
      if (k > 0) {  // end of the previous interval, then (after a jump or kink) the start of this one
        const double prev = (tr.u[k - 1][1] - tr.u[k - 1][0]) / tr.step(k - 1);
        t.push_back(tr.time(k));
        La.push_back(tr.u[k - 1][1]);
        dLa.push_back(prev);
        if (tr.u[k][0] == tr.u[k - 1][1] && slope == prev) continue;
        t.push_back(tr.time(k) + kJumpDuration);
        La.push_back(tr.u[k][0] + slope * kJumpDuration);
        dLa.push_back(slope);
        continue;
      }
      t.push_back(0.0);
      La.push_back(tr.u[0][0]);
      dLa.push_back(slope);
    }
    t.push_back(tr.duration);
    La.push_back(tr.u[N - 1][1]);
    dLa.push_back((tr.u[N - 1][1] - tr.u[N - 1][0]) / tr.step(N - 1));
    if (std::isfinite(tr.takeoff_jump_to) && tr.takeoff_jump_to != tr.u[N - 1][1]) {  // the take-off jump
      t.push_back(tr.duration + kJumpDuration);
      La.push_back(tr.takeoff_jump_to);
      dLa.push_back(0.0);
    }
    return ActuatorProfile::hermite(t, La, dLa);
  }
  for (int k = 0; k <= tr.intervals(); ++k) {
    t.push_back(tr.time(k));
    La.push_back(tr.z[k][4]);
    dLa.push_back(tr.z[k][5]);
  }
  return ActuatorProfile::hermite(t, La, dLa);
}

LimitViolation profile_violation(const ActuatorProfile& La, double t_end, const Params& p, ActuatorLimits limits) {
  LimitViolation v;
  auto travel = [&](double x) { return std::max({0.0, x - p.La_max, p.La_min - x}); };
  for (size_t i = 0; i < La.piece_count(); ++i) {
    const double a = La.knot(i);
    const double b = i + 1 < La.piece_count() ? std::min(La.knot(i + 1), t_end) : t_end;
    if (a >= t_end || b <= a) continue;
    // On the piece: L_a' = v0 + a0 s + j s^2 / 2, L_a'' = a0 + j s, s = t - a.
    const double v0 = La.eval(i, a, 1), a0 = La.eval(i, a, 2), j = La.eval(i, a, 3);
    std::vector<double> pos_t{a, b}, vel_t{a, b};
    if (j != 0.0) {
      const double s_vertex = -a0 / j;
      if (s_vertex > 0 && a + s_vertex < b) vel_t.push_back(a + s_vertex);
      const double disc = a0 * a0 - 2.0 * j * v0;  // roots of L_a'(s) = 0
      if (disc >= 0)
        for (double sg : {-1.0, 1.0}) {
          const double s = (-a0 + sg * std::sqrt(disc)) / j;
          if (s > 0 && a + s < b) pos_t.push_back(a + s);
        }
    } else if (a0 != 0.0) {
      const double s = -v0 / a0;
      if (s > 0 && a + s < b) pos_t.push_back(a + s);
    }
    for (double t : pos_t) v.travel = std::max(v.travel, travel(La.eval(i, t, 0)));
    if (limits != ActuatorLimits::unit)
      for (double t : vel_t) v.speed = std::max(v.speed, std::abs(La.eval(i, t, 1)) - p.v_max);
    if (limits == ActuatorLimits::accel)
      for (double t : {a, b}) v.accel = std::max(v.accel, std::abs(La.eval(i, t, 2)) - p.a_max);
  }
  return v;
}

Verification resimulate(const Params& p, double xdot, double y, double alpha_td, ActuatorLimits limits,
                        bool spring_limit, const StanceTrajectory& tr, const std::array<double, 3>& apex,
                        const StepOptions& sim) {
  Verification ver;
  if (tr.empty() || !(tr.duration > 0)) return ver;
  const ActuatorProfile La = actuator_profile(tr);
  const StepResult r = apex_step(p, xdot, y, alpha_td, La, sim);
  ver.ran = true;
  ver.status = r.status;
  ver.apex = {r.x, r.xdot, r.y};
  ver.stance_time = r.stance_time;
  ver.min_spring_length = r.min_spring_length;
  ver.apex_error = r.status == StepStatus::ok
                       ? std::max({std::abs(r.x - apex[0]), std::abs(r.xdot - apex[1]), std::abs(r.y - apex[2])})
                       : INFINITY;
  // The simulated stance may end a little after T; the held final value then adds no violation.
  ver.violation = profile_violation(La, std::max(tr.duration, r.stance_time), p, limits);
  ver.violation.speed = std::max(ver.violation.speed, 0.0);
  ver.violation.accel = std::max(ver.violation.accel, 0.0);
  if (spring_limit) ver.violation.spring = std::max(0.0, p.Lk_min - r.min_spring_length);
  return ver;
}

}  // namespace seahop::ocp

// Initial guesses for the stance OCP: a simulated motion on the problem's mesh, and existing motions moved
// onto another mesh or blended.
#include <algorithm>
#include <cmath>

#include "seahop/models/dynamics.h"
#include "seahop/ocp/stance_ocp.h"
#include "trajectory_resample.h"

namespace seahop::ocp {
namespace {

double lerp(double a, double b, double f) { return a + (b - a) * f; }

}  // namespace

namespace internal {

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

}  // namespace internal

StanceTrajectory blend(const StanceTrajectory& a, const StanceTrajectory& b, double f) {
  if (a.empty() || b.empty() || a.limits != b.limits) return a;
  std::vector<double> tau = a.tau;
  if (tau.empty())
    for (int k = 0; k <= a.intervals(); ++k) tau.push_back(double(k) / a.intervals());
  StanceTrajectory r = internal::resample(a, tau);
  const StanceTrajectory c = internal::resample(b, tau);
  r.duration = lerp(a.duration, b.duration, f);
  for (size_t k = 0; k < r.z.size(); ++k)
    for (size_t i = 0; i < r.z[k].size(); ++i) r.z[k][i] = lerp(r.z[k][i], c.z[k][i], f);
  for (size_t k = 0; k < r.u.size(); ++k)
    for (size_t s = 0; s < r.u[k].size(); ++s) r.u[k][s] = lerp(r.u[k][s], c.u[k][s], f);
  r.duals = {};
  return r;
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

}  // namespace seahop::ocp

#include "seahop/models/hopper_b/step.h"

#include <algorithm>
#include <cmath>

#include "seahop/models/rk4.h"

namespace seahop {

const char* to_string(HopperBStepStatus s) {
  switch (s) {
    case HopperBStepStatus::ok: return "ok";
    case HopperBStepStatus::bottomed_out: return "bottomed_out";
    case HopperBStepStatus::invalid_options: return "invalid_options";
    case HopperBStepStatus::integration_failed: return "integration_failed";
  }
  return "unknown";
}

HopperBState<double> hopper_b_standing(const HopperBParams& p) {
  HopperBState<double> s;
  s << 0.0, p.L_k0 - p.M1() * p.g / p.k, 0.0, 0.0;
  return s;
}

double hopper_b_holding_current(const HopperBParams& p) { return p.M_T() * p.g / p.force_per_amp(); }

HopperBState<double> hopper_b_rhs_with_stops(const HopperBState<double>& s, double i_cmd, const HopperBParams& p,
                                             HopperBForm form) {
  HopperBState<double> d = hopper_b_rhs(s, i_cmd, p, form);
  const bool at_low = s[kLa] <= 1e-12 && s[kLaDot] <= 0.0 && d[kLaDot] < 0.0;
  const bool at_high = s[kLa] >= p.La_max - 1e-12 && s[kLaDot] >= 0.0 && d[kLaDot] > 0.0;
  if (at_low || at_high) {
    const double i = drive_current(i_cmd, 0.0, p);
    d[kLa] = 0.0;
    d[kLaDot] = 0.0;
    d[kQDot] = hopper_b_forces(s, i, p)[1] / p.M1();
  }
  return d;
}

bool hopper_b_apply_stops(HopperBState<double>& s, const HopperBParams& p) {
  const bool low = s[kLa] < 0.0, high = s[kLa] > p.La_max;
  if (!low && !high) return false;
  s[kLa] = low ? 0.0 : p.La_max;
  if ((low && s[kLaDot] < 0.0) || (high && s[kLaDot] > 0.0)) {
    s[kQDot] += p.M_T() / p.M1() * s[kLaDot];
    s[kLaDot] = 0.0;
  }
  return true;
}

HopperBStepResult hopper_b_step(const HopperBParams& p, const HopperBStepOptions& opt) {
  HopperBStepResult r;
  if (!(opt.dt > 0 && opt.output_dt >= opt.dt && opt.duration >= 0 && opt.total_time > 0 &&
        std::isfinite(opt.current) && opt.total_time / opt.dt <= kMaxHopperBSteps)) {
    r.status = HopperBStepStatus::invalid_options;
    return r;
  }
  r.holding_current = hopper_b_holding_current(p);
  HopperBState<double> s = hopper_b_standing(p);
  if (!s.allFinite() || !std::isfinite(r.holding_current)) {
    r.status = HopperBStepStatus::integration_failed;
    return r;
  }
  auto record = [&](double t, const HopperBState<double>& x, double i_cmd) {
    HopperBSample m;
    m.t = t;
    m.La = x[kLa];
    m.q = x[kQ];
    m.La_dot = x[kLaDot];
    m.q_dot = x[kQDot];
    m.body = x[kLa] + x[kQ] - p.Lk_max();
    m.foot = std::max(0.0, x[kQ] - p.Lk_max());
    m.current = drive_current(i_cmd, x[kLaDot], p);
    m.energy = hopper_b_energy(x, p);
    r.samples.push_back(m);
  };
  // Two pieces, each in whole RK4 steps, so the current's jump at `duration` falls on a step boundary.
  const double t_switch = std::min(opt.duration, opt.total_time);
  const double pieces[2][2] = {{0.0, t_switch}, {t_switch, opt.total_time}};
  const int every = std::max(1, int(std::lround(opt.output_dt / opt.dt)));
  record(0.0, s, opt.duration > 0 ? opt.current : 0.0);
  for (int k = 0; k < 2; ++k) {
    const double t0 = pieces[k][0], t1 = pieces[k][1];
    if (t1 <= t0) continue;
    const double i_cmd = k == 0 ? opt.current : 0.0;
    const int n = std::max(1, int(std::ceil((t1 - t0) / opt.dt - 1e-9)));
    const double h = (t1 - t0) / n;
    auto f = [&](double, const HopperBState<double>& x) { return hopper_b_rhs_with_stops(x, i_cmd, p, opt.form); };
    for (int i = 1; i <= n; ++i) {
      const bool airborne = !in_stance(s[kQ], p);
      s = rk4_step(f, t0 + (i - 1) * h, s, h);
      if (!s.allFinite()) {  // never a NaN sample: stop and say so
        r.status = HopperBStepStatus::integration_failed;
        return r;
      }
      hopper_b_apply_stops(s, p);
      if (airborne) r.airborne_time += h;
      r.peak_La_dot = std::max(r.peak_La_dot, s[kLaDot]);
      r.max_foot = std::max(r.max_foot, s[kQ] - p.Lk_max());
      if (s[kQ] < p.Lk_min()) r.status = HopperBStepStatus::bottomed_out;
      if (i % every == 0 || i == n) record(t0 + i * h, s, i_cmd);
    }
  }
  return r;
}

}  // namespace seahop

#include <cmath>

#include "seahop/models/roots.h"
#include "seahop/models/simulator.h"

namespace seahop {

// The passive map's change of apex speed decreases as the foot is placed further ahead, so the neutral
// angle is bracketed by scanning away from the vertical in the running direction, then refined by Brent.
NeutralResult neutral_touchdown_angle(const Params& p, double xdot, double y, double tol_rad) {
  NeutralResult res;
  const ActuatorProfile passive = ActuatorProfile::none();
  bool ok = true;
  auto speed_change = [&](double alpha) {
    const StepResult r = apex_step(p, xdot, y, alpha, passive);
    ok = r.status == StepStatus::ok;
    return r.xdot - xdot;
  };
  const double dir = xdot >= 0 ? 1.0 : -1.0;
  double a0 = M_PI / 2, f0 = speed_change(a0);
  bool ok0 = ok;
  if (ok0 && f0 == 0) {
    res.ok = true;
    res.alpha_td = a0;
    return res;
  }
  const double step = 0.25 * M_PI / 180;
  for (int k = 1; k < 360; ++k) {
    const double a1 = M_PI / 2 + dir * k * step;
    const double f1 = speed_change(a1);
    const bool ok1 = ok;
    if (ok0 && ok1 && (f0 > 0) != (f1 > 0)) {
      res.alpha_td = brent_root(speed_change, a0, a1, f0, f1, tol_rad);
      res.ok = ok;
      if (!ok) res.message = "the passive step failed at the bracketed neutral angle";
      return res;
    }
    a0 = a1;
    f0 = f1;
    ok0 = ok1;
  }
  res.message = "no touchdown angle in (0, 180) deg keeps the apex speed with L_a = 0";
  return res;
}

}  // namespace seahop

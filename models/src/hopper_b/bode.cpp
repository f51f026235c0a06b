#include "seahop/models/hopper_b/bode.h"

#include <cmath>
#include <complex>

#include <Eigen/Dense>

#include "seahop/models/hopper_b/dynamics.h"
#include "seahop/models/hopper_b/step.h"

namespace seahop {

HopperBLinear hopper_b_linearise(const HopperBParams& params) {
  HopperBParams p = params;
  p.F_a = 0.0;  // Coulomb friction: no linearisation at rest
  p.F_k = 0.0;
  const HopperBState<double> s0 = hopper_b_standing(p);
  const double i0 = hopper_b_holding_current(p);
  HopperBLinear lin;
  const double h = 1e-6;
  for (int c = 0; c < 4; ++c) {
    HopperBState<double> sp = s0, sm = s0;
    sp[c] += h;
    sm[c] -= h;
    lin.A.col(c) = (hopper_b_rhs(sp, i0, p) - hopper_b_rhs(sm, i0, p)) / (2 * h);
  }
  lin.B = (hopper_b_rhs(s0, i0 + h, p) - hopper_b_rhs(s0, i0 - h, p)) / (2 * h);
  return lin;
}

std::vector<BodePoint> hopper_b_bode(const HopperBParams& p, double f_min_hz, double f_max_hz, int points) {
  const HopperBLinear lin = hopper_b_linearise(p);
  std::vector<BodePoint> out;
  if (points < 2 || !(f_min_hz > 0) || !(f_max_hz > f_min_hz)) return out;
  using C = std::complex<double>;
  for (int n = 0; n < points; ++n) {
    const double f = f_min_hz * std::pow(f_max_hz / f_min_hz, double(n) / (points - 1));
    const C s(0.0, 2 * M_PI * f);
    const Eigen::Matrix4cd M = s * Eigen::Matrix4cd::Identity() - lin.A.cast<C>();
    const Eigen::Vector4cd x = M.partialPivLu().solve(lin.B.cast<C>());
    BodePoint b{f, std::abs(x[0]), std::abs(x[0] + x[1]), std::arg(x[0]) * 180 / M_PI,
                std::arg(x[0] + x[1]) * 180 / M_PI};
    if (!out.empty()) {  // unwrap: continue from the previous frequency instead of jumping by 360 deg
      b.actuator_phase_deg += 360 * std::round((out.back().actuator_phase_deg - b.actuator_phase_deg) / 360);
      b.body_phase_deg += 360 * std::round((out.back().body_phase_deg - b.body_phase_deg) / 360);
    }
    out.push_back(b);
  }
  return out;
}

const char* hopper_b_bode_status(const HopperBParams& p, const std::vector<BodePoint>& points) {
  if (!(hopper_b_standing(p)[kQ] > p.Lk_min())) return "cannot_stand";
  for (const BodePoint& b : points)
    if (!(std::isfinite(b.f_hz) && std::isfinite(b.actuator) && std::isfinite(b.body) && b.actuator > 0 && b.body > 0))
      return "non_finite";
  return "ok";
}

double hopper_b_resonance(const HopperBParams& p) {
  const double det = p.M1() * p.M2() - p.M_T() * p.M_T();
  return std::sqrt(p.k * p.M2() / det);
}

double hopper_b_actuator_zero(const HopperBParams& p) { return std::sqrt(p.k / p.M1()); }

}  // namespace seahop

// The exact piecewise-linear drop integrator against an independent RK4 with located velocity reversals,
// and against the closed-form first half-cycle.
#include <cmath>

#include <Eigen/Core>
#include <gtest/gtest.h>

#include "seahop/models/hopper_b/drop.h"
#include "seahop/models/rk4.h"

namespace {

using namespace seahop;
using S2 = Eigen::Vector2d;

// Reference: RK4 at 10 us on drop_acceleration with the friction sign of the current motion; a reversal is
// located by bisection on the step fraction, then the stick test is applied at rest.
std::vector<double> reference(const std::vector<double>& t, double t_release, const DropParams<double>& d) {
  std::vector<double> out(t.size(), 0.0);
  S2 x(0.0, 0.0);
  double s = 0, now = t_release;
  const double h = 1e-5;
  bool stuck = false;
  size_t j = 0;
  while (j < t.size() && t[j] <= t_release) ++j;
  while (j < t.size()) {
    if (s == 0 && !stuck) {  // at rest: move or stick
      const double a = drop_acceleration(x[0], 0.0, 0.0, d);
      if (std::abs(a) <= d.F_c / d.M || (x[0] <= 0 && a <= 0)) stuck = true;
      else s = a > 0 ? 1.0 : -1.0;
    }
    if (stuck) {
      for (; j < t.size(); ++j) out[j] = x[0];
      break;
    }
    auto f = [&](double, const S2& y) { return S2(y[1], drop_acceleration(y[0], y[1], s, d)); };
    const double step = std::min(h, t[j] - now > 1e-15 ? t[j] - now : h);
    S2 y = rk4_step(f, now, x, step);
    double used = step;
    if (y[1] * s < 0) {  // reversal inside the step: bisect for v = 0
      double lo = 0, hi = step;
      for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (lo + hi);
        (rk4_step(f, now, x, mid)[1] * s > 0 ? lo : hi) = mid;
      }
      used = hi;
      y = rk4_step(f, now, x, used);
      y[1] = 0;
      s = 0;
    }
    x = y;
    now += used;
    if (std::abs(now - t[j]) < 1e-12) out[j++] = x[0];
  }
  return out;
}

TEST(HopperBDrop, ExactIntegratorMatchesRk4WithLocatedReversals) {
  for (double F : {0.0, 2.0, 6.0}) {
    const DropParams<double> d{985.0, 0.025, 10.1, 23.93, F, 9.81};
    std::vector<double> t;
    for (int j = 0; j <= 2500; ++j) t.push_back(j * 1e-3);
    const auto exact = drop_compression(t, 0.1234, d);
    const auto ref = reference(t, 0.1234, d);
    double worst = 0;
    for (size_t j = 0; j < t.size(); ++j) worst = std::max(worst, std::abs(exact[j] - ref[j]));
    EXPECT_LT(worst, 1e-9) << "F_c = " << F;  // far below the 5 um sensor noise
  }
}

TEST(HopperBDrop, FirstHalfCycleIsTheClosedForm) {
  const DropParams<double> d{985.0, 0.025, 8.6, 23.93, 2.0, 9.81};
  const double w = std::sqrt(d.k / d.M), zeta = d.c / (2 * std::sqrt(d.k * d.M));
  const double wd = w * std::sqrt(1 - zeta * zeta), Th = M_PI / wd;
  const double xe = (d.M * d.g - d.F_c) / d.k - d.p;
  const double peak = xe * (1 + std::exp(-zeta * w * Th));
  std::vector<double> t{0.0, 0.5 * Th, Th};
  const auto x = drop_compression(t, 0.0, d);
  EXPECT_NEAR(x[2], peak, 1e-12);
  // Mid half-cycle: x_e - x_e exp(-zeta w tau) (cos wd tau + zeta w / wd sin wd tau), tau = Th / 2.
  const double tau = 0.5 * Th;
  EXPECT_NEAR(x[1], xe - xe * std::exp(-zeta * w * tau) * (std::cos(wd * tau) + zeta * w / wd * std::sin(wd * tau)), 1e-12);
}

TEST(HopperBDrop, SettlesInsideTheFrictionBand) {
  const DropParams<double> d{985.0, 0.025, 8.6, 23.93, 3.0, 9.81};
  std::vector<double> t;
  for (int j = 0; j <= 6000; ++j) t.push_back(j * 1e-3);
  const auto x = drop_compression(t, 0.0, d);
  const double rest = x.back();
  EXPECT_LE(std::abs(d.M * d.g - d.k * (d.p + rest)), d.F_c + 1e-9);
  EXPECT_EQ(x[5000], rest);  // stuck, not creeping
  for (double v : x) EXPECT_GE(v, 0.0);  // never back on the stop
}

}  // namespace

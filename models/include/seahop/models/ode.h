#pragma once
// Adaptive Dormand-Prince 5(4) integrator with the method's 4th-order dense output (Hairer, Norsett &
// Wanner, "Solving ODEs I", Sec. II.5-6). Fixed-size Eigen states, no heap. The caller sees every accepted
// step through its dense interpolant and decides whether an event lies inside it; see roots.h.
#include <algorithm>
#include <cmath>

#include <Eigen/Core>

namespace seahop {

struct OdeOptions {
  double rtol = 1e-10;
  double atol = 1e-12;
  double h_initial = 0;  // 0: chosen from the tolerance and the time span
  double h_max = 0;      // 0: unbounded
};

template <int N>
struct DenseStep {
  using Vec = Eigen::Matrix<double, N, 1>;
  double t0 = 0, h = 0;
  Vec r1, r2, r3, r4, r5;
  // State at time t in [t0, t0 + h].
  Vec operator()(double t) const {
    const double s = (t - t0) / h, s1 = 1.0 - s;
    return r1 + s * (r2 + s1 * (r3 + s * (r4 + s1 * r5)));
  }
  double t1() const { return t0 + h; }
};

// Integrates y' = f(t, y) from (t0, y0) to t_end. After each accepted step calls
// `on_step(const DenseStep<N>&, const Vec& y_new)`, which returns true to stop there.
// Returns the number of right-hand-side evaluations.
template <int N, class F, class OnStep>
int dopri5(F&& f, double t0, const Eigen::Matrix<double, N, 1>& y0, double t_end, const OdeOptions& opt,
           OnStep&& on_step) {
  using Vec = Eigen::Matrix<double, N, 1>;
  constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
  constexpr double a21 = 1.0 / 5;
  constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
  constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
  constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561, a54 = -212.0 / 729;
  constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                   a65 = -5103.0 / 18656;
  constexpr double a71 = 35.0 / 384, a73 = 500.0 / 1113, a74 = 125.0 / 192, a75 = -2187.0 / 6784,
                   a76 = 11.0 / 84;
  constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                   e6 = 22.0 / 525, e7 = -1.0 / 40;
  constexpr double d1 = -12715105075.0 / 11282082432.0, d3 = 87487479700.0 / 32700410799.0,
                   d4 = -10690763975.0 / 1880347072.0, d5 = 701980252875.0 / 199316789632.0,
                   d6 = -1453857185.0 / 822651844.0, d7 = 69997945.0 / 29380423.0;

  const double span = t_end - t0;
  if (!(span > 0)) return 0;
  double t = t0;
  Vec y = y0;
  Vec k1 = f(t, y);
  int evals = 1;
  double h = opt.h_initial > 0 ? opt.h_initial : std::min(span, 0.01 * std::pow(opt.rtol, 0.2));
  const double h_max = opt.h_max > 0 ? opt.h_max : span;
  DenseStep<N> dense;
  while (t < t_end) {
    bool last = false;
    if (t + h >= t_end || t + 1.01 * h >= t_end) {  // land exactly on t_end, no sliver step
      h = t_end - t;
      last = true;
    }
    const Vec k2 = f(t + c2 * h, y + h * (a21 * k1));
    const Vec k3 = f(t + c3 * h, y + h * (a31 * k1 + a32 * k2));
    const Vec k4 = f(t + c4 * h, y + h * (a41 * k1 + a42 * k2 + a43 * k3));
    const Vec k5 = f(t + c5 * h, y + h * (a51 * k1 + a52 * k2 + a53 * k3 + a54 * k4));
    const Vec k6 = f(t + h, y + h * (a61 * k1 + a62 * k2 + a63 * k3 + a64 * k4 + a65 * k5));
    const Vec y_new = y + h * (a71 * k1 + a73 * k3 + a74 * k4 + a75 * k5 + a76 * k6);
    const Vec k7 = f(t + h, y_new);
    evals += 6;
    const Vec err = h * (e1 * k1 + e3 * k3 + e4 * k4 + e5 * k5 + e6 * k6 + e7 * k7);
    const Vec scale = (opt.atol + opt.rtol * y.cwiseAbs().cwiseMax(y_new.cwiseAbs()).array()).matrix();
    const double e = std::sqrt((err.cwiseQuotient(scale)).squaredNorm() / N);
    if (!std::isfinite(e)) {
      h *= 0.2;
      continue;
    }
    // Elementary step-size control with safety factor 0.9 and growth limited to [0.2, 5].
    const double fac = std::clamp(0.9 * std::pow(std::max(e, 1e-16), -0.2), 0.2, 5.0);
    if (e <= 1.0) {
      dense.t0 = t;
      dense.h = h;
      dense.r1 = y;
      dense.r2 = y_new - y;
      dense.r3 = h * k1 - dense.r2;
      dense.r4 = dense.r2 - h * k7 - dense.r3;
      dense.r5 = h * (d1 * k1 + d3 * k3 + d4 * k4 + d5 * k5 + d6 * k6 + d7 * k7);
      t = last ? t_end : t + h;
      y = y_new;
      k1 = k7;  // first same as last
      if (on_step(static_cast<const DenseStep<N>&>(dense), static_cast<const Vec&>(y))) break;
      h = std::min(h * fac, h_max);
    } else {
      h *= std::min(fac, 1.0);
    }
  }
  return evals;
}

}  // namespace seahop

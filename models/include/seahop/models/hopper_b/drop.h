#pragma once
// Passive drop test of Hopper B (docs/model.md §6, paper Sec. V and Fig. 12), templated on the scalar so the
// synthetic logs (double) and the Ceres fit (ceres::Jet) run the same code.
//
// Released from full leg extension (spring on its stop) the body falls, compresses the spring and settles.
// In compression x = y_stop - y >= 0 the model of docs/model.md §6 reads
//     M x'' = M g - k (p + x) - c x' - F_c sign(x').
// Between reversals of x' the friction sign is constant and the equation is linear with constant forcing, so
// its flow over any interval is an exact 2x2 affine map. The integrator below steps from sample to sample
// with that exact map and stops at every reversal, whose time it knows in closed form: a segment that starts
// at rest ends after exactly half a damped period pi / omega_d. So the model error is rounding only (no
// step-size error to keep below the 5 um sensor noise), and each sample costs one 2x2 multiply.
// A reversal where |M g - k (p + x)| <= F_c is a stick: the body stays there (static = kinetic friction).
#include <cmath>
#include <limits>
#include <vector>

#include "seahop/models/scalar_value.h"

namespace seahop {

// Physical drop parameters: M is the total sprung mass of this drop (base + added).
template <class T>
struct DropParams {
  T k, p, M, c, F_c;
  double g = 9.81;
};

// The one definition of the equation: x'' for compression x, rate v and friction sign s (+1 compressing).
template <class T>
T drop_acceleration(const T& x, const T& v, double s, const DropParams<T>& d) {
  return d.g - (d.k * (d.p + x) + d.c * v + d.F_c * s) / d.M;
}

// x'' = a x + b v + f0 for a fixed friction sign, read off drop_acceleration (it is affine in x and v).
template <class T>
struct DropAffine {
  T a, b, f0;
};
template <class T>
DropAffine<T> drop_affine(double s, const DropParams<T>& d) {
  const T zero(0.0), one(1.0);
  const T f0 = drop_acceleration(zero, zero, s, d);
  return {drop_acceleration(one, zero, s, d) - f0, drop_acceleration(zero, one, s, d) - f0, f0};
}

// exp(A tau) for A = [[0, 1], [a, b]]: exp(sigma tau) [C I + S (A - sigma I)] with sigma = b/2 and
// q = -a - sigma^2 (omega_d^2 when underdamped); C, S = cos, sin / sqrt(q) (cosh, sinh when q < 0, series
// near q = 0 so critical damping is not a special case).
template <class T>
struct Flow2 {
  T m00, m01, m10, m11;
  void apply(T& u, T& v) const {
    const T u1 = m00 * u + m01 * v;
    v = m10 * u + m11 * v;
    u = u1;
  }
};
template <class T>
Flow2<T> drop_flow(const DropAffine<T>& A, const T& tau) {
  using std::cos;
  using std::cosh;
  using std::exp;
  using std::sin;
  using std::sinh;
  using std::sqrt;
  const T sigma = 0.5 * A.b;
  const T q = -A.a - sigma * sigma;
  const T qt2 = q * tau * tau;
  T C, S;
  if (value_of(qt2) > 1e-6) {
    const T w = sqrt(q);
    C = cos(w * tau);
    S = sin(w * tau) / w;
  } else if (value_of(qt2) < -1e-6) {
    const T w = sqrt(-q);
    C = cosh(w * tau);
    S = sinh(w * tau) / w;
  } else {  // Taylor series of cos(sqrt(q) tau) and sin(sqrt(q) tau)/sqrt(q), error < 1e-20
    C = 1.0 - qt2 / 2.0 + qt2 * qt2 / 24.0 - qt2 * qt2 * qt2 / 720.0;
    S = tau * (1.0 - qt2 / 6.0 + qt2 * qt2 / 120.0 - qt2 * qt2 * qt2 / 5040.0);
  }
  const T e = exp(sigma * tau);
  return {e * (C - S * sigma), e * S, e * S * A.a, e * (C + S * sigma)};
}

// Compression x at every sample time t[j] (ascending, seconds) of a drop released at t_release. Before the
// release the spring sits on its stop (x = 0). `emit(j, x_j)` receives each sample in order.
// Step budget: at most kMaxDropReversals half-periods without a sample in between (a stiff spring sampled
// far too slowly, or parameters a solver has driven to extremes); past it, or when the state turns
// non-finite, the remaining samples are NaN, which a fit reports as a failed evaluation instead of spinning.
constexpr long kMaxDropReversals = 100000;
template <class T, class Emit>
void drop_trajectory(const std::vector<double>& t, const T& t_release, const DropParams<T>& d, Emit&& emit) {
  using std::exp;
  using std::sqrt;
  const size_t n = t.size();
  size_t j = 0;
  const double tr = value_of(t_release);
  for (; j < n && t[j] <= tr; ++j) emit(j, T(0.0));
  if (j == n) return;

  // The homogeneous part (a, b) does not depend on the friction sign: one sample-step map per call.
  const DropAffine<T> base = drop_affine(1.0, d);
  const T sigma = 0.5 * base.b;
  const T q = -base.a - sigma * sigma;
  const bool oscillates = value_of(q) > 0.0;
  const T half_period = oscillates ? T(M_PI / sqrt(q)) : T(std::numeric_limits<double>::infinity());
  const double dt_nominal = n > 1 ? (t[n - 1] - t[0]) / double(n - 1) : 0.0;
  const Flow2<T> step_nominal = drop_flow(base, T(dt_nominal));

  T seg_start = t_release, x0(0.0);
  const T fmax = d.F_c / d.M;  // friction bound on the acceleration at rest
  long empty_segments = 0;
  while (j < n) {
    if (empty_segments > kMaxDropReversals || !std::isfinite(value_of(x0)) || !std::isfinite(value_of(seg_start))) {
      for (; j < n; ++j) emit(j, T(std::numeric_limits<double>::quiet_NaN()));
      return;
    }
    // At rest at x0: does the net force overcome friction, and which way?
    const T a_rest = drop_acceleration(x0, T(0.0), 0.0, d);
    const double ar = value_of(a_rest);
    const bool on_stop = value_of(x0) <= 0.0;
    if (std::abs(ar) <= value_of(fmax) || (on_stop && ar <= 0.0)) {  // sticks for good
      for (; j < n; ++j) emit(j, x0);
      return;
    }
    const double s = ar > 0.0 ? 1.0 : -1.0;
    const DropAffine<T> A = drop_affine(s, d);
    const T x_eq = -A.f0 / A.a;
    const T seg_end = seg_start + half_period;
    const double te = value_of(seg_end);
    if (!(j < n && t[j] < te)) ++empty_segments;
    if (j < n && t[j] < te) {
      // First sample of the segment: the flow over a fractional interval; then sample to sample.
      T u = x0 - x_eq, v(0.0);
      drop_flow(A, T(t[j] - seg_start)).apply(u, v);
      emit(j, x_eq + u);
      for (++j; j < n && t[j] < te; ++j) {
        const double dt = t[j] - t[j - 1];
        if (std::abs(dt - dt_nominal) <= 1e-12 * (1.0 + dt_nominal))
          step_nominal.apply(u, v);
        else
          drop_flow(A, T(dt)).apply(u, v);
        emit(j, x_eq + u);
      }
    }
    if (!oscillates) return;  // j == n: the motion never reverses
    // Reversal after half a damped period: u -> -u exp(sigma pi / omega_d), at rest.
    x0 = x_eq - (x0 - x_eq) * exp(sigma * half_period);
    seg_start = seg_end;
  }
}

// Convenience for doubles: the compression at every sample.
inline std::vector<double> drop_compression(const std::vector<double>& t, double t_release,
                                            const DropParams<double>& d) {
  std::vector<double> x(t.size());
  drop_trajectory(t, t_release, d, [&](size_t j, double xj) { x[j] = xj; });
  return x;
}

}  // namespace seahop

#pragma once
// The Ceres cost functor of one drop log (private to sysid/src: keeps Ceres out of public headers).
#include <cmath>

#include "seahop/models/hopper_b/drop.h"
#include "seahop/sysid/drop_log.h"

namespace seahop::sysid {

// The physical block is scaled so every entry is O(1): Ceres' trust region, numeric-diff steps and the
// covariance's rank test all see comparable columns.
constexpr double kPhysScale[5] = {1000.0, 0.01, 10.0, 10.0, 1.0};  // k, p, M, c, F_c

// The drop parameters of a log with `added` mass [kg] over the base, from the scaled physical block theta.
template <class T>
DropParams<T> physical(const T* theta, double added, double g) {
  return {theta[0] * kPhysScale[0], theta[1] * kPhysScale[1], theta[2] * kPhysScale[2] + added,
          theta[3] * kPhysScale[3], theta[4] * kPhysScale[4], g};
}

// Huber as a per-sample residual transform: r -> sign(r) sqrt(rho(r^2)), rho(s) = s (s <= d^2),
// 2 d sqrt(s) - d^2 otherwise. The sum of squares of the transformed residuals is the Huber cost, so the
// minimiser is the Huber estimate. (A ceres::LossFunction acts on a whole residual block, i.e. a whole log,
// which would not down-weight single spikes.) Value and slope are continuous at |r| = d.
template <class T>
T huber_transform(const T& r, double d) {
  using std::sqrt;
  if (d <= 0.0) return r;
  const double a = std::abs(value_of(r));
  if (a <= d) return r;
  const T s = sqrt(2.0 * d * (value_of(r) > 0 ? r : T(-r)) - d * d);
  return value_of(r) > 0 ? s : T(-s);
}

// Rounding to a grid of step Q after Gaussian noise of sigma s leaves a bias that depends on where the true
// value sits in its cell: E[Q(v + n)] = v + sum_k (Q / (pi k)) (-1)^k exp(-2 pi^2 k^2 s^2 / Q^2) sin(2 pi k v / Q).
// It pulls readings towards grid points, most visibly where the signal starts on one (the release from the
// stop) and dwells (turnarounds, rest). Three terms suffice for s >= Q / 4 (the next is below 1e-7 Q).
constexpr double kMinDitherRatio = 0.25;
template <class T>
T dithered_mean(const T& v, double step, double sigma) {
  using std::sin;
  if (step <= 0.0) return v;
  T out = v;
  for (int k = 1; k <= 3; ++k) {
    const double amp = (step / (M_PI * k)) * (k % 2 ? -1.0 : 1.0) * std::exp(-2.0 * M_PI * M_PI * k * k * sigma * sigma / (step * step));
    out += amp * sin((2.0 * M_PI * k / step) * v);
  }
  return out;
}

struct DropResidual {
  const DropLog* log;
  double inv_sigma;  // whitening 1 / noise [1/m]
  double huber;      // threshold in whitened units (0: none)
  double g;
  double q_step = 0;   // quantisation step [m] (0: readings taken as unrounded)
  double q_sigma = 0;  // noise before the rounding [m]

  // theta: scaled (k, p, M_base, c, F_c); nuisance: (t_release [s], height_offset [m]).
  template <class T>
  bool operator()(const T* theta, const T* nuisance, T* residual) const {
    const DropParams<T> d = physical(theta, log->added_mass, g);
    const T& h = nuisance[1];
    const std::vector<double>& comp = log->leg_compression;
    const std::vector<double>& body = log->body_height;
    drop_trajectory(log->t, nuisance[0], d, [&](size_t j, const T& x) {
      residual[2 * j] = huber_transform(T((dithered_mean(x, q_step, q_sigma) - comp[j]) * inv_sigma), huber);
      residual[2 * j + 1] = huber_transform(T((dithered_mean(T(h - x), q_step, q_sigma) - body[j]) * inv_sigma), huber);
    });
    return true;
  }
};

}  // namespace seahop::sysid

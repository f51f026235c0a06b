#pragma once
// The Ceres cost functor of one drop log (private to sysid/src: keeps Ceres out of public headers).
#include <cmath>

#include "seahop/models/hopper_b_drop.h"
#include "seahop/sysid/drop_log.h"

namespace seahop::sysid {

// The physical block is scaled so every entry is O(1): Ceres' trust region, numeric-diff steps and the
// covariance's rank test all see comparable columns.
constexpr double kPhysScale[5] = {1000.0, 0.01, 10.0, 10.0, 1.0};  // k, p, M, c, F_c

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

struct DropResidual {
  const DropLog* log;
  double inv_sigma;  // whitening 1 / noise [1/m]
  double huber;      // threshold in whitened units (0: none)
  double g;

  // theta: scaled (k, p, M_base, c, F_c); nuisance: (t_release [s], height_offset [m]).
  template <class T>
  bool operator()(const T* theta, const T* nuisance, T* residual) const {
    DropParams<T> d{theta[0] * kPhysScale[0], theta[1] * kPhysScale[1], theta[2] * kPhysScale[2] + log->added_mass,
                    theta[3] * kPhysScale[3], theta[4] * kPhysScale[4], g};
    const T& h = nuisance[1];
    const std::vector<double>& comp = log->leg_compression;
    const std::vector<double>& body = log->body_height;
    drop_trajectory(log->t, nuisance[0], d, [&](size_t j, const T& x) {
      residual[2 * j] = huber_transform(T((x - comp[j]) * inv_sigma), huber);
      residual[2 * j + 1] = huber_transform(T((h - x - body[j]) * inv_sigma), huber);
    });
    return true;
  }
};

}  // namespace seahop::sysid

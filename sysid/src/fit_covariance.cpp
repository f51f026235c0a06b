// Covariance models of the drop fit: ceres::Covariance of the physical block, white (scaled by the residual
// variance) or the per-log sandwich, and the delta method for omega_n and zeta.
#include <chrono>
#include <cmath>
#include <limits>

#include <ceres/ceres.h>

#include "drop_residual.h"
#include "fit_steps.h"

namespace seahop::sysid {

namespace {

// Meat of the sandwich: each log's gradient of the cost over the physical block (its nuisance gradient is
// zero at the optimum), with the small-sample factor G / (G - 1).
Eigen::Matrix<double, 5, 5> per_log_meat(ceres::Problem& problem, const FitParameters& p) {
  Eigen::Matrix<double, 5, 5> B = Eigen::Matrix<double, 5, 5>::Zero();
  std::vector<ceres::ResidualBlockId> ids;
  problem.GetResidualBlocks(&ids);
  std::vector<double> res, jac;
  for (size_t i = 0; i < ids.size(); ++i) {
    const ceres::CostFunction* cf = problem.GetCostFunctionForResidualBlock(ids[i]);
    const int nr = cf->num_residuals();
    res.resize(size_t(nr));
    jac.resize(size_t(nr) * 5);
    const double* params[2] = {p.theta, p.nuisance[i].data()};
    double* jacs[2] = {jac.data(), nullptr};
    if (!cf->Evaluate(params, res.data(), jacs)) continue;
    Eigen::Matrix<double, 5, 1> gi = Eigen::Matrix<double, 5, 1>::Zero();
    for (int row = 0; row < nr; ++row)
      for (int a = 0; a < 5; ++a) gi[a] += jac[size_t(row) * 5 + size_t(a)] * res[size_t(row)];
    B += gi * gi.transpose();
  }
  const double G = double(ids.size());
  B *= G / (G - 1.0);
  return B;
}

}  // namespace

void set_covariance(ceres::Problem& problem, FitParameters& p, const FitOptions& opt, FitResult& r) {
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  double* theta = p.theta;
  ceres::Covariance::Options co;
  co.algorithm_type = ceres::SPARSE_QR;
  co.sparse_linear_algebra_library_type = ceres::IsSparseLinearAlgebraLibraryTypeAvailable(ceres::SUITE_SPARSE)
                                              ? ceres::SUITE_SPARSE
                                              : ceres::EIGEN_SPARSE;
  co.num_threads = opt.workers;
  ceres::Covariance covariance(co);
  const std::vector<std::pair<const double*, const double*>> blocks{{theta, theta}};
  const auto c0 = std::chrono::steady_clock::now();
  bool ok;
  {
    QuietGlog quiet;
    ok = covariance.Compute(blocks, &problem);
  }
  double c[25];
  if (ok) ok = covariance.GetCovarianceBlock(theta, theta, c);
  r.covariance_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count();
  if (!ok) {
    r.covariance_status = CovarianceStatus::rank_deficient;
    r.message += "; covariance: the Jacobian is rank deficient (with a single added mass k and M are not "
                 "separable: only k/M, c/M, F_c/M and the precompression are)";
    return;
  }
  const double s2 = r.noise_given ? 1.0 : r.residual_scale * r.residual_scale;
  Eigen::Matrix<double, 5, 5> C0, C;  // C0: scaled parameters, whitened residuals
  for (int a = 0; a < 5; ++a)
    for (int b = 0; b < 5; ++b) C0(a, b) = c[5 * a + b];
  const Eigen::Matrix<double, 5, 1> scale(kPhysScale);
  const Eigen::Matrix<double, 5, 5> S = scale.asDiagonal();
  const Eigen::Matrix<double, 5, 5> C_white = S * C0 * S * s2;
  for (int a = 0; a < 5; ++a) r.white_sigmas[a].sigma = C_white(a, a) > 0 ? std::sqrt(C_white(a, a)) : kNaN;
  const bool robust = opt.covariance == FitOptions::Covariance::per_log_robust && p.nuisance.size() >= 10;
  r.covariance_model = robust ? FitOptions::Covariance::per_log_robust : FitOptions::Covariance::white;
  if (robust) {
    const Eigen::Matrix<double, 5, 5> B = per_log_meat(problem, p);
    C = S * (C0 * B * C0) * S;
  } else {
    C = C_white;
  }
  bool good = C.allFinite();
  for (int a = 0; a < 5; ++a) good = good && C(a, a) > 0;
  if (!good) {
    r.covariance_status = CovarianceStatus::failed;
    r.message += "; covariance: non-finite or non-positive variances";
    return;
  }
  r.covariance_status = CovarianceStatus::ok;
  r.covariance = C;
  for (int a = 0; a < 5; ++a)
    for (int b = 0; b < 5; ++b) r.correlation(a, b) = C(a, b) / std::sqrt(C(a, a) * C(b, b));
  r.k.sigma = std::sqrt(C(0, 0));
  r.precompression.sigma = std::sqrt(C(1, 1));
  r.mass.sigma = std::sqrt(C(2, 2));
  r.damping.sigma = std::sqrt(C(3, 3));
  r.friction.sigma = std::sqrt(C(4, 4));
  // Delta method for the derived quantities (gradients over k, p, M, c, F_c).
  const double k = r.k.value, M = r.mass.value;
  Eigen::Matrix<double, 5, 1> gw, gz;
  gw << 0.5 / std::sqrt(k * M), 0, -0.5 * std::sqrt(k) / std::pow(M, 1.5), 0, 0;
  gz << -0.5 * r.zeta.value / k, 0, -0.5 * r.zeta.value / M, 0.5 / std::sqrt(k * M), 0;
  r.omega_n.sigma = std::sqrt(gw.dot(C * gw));
  r.zeta.sigma = std::sqrt(gz.dot(C * gz));
}

}  // namespace seahop::sysid

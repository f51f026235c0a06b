// The result of the drop fit: its statuses as text, the estimates from the solution, each log's fit
// quality and the residual scale, and the model curve of a log under a result.
#include <cmath>
#include <limits>

#include "drop_residual.h"
#include "fit_steps.h"

namespace seahop::sysid {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

const char* to_string(FitStatus s) {
  switch (s) {
    case FitStatus::converged: return "converged";
    case FitStatus::no_convergence: return "no_convergence";
    case FitStatus::implausible: return "implausible";
    case FitStatus::failed: return "failed";
  }
  return "unknown";
}

const char* to_string(CovarianceStatus s) {
  switch (s) {
    case CovarianceStatus::ok: return "ok";
    case CovarianceStatus::rank_deficient: return "rank_deficient";
    case CovarianceStatus::failed: return "failed";
    case CovarianceStatus::not_computed: return "not_computed";
  }
  return "unknown";
}

const char* to_string(FitOptions::Covariance c) {
  switch (c) {
    case FitOptions::Covariance::per_log_robust: return "per_log_robust";
    case FitOptions::Covariance::white: return "white";
  }
  return "unknown";
}

FitResult unfitted_result() {
  FitResult r;
  r.covariance.setConstant(kNaN);
  r.correlation.setConstant(kNaN);
  r.k.sigma = r.precompression.sigma = r.mass.sigma = r.damping.sigma = r.friction.sigma = kNaN;
  r.omega_n.sigma = r.zeta.sigma = kNaN;
  for (Estimate& e : r.white_sigmas) e.value = e.sigma = kNaN;
  return r;
}

void set_estimates(const FitParameters& p, FitResult& r) {
  r.k.value = p.theta[0] * kPhysScale[0];
  r.precompression.value = p.theta[1] * kPhysScale[1];
  r.mass.value = p.theta[2] * kPhysScale[2];
  r.damping.value = p.theta[3] * kPhysScale[3];
  r.friction.value = p.theta[4] * kPhysScale[4];
  r.omega_n.value = std::sqrt(r.k.value / r.mass.value);
  r.zeta.value = r.damping.value / (2.0 * std::sqrt(r.k.value * r.mass.value));
}

void set_log_fits(const std::vector<DropLog>& logs, const FitParameters& p, const FitOptions& opt, int dof,
                  FitResult& r) {
  // Per-log quality, and the raw whitened residuals for the scale estimate.
  std::vector<double> abs_white;
  double sum_sq_white = 0;
  for (size_t i = 0; i < logs.size(); ++i) {
    const DropLog& log = logs[i];
    const std::vector<double> x = drop_compression(log.t, p.nuisance[i][0], physical(p.theta, log.added_mass, opt.g));
    double mc = 0, mb = 0;
    for (size_t j = 0; j < log.size(); ++j) mc += log.leg_compression[j], mb += log.body_height[j];
    mc /= log.size();
    mb /= log.size();
    double ss_res = 0, ss_tot = 0;
    for (size_t j = 0; j < log.size(); ++j) {
      const double rc = x[j] - log.leg_compression[j];
      const double rb = p.nuisance[i][1] - x[j] - log.body_height[j];
      ss_res += rc * rc + rb * rb;
      ss_tot += std::pow(log.leg_compression[j] - mc, 2) + std::pow(log.body_height[j] - mb, 2);
      abs_white.push_back(std::abs(rc) / r.noise);
      abs_white.push_back(std::abs(rb) / r.noise);
      sum_sq_white += (rc * rc + rb * rb) / (r.noise * r.noise);
    }
    LogFit lf;
    lf.file = log.file;
    lf.added_mass = log.added_mass;
    lf.rms = std::sqrt(ss_res / (2.0 * log.size()));
    lf.fit_percent = ss_tot > 0 ? 100.0 * (1.0 - std::sqrt(ss_res / ss_tot)) : 0.0;
    lf.t_release = p.nuisance[i][0];
    lf.height_offset = p.nuisance[i][1];
    r.logs.push_back(lf);
  }
  // Residual variance: plain least squares uses the mean square; with Huber the robust MAD scale, so spikes
  // do not inflate the sigmas of a fit that has already down-weighted them.
  r.residual_scale = opt.huber > 0 ? 1.4826 * median(abs_white) : std::sqrt(sum_sq_white / dof);
}

std::vector<double> fitted_compression(const DropLog& log, const LogFit& lf, const FitResult& r, double g) {
  const double theta[5] = {r.k.value / kPhysScale[0], r.precompression.value / kPhysScale[1],
                           r.mass.value / kPhysScale[2], r.damping.value / kPhysScale[3],
                           r.friction.value / kPhysScale[4]};
  return drop_compression(log.t, lf.t_release, physical(theta, log.added_mass, g));
}

}  // namespace seahop::sysid

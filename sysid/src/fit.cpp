#include "seahop/sysid/fit.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>

#include <ceres/ceres.h>

#include "drop_residual.h"
#include "fit_initial.h"
#include "seahop/base/errors.h"
#include "seahop/models/hopper_b/drop.h"
#include "seahop/base/validate.h"

namespace seahop::sysid {
namespace {

// Ceres' iterations as progress: iterations done of at most max_num_iterations (Ceres calls it on the
// thread that called Solve).
class ProgressCallback : public ceres::IterationCallback {
 public:
  ProgressCallback(const Progress& p, std::string stage, int max_iterations)
      : progress_(p), stage_(std::move(stage)), max_(max_iterations) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    report(progress_, stage_, std::min<long>(s.iteration, max_), max_);
    return ceres::SOLVER_CONTINUE;
  }

 private:
  const Progress& progress_;
  std::string stage_;
  long max_;
};

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Ceres reports a rank-deficient Jacobian through glog at ERROR level; the result carries it as a status,
// so the log line is held back while the covariance is computed.
struct QuietGlog {
  int saved = FLAGS_minloglevel;
  explicit QuietGlog(bool quiet = true) {
    if (quiet) FLAGS_minloglevel = 3;
  }
  ~QuietGlog() { FLAGS_minloglevel = saved; }
};

ceres::CostFunction* make_cost(const DropResidual& f, int num_residuals, bool numeric) {
  if (numeric)
    return new ceres::NumericDiffCostFunction<DropResidual, ceres::CENTRAL, ceres::DYNAMIC, 5, 2>(
        new DropResidual(f), ceres::TAKE_OWNERSHIP, num_residuals);
  return new ceres::AutoDiffCostFunction<DropResidual, ceres::DYNAMIC, 5, 2>(new DropResidual(f), num_residuals);
}

DropParams<double> physical(const double* theta, double added, double g) {
  return {theta[0] * kPhysScale[0], theta[1] * kPhysScale[1], theta[2] * kPhysScale[2] + added,
          theta[3] * kPhysScale[3], theta[4] * kPhysScale[4], g};
}

// The residual scale of a solution: RMS of the whitened residuals, or with Huber the MAD scale (robust to
// the spikes the fit has down-weighted).
double residual_scale(const std::vector<DropLog>& logs, const double* theta,
                      const std::vector<std::array<double, 2>>& nuisance, double noise, const FitOptions& opt, int dof) {
  std::vector<double> abs_white;
  double sum_sq = 0;
  for (size_t i = 0; i < logs.size(); ++i) {
    const DropLog& log = logs[i];
    const std::vector<double> x = drop_compression(log.t, nuisance[i][0], physical(theta, log.added_mass, opt.g));
    for (size_t j = 0; j < log.size(); ++j) {
      const double rc = (x[j] - log.leg_compression[j]) / noise;
      const double rb = (nuisance[i][1] - x[j] - log.body_height[j]) / noise;
      sum_sq += rc * rc + rb * rb;
      abs_white.push_back(std::abs(rc));
      abs_white.push_back(std::abs(rb));
    }
  }
  return opt.huber > 0 ? 1.4826 * median(abs_white) : std::sqrt(sum_sq / dof);
}

// The noise before rounding, s, from the stage-1 (plain model) solution. A rounded reading y = Q(v + n)
// has E[(y - v)^2] = s^2 + Q^2/12 + sum_k (-1)^k exp(-2 pi^2 k^2 s^2 / Q^2) (Q^2 / (pi^2 k^2) + 4 s^2)
// cos(2 pi k v / Q), which depends on where v sits in its cell. The plain s^2 = total^2 - Q^2/12 assumes the
// readings spread uniformly over the cells; drop logs do not (each rest phase dwells at one v, and the 25
// logs of one added mass rest at the same compression), which left s about 2.5 % high, the rounding model
// about 11 % too weak and the precompression +0.2 sigma off on average. So the mean square of the plain
// residuals (per degree of freedom) is matched to the mean of the expression above over the fitted v,
// solved for s by bisection (it increases with s).
double pre_rounding_noise(const std::vector<DropLog>& logs, const double* theta,
                          const std::vector<std::array<double, 2>>& nuisance, double Q, double g, int dof) {
  constexpr int kTerms = 3;
  double mean_cos[kTerms] = {0, 0, 0}, sum_sq = 0;
  size_t count = 0;
  for (size_t i = 0; i < logs.size(); ++i) {
    const DropLog& log = logs[i];
    const std::vector<double> x = drop_compression(log.t, nuisance[i][0], physical(theta, log.added_mass, g));
    for (size_t j = 0; j < log.size(); ++j) {
      const double v[2] = {x[j], nuisance[i][1] - x[j]}, y[2] = {log.leg_compression[j], log.body_height[j]};
      for (int ch = 0; ch < 2; ++ch) {
        sum_sq += (y[ch] - v[ch]) * (y[ch] - v[ch]);
        for (int k = 1; k <= kTerms; ++k) mean_cos[k - 1] += std::cos(2.0 * M_PI * k * v[ch] / Q);
        ++count;
      }
    }
  }
  for (double& c : mean_cos) c /= double(count);
  const double target = sum_sq / dof;
  auto expected = [&](double s) {
    double e = s * s + Q * Q / 12.0;
    for (int k = 1; k <= kTerms; ++k)
      e += (k % 2 ? -1.0 : 1.0) * std::exp(-2.0 * M_PI * M_PI * k * k * s * s / (Q * Q)) *
           (Q * Q / (M_PI * M_PI * k * k) + 4.0 * s * s) * mean_cos[k - 1];
    return e;
  };
  double lo = kMinDitherRatio * Q, hi = std::max(2.0 * std::sqrt(target), 2.0 * lo);
  if (expected(lo) >= target) return lo;
  for (int it = 0; it < 200 && expected(hi) < target; ++it) hi *= 2.0;  // bounded: expected() grows as hi^2
  for (int it = 0; it < 100 && hi - lo > 1e-12 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (expected(mid) < target ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

}  // namespace

double detect_quantization(const std::vector<DropLog>& logs) {
  // The smallest non-zero step between consecutive compression readings, accepted only if every reading of
  // both channels is an integer multiple of it (to 1e-6 of a step).
  double step = 0;
  for (const DropLog& log : logs)
    for (size_t j = 1; j < log.size(); ++j) {
      const double d = std::abs(log.leg_compression[j] - log.leg_compression[j - 1]);
      if (d > 1e-12 && (step == 0 || d < step)) step = d;
    }
  if (!(step > 0)) return 0.0;
  for (const DropLog& log : logs)
    for (const std::vector<double>* ch : {&log.leg_compression, &log.body_height})
      for (double v : *ch) {
        const double m = v / step;
        if (std::abs(m - std::round(m)) > 1e-6 * std::max(1.0, std::abs(m)) + 1e-6) return 0.0;
      }
  return step;
}

const char* to_string(FitStatus s) {
  switch (s) {
    case FitStatus::converged: return "converged";
    case FitStatus::no_convergence: return "no_convergence";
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

double estimate_noise(const std::vector<DropLog>& logs) {
  // Third differences remove a smooth trajectory (their signal part is ~ x''' dt^3, < 1e-7 m here) and leave
  // white noise with variance (1 + 9 + 9 + 1) sigma^2; the median makes it robust to spikes.
  std::vector<double> d3;
  for (const DropLog& log : logs)
    for (const std::vector<double>* ch : {&log.leg_compression, &log.body_height}) {
      const std::vector<double>& x = *ch;
      for (size_t j = 3; j < x.size(); ++j) d3.push_back(std::abs(x[j] - 3 * x[j - 1] + 3 * x[j - 2] - x[j - 3]));
    }
  return 1.4826 * median(d3) / std::sqrt(20.0);
}

std::vector<double> fitted_compression(const DropLog& log, const LogFit& lf, const FitResult& r, double g) {
  const double theta[5] = {r.k.value / kPhysScale[0], r.precompression.value / kPhysScale[1],
                           r.mass.value / kPhysScale[2], r.damping.value / kPhysScale[3],
                           r.friction.value / kPhysScale[4]};
  return drop_compression(log.t, lf.t_release, physical(theta, log.added_mass, g));
}

void validate(const FitOptions& o) {
  check_range(o.noise, "--noise (0: estimated)", {0.0, 0.01, "m"});
  if (o.huber != 0) check_range(o.huber, "--huber (0: least squares)", {0.1, 100.0, "noise sigmas"});
  if (o.quantization != -1.0) check_range(o.quantization, "--quantization (-1: detect, 0: none)", {0.0, 0.01, "m"});
  if (o.max_iterations < 1 || o.max_iterations > 100000)
    throw InputError("--max-iterations = " + std::to_string(o.max_iterations) + ": expected 1..100000");
  check_range(o.nominal_mass, "--nominal-mass", {0.01, 1e4, "kg"});
  check_range(o.g, "--g", {0.1, 100.0, "m/s^2"});
}

FitResult fit_drops(const std::vector<DropLog>& logs, const FitOptions& opt) {
  const QuietGlog quiet(!opt.verbose);  // Ceres' warnings are in the result's status and message
  FitResult r;
  r.covariance.setConstant(kNaN);
  r.correlation.setConstant(kNaN);
  r.k.sigma = r.precompression.sigma = r.mass.sigma = r.damping.sigma = r.friction.sigma = kNaN;
  r.omega_n.sigma = r.zeta.sigma = kNaN;
  for (Estimate& e : r.white_sigmas) e.value = e.sigma = kNaN;
  if (logs.empty()) {
    r.message = "no logs to fit";
    return r;
  }
  r.noise_given = opt.noise > 0;
  r.noise = r.noise_given ? opt.noise : estimate_noise(logs);
  if (!(r.noise > 0)) r.noise = 1e-6;  // noise-free data (tests): any positive whitening scale will do
  // A log without a drop (the compression never clearly leaves the stop) carries no information on the
  // oscillation and would let k run away: report it instead of fitting.
  for (const DropLog& log : logs) {
    const std::vector<double> xf = median_filter(log.leg_compression, 15);
    const double rise = *std::max_element(xf.begin(), xf.end()) - xf.front();
    if (!(rise > std::max(50.0 * r.noise, 1e-4))) {
      r.message = "log '" + log.file + "' shows no drop (compression rises by " + std::to_string(rise) +
                  " m only): expected a release from the stop";
      return r;
    }
  }
  const InitialGuess ig = initial_guess(logs, r.noise, opt.g, opt.nominal_mass);

  double theta[5] = {ig.k / kPhysScale[0], ig.p / kPhysScale[1], ig.M / kPhysScale[2], ig.c / kPhysScale[3],
                     ig.F_c / kPhysScale[4]};
  std::vector<std::array<double, 2>> nuisance(logs.size());
  for (size_t i = 0; i < logs.size(); ++i) nuisance[i] = {ig.t_release[i], ig.height_offset[i]};
  r.quantization = opt.quantization < 0 ? detect_quantization(logs) : opt.quantization;
  const int dof = std::max(1, 2 * int([&] { size_t n = 0; for (const auto& l : logs) n += l.size(); return n; }()) -
                                  5 - 2 * int(logs.size()));

  // Stage 1 fits the plain trajectory. With quantised logs, stage 2 refits from there predicting each sample
  // as E[Q(x + n)] (dithered_mean), which removes the few-sigma bias that rounding otherwise leaves in the
  // precompression; the pre-rounding noise it needs comes from stage 1's residuals (or --noise).
  std::unique_ptr<ceres::Problem> problem;
  ceres::Solver::Summary summary;
  r.time = 0;
  r.iterations = 0;
  double whiten = r.noise, q_sigma = 0;
  for (int stage = 0; stage < (r.quantization > 0 ? 2 : 1); ++stage) {
    if (stage == 1) {
      // Total residual sigma = sqrt(pre-rounding^2 + Q^2/12); the dither series needs the pre-rounding part.
      const double total = r.noise_given ? std::sqrt(r.noise * r.noise + r.quantization * r.quantization / 12.0)
                                         : r.noise * residual_scale(logs, theta, nuisance, r.noise, opt, dof);
      if (r.noise_given)
        q_sigma = r.noise;
      else if (opt.huber > 0)  // robust scale of spiked data: the uniform-cell approximation
        q_sigma = std::sqrt(std::max(total * total - r.quantization * r.quantization / 12.0,
                                     std::pow(kMinDitherRatio * r.quantization, 2)));
      else
        q_sigma = pre_rounding_noise(logs, theta, nuisance, r.quantization, opt.g, dof);
      q_sigma = std::max(q_sigma, kMinDitherRatio * r.quantization);
      whiten = total;
    }
    problem = std::make_unique<ceres::Problem>();
    int n_res = 0;
    for (size_t i = 0; i < logs.size(); ++i) {
      const DropResidual f{&logs[i], 1.0 / whiten, opt.huber, opt.g, stage == 1 ? r.quantization : 0.0, q_sigma};
      const int nr = int(2 * logs[i].size());
      n_res += nr;
      problem->AddResidualBlock(make_cost(f, nr, opt.numeric_diff), nullptr, theta, nuisance[i].data());
    }
    r.residuals = n_res;
    // Physical bounds: positive stiffness and mass, non-negative losses (keeps the model's "no return to
    // the stop" property, see docs/sysid.md).
    problem->SetParameterLowerBound(theta, 0, 1e-3);
    problem->SetParameterLowerBound(theta, 2, 1e-3);
    problem->SetParameterLowerBound(theta, 3, 0.0);
    problem->SetParameterLowerBound(theta, 4, 0.0);

    ceres::Solver::Options so;
    so.minimizer_type = ceres::TRUST_REGION;
    so.trust_region_strategy_type = ceres::LEVENBERG_MARQUARDT;
    so.linear_solver_type = ceres::DENSE_SCHUR;  // eliminates the per-log blocks: a 5x5 reduced system
    so.max_num_iterations = opt.max_iterations;
    so.num_threads = opt.workers;
    so.function_tolerance = 1e-12;
    so.gradient_tolerance = 1e-12;
    so.parameter_tolerance = 1e-12;
    so.logging_type = ceres::SILENT;
    so.minimizer_progress_to_stdout = false;
    const char* stage_name = stage == 0 ? "fit" : "fit, quantised";
    ProgressCallback progress(opt.progress, stage_name, opt.max_iterations);
    if (opt.progress) so.callbacks.push_back(&progress);
    const auto t0 = std::chrono::steady_clock::now();
    ceres::Solve(so, problem.get(), &summary);
    r.time += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const int stage_iterations = std::max(0, int(summary.iterations.size()) - 1);
    r.iterations += stage_iterations;
    report(opt.progress, stage_name, stage_iterations, stage_iterations);  // it may end before max_iterations
    // A stage that failed (e.g. "Residual and Jacobian evaluation failed") must not be hidden by the next
    // stage converging from where it stopped.
    if (summary.termination_type != ceres::CONVERGENCE && summary.termination_type != ceres::NO_CONVERGENCE) break;
  }
  r.noise = whiten;
  r.quantization_sigma = q_sigma;
  r.message = summary.message;
  r.final_cost = summary.final_cost;
  switch (summary.termination_type) {
    case ceres::CONVERGENCE: r.status = FitStatus::converged; break;
    case ceres::NO_CONVERGENCE: r.status = FitStatus::no_convergence; break;
    default: r.status = FitStatus::failed; break;
  }
  bool finite = std::isfinite(summary.final_cost);
  for (double v : theta) finite = finite && std::isfinite(v);
  if (!finite) {
    r.status = FitStatus::failed;
    r.message = "non-finite parameters or cost: " + r.message;
    return r;
  }
  if (r.status == FitStatus::failed) return r;  // no estimates, and no covariance of a failed evaluation

  r.k.value = theta[0] * kPhysScale[0];
  r.precompression.value = theta[1] * kPhysScale[1];
  r.mass.value = theta[2] * kPhysScale[2];
  r.damping.value = theta[3] * kPhysScale[3];
  r.friction.value = theta[4] * kPhysScale[4];
  r.omega_n.value = std::sqrt(r.k.value / r.mass.value);
  r.zeta.value = r.damping.value / (2.0 * std::sqrt(r.k.value * r.mass.value));

  // Per-log quality, and the raw whitened residuals for the scale estimate.
  std::vector<double> abs_white;
  double sum_sq_white = 0;
  for (size_t i = 0; i < logs.size(); ++i) {
    const DropLog& log = logs[i];
    const std::vector<double> x = drop_compression(log.t, nuisance[i][0], physical(theta, log.added_mass, opt.g));
    double mc = 0, mb = 0;
    for (size_t j = 0; j < log.size(); ++j) mc += log.leg_compression[j], mb += log.body_height[j];
    mc /= log.size();
    mb /= log.size();
    double ss_res = 0, ss_tot = 0;
    for (size_t j = 0; j < log.size(); ++j) {
      const double rc = x[j] - log.leg_compression[j];
      const double rb = nuisance[i][1] - x[j] - log.body_height[j];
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
    lf.t_release = nuisance[i][0];
    lf.height_offset = nuisance[i][1];
    r.logs.push_back(lf);
  }
  // Residual variance: plain least squares uses the mean square; with Huber the robust MAD scale, so spikes
  // do not inflate the sigmas of a fit that has already down-weighted them.
  r.residual_scale = opt.huber > 0 ? 1.4826 * median(abs_white) : std::sqrt(sum_sq_white / dof);

  if (!opt.compute_covariance) return r;
  ceres::Problem& problem_ref = *problem;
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
    ok = covariance.Compute(blocks, &problem_ref);
  }
  double c[25];
  if (ok) ok = covariance.GetCovarianceBlock(theta, theta, c);
  r.covariance_time = std::chrono::duration<double>(std::chrono::steady_clock::now() - c0).count();
  if (!ok) {
    r.covariance_status = CovarianceStatus::rank_deficient;
    r.message += "; covariance: the Jacobian is rank deficient (with a single added mass k and M are not "
                 "separable: only k/M, c/M, F_c/M and the precompression are)";
    return r;
  }
  const double s2 = r.noise_given ? 1.0 : r.residual_scale * r.residual_scale;
  Eigen::Matrix<double, 5, 5> C0, C;  // C0: scaled parameters, whitened residuals
  for (int a = 0; a < 5; ++a)
    for (int b = 0; b < 5; ++b) C0(a, b) = c[5 * a + b];
  const Eigen::Matrix<double, 5, 1> scale(kPhysScale);
  const Eigen::Matrix<double, 5, 5> S = scale.asDiagonal();
  const Eigen::Matrix<double, 5, 5> C_white = S * C0 * S * s2;
  for (int a = 0; a < 5; ++a) r.white_sigmas[a].sigma = C_white(a, a) > 0 ? std::sqrt(C_white(a, a)) : kNaN;
  const bool robust = opt.covariance == FitOptions::Covariance::per_log_robust && logs.size() >= 10;
  r.covariance_model = robust ? "per_log_robust" : "white";
  if (robust) {
    // Meat of the sandwich: each log's gradient of the cost over the physical block (its nuisance gradient
    // is zero at the optimum), with the small-sample factor G / (G - 1).
    Eigen::Matrix<double, 5, 5> B = Eigen::Matrix<double, 5, 5>::Zero();
    std::vector<ceres::ResidualBlockId> ids;
    problem_ref.GetResidualBlocks(&ids);
    std::vector<double> res, jac;
    for (size_t i = 0; i < ids.size(); ++i) {
      const ceres::CostFunction* cf = problem_ref.GetCostFunctionForResidualBlock(ids[i]);
      const int nr = cf->num_residuals();
      res.resize(size_t(nr));
      jac.resize(size_t(nr) * 5);
      const double* params[2] = {theta, nuisance[i].data()};
      double* jacs[2] = {jac.data(), nullptr};
      if (!cf->Evaluate(params, res.data(), jacs)) continue;
      Eigen::Matrix<double, 5, 1> gi = Eigen::Matrix<double, 5, 1>::Zero();
      for (int row = 0; row < nr; ++row)
        for (int a = 0; a < 5; ++a) gi[a] += jac[size_t(row) * 5 + size_t(a)] * res[size_t(row)];
      B += gi * gi.transpose();
    }
    const double G = double(ids.size());
    B *= G / (G - 1.0);
    C = S * (C0 * B * C0) * S;
  } else {
    C = C_white;
  }
  bool good = C.allFinite();
  for (int a = 0; a < 5; ++a) good = good && C(a, a) > 0;
  if (!good) {
    r.covariance_status = CovarianceStatus::failed;
    r.message += "; covariance: non-finite or non-positive variances";
    return r;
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
  return r;
}

}  // namespace seahop::sysid

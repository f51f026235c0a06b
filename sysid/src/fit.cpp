// fit_drops: the joint fit of drop-test logs, from the checks on the logs and the start read off the data,
// through the staged solve, to the estimates, each log's fit and the covariance (the steps: fit_steps.h).
#include "seahop/sysid/fit.h"

#include <algorithm>
#include <cmath>
#include <memory>

#include <ceres/ceres.h>

#include "fit_initial.h"
#include "fit_steps.h"
#include "seahop/base/errors.h"
#include "seahop/base/validate.h"

namespace seahop::sysid {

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
  FitResult r = unfitted_result();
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
  FitParameters p = start_parameters(initial_guess(logs, r.noise, opt.g, opt.nominal_mass));
  r.quantization = opt.quantization < 0 ? detect_quantization(logs) : opt.quantization;
  const int dof = std::max(1, 2 * int([&] { size_t n = 0; for (const auto& l : logs) n += l.size(); return n; }()) -
                                  5 - 2 * int(logs.size()));

  const std::unique_ptr<ceres::Problem> problem = solve_stages(logs, p, opt, dof, r);
  bool finite = std::isfinite(r.final_cost);
  for (double v : p.theta) finite = finite && std::isfinite(v);
  if (!finite) {
    r.status = FitStatus::failed;
    r.message = "non-finite parameters or cost: " + r.message;
    return r;
  }
  if (r.status == FitStatus::failed) return r;  // no estimates, and no covariance of a failed evaluation
  set_estimates(p, r);
  set_log_fits(logs, p, opt, dof, r);
  if (opt.compute_covariance) set_covariance(*problem, p, opt, r);
  check_plausible(logs, r, opt.g);
  return r;
}

}  // namespace seahop::sysid

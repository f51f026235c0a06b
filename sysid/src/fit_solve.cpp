// The solve: Levenberg-Marquardt in one or two stages (plain, then the rounded readings), with Ceres'
// iterations as progress and its glog output held back.
#include <algorithm>
#include <chrono>
#include <cmath>

#include <ceres/ceres.h>

#include "fit_steps.h"

namespace seahop::sysid {
namespace {

// Ceres' iterations as progress (Ceres calls it on the thread that called Solve). How many it takes is
// not known until it converges (a few, where --max-iterations is only the cap), so no total and no ETA.
class ProgressCallback : public ceres::IterationCallback {
 public:
  ProgressCallback(const Progress& p, std::string stage) : progress_(p), stage_(std::move(stage)) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary& s) override {
    report(progress_, stage_, s.iteration, kUnknownTotal);
    return ceres::SOLVER_CONTINUE;
  }

 private:
  const Progress& progress_;
  std::string stage_;
};

ceres::Solver::Options solver_options(const FitOptions& opt) {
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
  return so;
}

}  // namespace

QuietGlog::QuietGlog(bool quiet) : saved_(FLAGS_minloglevel) {
  if (quiet) FLAGS_minloglevel = 3;
}
QuietGlog::~QuietGlog() { FLAGS_minloglevel = saved_; }

std::unique_ptr<ceres::Problem> solve_stages(const std::vector<DropLog>& logs, FitParameters& p,
                                             const FitOptions& opt, int dof, FitResult& r) {
  // Stage 2 predicts each sample as E[Q(x + n)] (dithered_mean), which removes the few-sigma bias that
  // rounding otherwise leaves in the precompression; the pre-rounding noise it needs comes from stage 1's
  // residuals (or --noise).
  std::unique_ptr<ceres::Problem> problem;
  ceres::Solver::Summary summary;
  r.time = 0;
  r.iterations = 0;
  double whiten = r.noise, q_sigma = 0;
  for (int stage = 0; stage < (r.quantization > 0 ? 2 : 1); ++stage) {
    if (stage == 1) {
      const RoundingNoise n = rounding_noise(logs, p, opt, r, dof);
      whiten = n.whiten;
      q_sigma = n.before_rounding;
    }
    problem = build_problem(logs, p, opt, whiten, stage == 1 ? r.quantization : 0.0, q_sigma, &r.residuals);
    ceres::Solver::Options so = solver_options(opt);
    const char* stage_name = stage == 0 ? "fit" : "fit, quantised";
    ProgressCallback progress(opt.progress, stage_name);
    if (opt.progress) so.callbacks.push_back(&progress);
    const auto t0 = std::chrono::steady_clock::now();
    ceres::Solve(so, problem.get(), &summary);
    r.time += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const int stage_iterations = std::max(0, int(summary.iterations.size()) - 1);
    r.iterations += stage_iterations;
    report(opt.progress, stage_name, stage_iterations, stage_iterations);  // now the total is known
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
  return problem;
}

}  // namespace seahop::sysid

// Problem set-up of the drop fit: the scaled start, one autodiff (or numeric-diff) residual block per log
// over the shared physical block and that log's release time and offset, and the physical bounds.
#include <ceres/ceres.h>

#include "drop_residual.h"
#include "fit_steps.h"

namespace seahop::sysid {
namespace {

ceres::CostFunction* make_cost(const DropResidual& f, int num_residuals, bool numeric) {
  if (numeric)
    return new ceres::NumericDiffCostFunction<DropResidual, ceres::CENTRAL, ceres::DYNAMIC, 5, 2>(
        new DropResidual(f), ceres::TAKE_OWNERSHIP, num_residuals);
  return new ceres::AutoDiffCostFunction<DropResidual, ceres::DYNAMIC, 5, 2>(new DropResidual(f), num_residuals);
}

}  // namespace

FitParameters start_parameters(const InitialGuess& ig) {
  FitParameters p{{ig.k / kPhysScale[0], ig.p / kPhysScale[1], ig.M / kPhysScale[2], ig.c / kPhysScale[3],
                   ig.F_c / kPhysScale[4]},
                  std::vector<std::array<double, 2>>(ig.t_release.size())};
  for (size_t i = 0; i < p.nuisance.size(); ++i) p.nuisance[i] = {ig.t_release[i], ig.height_offset[i]};
  return p;
}

std::unique_ptr<ceres::Problem> build_problem(const std::vector<DropLog>& logs, FitParameters& p,
                                              const FitOptions& opt, double whiten, double q_step, double q_sigma,
                                              int* residuals) {
  auto problem = std::make_unique<ceres::Problem>();
  int n_res = 0;
  for (size_t i = 0; i < logs.size(); ++i) {
    const DropResidual f{&logs[i], 1.0 / whiten, opt.huber, opt.g, q_step, q_sigma};
    const int nr = int(2 * logs[i].size());
    n_res += nr;
    problem->AddResidualBlock(make_cost(f, nr, opt.numeric_diff), nullptr, p.theta, p.nuisance[i].data());
  }
  *residuals = n_res;
  // Physical bounds: positive stiffness and mass, non-negative losses (keeps the model's "no return to
  // the stop" property, see docs/sysid.md).
  problem->SetParameterLowerBound(p.theta, 0, 1e-3);
  problem->SetParameterLowerBound(p.theta, 2, 1e-3);
  problem->SetParameterLowerBound(p.theta, 3, 0.0);
  problem->SetParameterLowerBound(p.theta, 4, 0.0);
  return problem;
}

}  // namespace seahop::sysid

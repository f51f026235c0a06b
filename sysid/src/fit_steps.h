#pragma once
// The steps of fit_drops (fit.cpp), private to sysid/src: the problem and its residual blocks
// (fit_problem.cpp), the staged solve (fit_solve.cpp), the noise models (fit_noise.cpp), the result
// (fit_result.cpp) and the covariance models (fit_covariance.cpp).
#include <array>
#include <cstddef>
#include <memory>
#include <vector>

#include "fit_initial.h"
#include "seahop/sysid/fit.h"

namespace ceres {
class Problem;
}

namespace seahop::sysid {

// The unknowns: theta, the physical block scaled by kPhysScale (k, p, M_base, c, F_c), and per log its
// release time [s] and body-height offset [m]. Ceres' problems point into it while they live. theta stays
// inline (fit_drops holds it on its stack) and the nuisance in a vector: ceres::Covariance orders the
// Jacobian's columns by the blocks' addresses, so where they live can change the last bits of the sigmas.
struct FitParameters {
  double theta[5];
  std::vector<std::array<double, 2>> nuisance;
};

// Ceres reports a rank-deficient Jacobian through glog at ERROR level; the result carries it as a status,
// so glog is held back (quiet) while one of these lives.
class QuietGlog {
 public:
  explicit QuietGlog(bool quiet = true);
  ~QuietGlog();
  QuietGlog(const QuietGlog&) = delete;
  QuietGlog& operator=(const QuietGlog&) = delete;

 private:
  int saved_;
};

// --- problem set-up (fit_problem.cpp)
FitParameters start_parameters(const InitialGuess& ig);
// One stage as a Ceres problem: a residual block per log (whitened by 1 / whiten; predicting rounded
// readings when q_step > 0) and the physical bounds. *residuals: how many residuals it has.
std::unique_ptr<ceres::Problem> build_problem(const std::vector<DropLog>& logs, FitParameters& p,
                                              const FitOptions& opt, double whiten, double q_step, double q_sigma,
                                              int* residuals);

// --- the solve (fit_solve.cpp)
// Stage 1 fits the plain trajectory, then with quantised logs (r.quantization > 0) stage 2 the rounded
// readings, from p (left at the solution). Sets r's status, message, final_cost, iterations, time,
// residuals, noise (the whitening sigma) and quantization_sigma; r.noise and r.quantization come in set.
// Returns the last stage's problem, on which the covariance is computed.
std::unique_ptr<ceres::Problem> solve_stages(const std::vector<DropLog>& logs, FitParameters& p,
                                             const FitOptions& opt, int dof, FitResult& r);

// --- noise models (fit_noise.cpp)
struct RoundingNoise {
  double whiten;           // total residual sigma: the noise before rounding and the rounding [m]
  double before_rounding;  // what the rounding model needs [m], at least kMinDitherRatio of the step
};
// From stage 1's solution in p, for readings rounded to r.quantization; r.noise and r.noise_given as
// stage 1 used them.
RoundingNoise rounding_noise(const std::vector<DropLog>& logs, const FitParameters& p, const FitOptions& opt,
                             const FitResult& r, int dof);

// --- the result (fit_result.cpp)
FitResult unfitted_result();  // status failed, every sigma and the covariance NaN
// The estimates (and omega_n, zeta) from the solution.
void set_estimates(const FitParameters& p, FitResult& r);
// Each log's fit quality and the residual scale of the solution.
void set_log_fits(const std::vector<DropLog>& logs, const FitParameters& p, const FitOptions& opt, int dof,
                  FitResult& r);

// --- plausibility (fit_plausible.cpp)
// The log whose 1/omega^2 the line through the other logs misses by far the most (index), or -1.
int suspect_log(const std::vector<DropLog>& logs, double noise);
// A converged fit whose estimates a parameter file refuses becomes implausible, its message naming the
// estimate and the suspect log (r.suspect_log) or why none stands out.
void check_plausible(const std::vector<DropLog>& logs, FitResult& r, double g);

// --- covariance models (fit_covariance.cpp)
// The sigmas, covariance and correlation under opt.covariance (per-log sandwich or white), on the problem of
// the last stage; sets r's covariance_status, covariance_model, white_sigmas and covariance_time.
void set_covariance(ceres::Problem& problem, FitParameters& p, const FitOptions& opt, FitResult& r);

}  // namespace seahop::sysid

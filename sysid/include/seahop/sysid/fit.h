#pragma once
// Joint fit of the passive drop model (docs/model.md, drop model) to drop-test logs with Ceres: k, precompression, base
// mass, viscous damping and Coulomb friction shared by all logs, plus per-log release time and body-height
// offset. Residuals are model-minus-measured compression and body height at every sample, from the
// templated exact piecewise-linear integrator (seahop/models/hopper_b/drop.h) differentiated by Ceres autodiff,
// whitened by the measurement noise.
//
// Follows Ceres' own pattern: Options with documented defaults in, a Result that says what happened out;
// numerical trouble (no convergence, rank-deficient covariance) is a status, never an exception or a NaN.
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <nlohmann/json_fwd.hpp>

#include "seahop/base/progress.h"
#include "seahop/plot/figure.h"
#include "seahop/sysid/drop_log.h"

namespace seahop::sysid {

struct FitOptions {
  // Measurement noise sigma on each channel [m]. 0: estimated from the data (third differences), and the
  // covariance is scaled by the fitted residual variance.
  double noise = 0.0;
  // Huber threshold in noise sigmas, applied per sample (0: plain least squares). 1.345 is the usual choice.
  double huber = 0.0;
  // Encoder resolution [m]: -1 detects it (every reading a multiple of one step), 0 treats readings as
  // unrounded. When known, the model predicts the mean of a rounded noisy reading (see docs/sysid.md).
  double quantization = -1.0;
  bool numeric_diff = false;  // central differences instead of autodiff (for the benchmark's comparison)
  int max_iterations = 100;
  bool compute_covariance = true;
  // How the sigmas treat the residuals. per_log_robust (default): a sandwich over logs, C0 (sum_i g_i g_i^T)
  // C0 with C0 from ceres::Covariance and g_i each log's gradient, valid when errors are correlated within
  // a log (quantisation at rest is the same for a whole rest phase) but independent across logs; needs at
  // least 10 logs, else white is used. white: ceres::Covariance scaled by the residual variance (or as is
  // when the noise is given), valid for white noise only.
  enum class Covariance { per_log_robust, white } covariance = Covariance::per_log_robust;
  int workers = 1;            // Ceres' worker threads (the fit does not depend on them)
  double g = 9.81;            // [m/s^2]
  double nominal_mass = 8.0;  // starting base mass [kg] when the added masses cannot separate k and M
  bool verbose = false;       // let Ceres' glog messages through (otherwise the result carries them)
  // Optional: "fit" (then "fit, quantised" for the second stage) iterations done of at most max_iterations.
  Progress progress;
};
// Throws InputError naming the option (--noise, --huber, --quantization, --max-iterations, --nominal-mass,
// --g) for a value outside its physically meaningful range.
void validate(const FitOptions& o);

struct Estimate {
  double value = 0;
  double sigma = 0;  // NaN when the covariance is unavailable (written as null)
};

// implausible: Ceres converged, but to an estimate outside the physical range (a parameter file would refuse
// it), e.g. from a log with a wrong added mass or time unit; the message names the estimate and the log.
enum class FitStatus { converged, no_convergence, implausible, failed };
enum class CovarianceStatus { ok, rank_deficient, failed, not_computed };
const char* to_string(FitStatus s);
const char* to_string(CovarianceStatus s);
const char* to_string(FitOptions::Covariance c);  // "per_log_robust" or "white"

struct LogFit {
  std::string file;
  double added_mass = 0;     // [kg]
  double fit_percent = 0;    // 100 (1 - |model - data| / |data - mean(data)|), both channels
  double rms = 0;            // RMS of model - data over both channels [m]
  double t_release = 0;      // fitted release time [s]
  double height_offset = 0;  // fitted body_height at full extension [m]
};

struct FitResult {
  Estimate k, precompression, mass, damping, friction;  // [N/m], [m], [kg], [N s/m], [N]
  Estimate omega_n, zeta;                                // sqrt(k/M) [rad/s], c / (2 sqrt(k M)) [-]
  Eigen::Matrix<double, 5, 5> covariance;   // over (k, precompression, mass, damping, friction); NaN if none
  Eigen::Matrix<double, 5, 5> correlation;
  std::vector<LogFit> logs;
  FitStatus status = FitStatus::failed;
  CovarianceStatus covariance_status = CovarianceStatus::not_computed;
  // The covariance model the sigmas use: FitOptions::covariance, or white with fewer than 10 logs; none
  // where the fit or its covariance stopped before one was chosen (written as "").
  std::optional<FitOptions::Covariance> covariance_model;
  Estimate white_sigmas[5];      // the white-noise sigmas for comparison (value unused)
  std::string message;        // Ceres' termination message / why the covariance is missing / implausible
  std::string suspect_log;    // implausible: the log that disagrees with the others ("" if none stands out)
  int iterations = 0;
  double time = 0;            // solver wall time [s]
  double covariance_time = 0; // [s]
  double noise = 0;           // whitening sigma used [m]
  double quantization = 0;    // rounding step used [m] (0: none)
  double quantization_sigma = 0;  // noise before rounding used by the rounding model [m]
  bool noise_given = false;
  double residual_scale = 1;  // sigma of the whitened residuals (covariance scaled by its square)
  double final_cost = 0;
  int residuals = 0;
};

FitResult fit_drops(const std::vector<DropLog>& logs, const FitOptions& options = {});

// Robust noise estimate over all logs and both channels: 1.4826 MAD(third difference) / sqrt(20) [m].
double estimate_noise(const std::vector<DropLog>& logs);

// The common rounding step of all readings [m], or 0 if they are not on one grid.
double detect_quantization(const std::vector<DropLog>& logs);

// Model compression for a log under a result (for plots and checks).
std::vector<double> fitted_compression(const DropLog& log, const LogFit& lf, const FitResult& r, double g = 9.81);

// JSON (docs/json.md): k, precompression, M, c_k, F_k, omega_n, zeta as {value, sigma};
// correlation; logs; solver) plus units and the noise used.
nlohmann::json to_json(const FitResult& r);
// fitted.yaml: `preset: hopper-b` and M, k, precompression, c_k, F_k, g with their sigmas in comments, a file
// that --config accepts for the SLIP commands and for hopper-b (sysid/src/fitted_yaml.cpp).
std::string fitted_yaml(const FitResult& r, double g = 9.81);
// SVG: measured vs fitted compression for a few logs, and their residuals.
std::string fit_plot_svg(const std::vector<DropLog>& logs, const FitResult& r, double g = 9.81,
                         const FigureOptions& fig = {});

}  // namespace seahop::sysid

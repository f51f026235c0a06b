// A converged fit is only as good as the logs it was given: one log with a mislabelled added mass, or time
// in ms read as s, pulls the joint fit to estimates no hopper has (k = 2e10 N/m, M = 2e8 kg, or a
// precompression of 90 km) while Ceres reports convergence. Such a fit is `implausible`: the message names
// the estimate that a parameter file refuses (by the very checks `--config fitted.yaml` applies) and the
// log that disagrees with the others.
//
// The per-log test: each log's 1/omega^2, read off its own turnarounds, is (M + added mass) / k, a straight
// line in the added mass. A log is suspect when the line through the other logs misses it by far more than
// it misses any other log (a deleted residual), which a wrong added mass or a wrong time unit does and an
// honest log does not.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "fit_initial.h"
#include "fit_steps.h"
#include "seahop/base/errors.h"
#include "seahop/models/hopper_b/params.h"
#include "seahop/models/params.h"

namespace seahop::sysid {
namespace {

// A log is suspect when its relative deleted residual is at least this large (the period 10 % off) ...
constexpr double kSuspectResidual = 0.2;
// ... and this many times the next largest one.
constexpr double kSuspectDominance = 3.0;

// The value as fitted.yaml writes it (%.9g), so that the check sees what a reader of the file would.
double as_written(double v) {
  char b[40];
  std::snprintf(b, sizeof b, "%.9g", v);
  return std::strtod(b, nullptr);
}

// What a parameter file refuses of the estimates ("" when nothing): the SLIP commands' checks (preset
// hopper-b with M, k, precompression, g) and hopper-b's (every key), as for `--config fitted.yaml`.
std::string refused_estimate(const FitResult& r, double g) {
  try {
    Params p = preset("hopper-b");
    set_param(p, "M", as_written(r.mass.value));
    set_param(p, "k", as_written(r.k.value));
    set_param(p, "precompression", as_written(r.precompression.value));
    set_param(p, "g", as_written(g));
    validate(p, "fitted.yaml");
    HopperBParams hb = hopper_b_preset();
    set_hopper_b_param(hb, "M", as_written(r.mass.value));
    set_hopper_b_param(hb, "k", as_written(r.k.value));
    set_hopper_b_param(hb, "precompression", as_written(r.precompression.value));
    set_hopper_b_param(hb, "c_k", as_written(r.damping.value));
    set_hopper_b_param(hb, "F_k", as_written(r.friction.value));
    set_hopper_b_param(hb, "g", as_written(g));
    validate(hb, "fitted.yaml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

// 1/omega^2 of log i predicted by the others: their least-squares line in the added mass, or their mean
// where they all carry one added mass (then only a log of that mass can be predicted). NaN: no prediction.
double predicted_without(std::size_t i, const std::vector<double>& inv_w2, const std::vector<DropLog>& logs) {
  double n = 0, ma = 0, my = 0;
  for (std::size_t j = 0; j < logs.size(); ++j)
    if (j != i) n += 1, ma += logs[j].added_mass, my += inv_w2[j];
  if (n < 2) return NAN;
  ma /= n;
  my /= n;
  double sxx = 0, sxy = 0;
  for (std::size_t j = 0; j < logs.size(); ++j)
    if (j != i) sxx += std::pow(logs[j].added_mass - ma, 2), sxy += (logs[j].added_mass - ma) * (inv_w2[j] - my);
  if (sxx > 1e-12 * n) return my + sxy / sxx * (logs[i].added_mass - ma);
  return logs[i].added_mass == ma ? my : NAN;
}

std::string number(const char* format, double v) {
  char b[60];
  std::snprintf(b, sizeof b, format, v);
  return b;
}

}  // namespace

int suspect_log(const std::vector<DropLog>& logs, double noise) {
  const std::vector<double> inv_w2 = inverse_omega_squared(logs, noise);
  int worst = -1;
  double largest = 0, second = 0;
  for (std::size_t i = 0; i < logs.size(); ++i) {
    const double pred = predicted_without(i, inv_w2, logs);
    if (!(pred > 0) || !std::isfinite(inv_w2[i])) continue;
    const double r = std::abs(inv_w2[i] - pred) / pred;
    if (r > largest) {
      second = largest;
      largest = r;
      worst = static_cast<int>(i);
    } else {
      second = std::max(second, r);
    }
  }
  return largest >= kSuspectResidual && largest >= kSuspectDominance * second ? worst : -1;
}

void check_plausible(const std::vector<DropLog>& logs, FitResult& r, double g) {
  if (r.status != FitStatus::converged) return;
  const std::string refused = refused_estimate(r, g);
  if (refused.empty()) return;
  r.status = FitStatus::implausible;
  std::string why = "converged to an estimate outside the physical range, which fitted.yaml cannot carry (" +
                    refused + ")";
  const int s = suspect_log(logs, r.noise);
  if (s >= 0) {
    r.suspect_log = logs[s].file;
    why += "; suspect log '" + logs[s].file + "' (added_mass " + number("%g", logs[s].added_mass) +
           " kg): its oscillation period disagrees with the other logs' line of 1/omega^2 against added mass; "
           "check its added mass and its time unit";
  } else {
    std::vector<double> dt;
    for (const DropLog& log : logs)
      for (std::size_t j = 1; j < log.size(); ++j) dt.push_back(log.t[j] - log.t[j - 1]);
    const double step = dt.empty() ? NAN : median(dt);
    why += "; no single log disagrees with the others: check the added masses and the time unit of all logs";
    if (step >= 0.05) why += " (they are sampled every " + number("%g", step) + " s: is the time in ms?)";
  }
  r.message = why + "; solver: " + r.message;
}

}  // namespace seahop::sysid

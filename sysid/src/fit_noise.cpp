// Noise models of the drop fit: the robust noise estimate, the detection of rounded readings, and the noise
// before rounding that stage 2's rounding model needs.
#include <algorithm>
#include <cmath>

#include "drop_residual.h"
#include "fit_steps.h"

namespace seahop::sysid {
namespace {

// The residual scale of a solution: RMS of the whitened residuals, or with Huber the MAD scale (robust to
// the spikes the fit has down-weighted).
double residual_scale(const std::vector<DropLog>& logs, const FitParameters& p, double noise, const FitOptions& opt,
                      int dof) {
  std::vector<double> abs_white;
  double sum_sq = 0;
  for (size_t i = 0; i < logs.size(); ++i) {
    const DropLog& log = logs[i];
    const std::vector<double> x = drop_compression(log.t, p.nuisance[i][0], physical(p.theta, log.added_mass, opt.g));
    for (size_t j = 0; j < log.size(); ++j) {
      const double rc = (x[j] - log.leg_compression[j]) / noise;
      const double rb = (p.nuisance[i][1] - x[j] - log.body_height[j]) / noise;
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
double pre_rounding_noise(const std::vector<DropLog>& logs, const FitParameters& p, double Q, double g, int dof) {
  constexpr int kTerms = 3;
  double mean_cos[kTerms] = {0, 0, 0}, sum_sq = 0;
  size_t count = 0;
  for (size_t i = 0; i < logs.size(); ++i) {
    const DropLog& log = logs[i];
    const std::vector<double> x = drop_compression(log.t, p.nuisance[i][0], physical(p.theta, log.added_mass, g));
    for (size_t j = 0; j < log.size(); ++j) {
      const double v[2] = {x[j], p.nuisance[i][1] - x[j]}, y[2] = {log.leg_compression[j], log.body_height[j]};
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

RoundingNoise rounding_noise(const std::vector<DropLog>& logs, const FitParameters& p, const FitOptions& opt,
                             const FitResult& r, int dof) {
  // Total residual sigma = sqrt(pre-rounding^2 + Q^2/12); the dither series needs the pre-rounding part.
  const double total = r.noise_given ? std::sqrt(r.noise * r.noise + r.quantization * r.quantization / 12.0)
                                     : r.noise * residual_scale(logs, p, r.noise, opt, dof);
  double q_sigma;
  if (r.noise_given)
    q_sigma = r.noise;
  else if (opt.huber > 0)  // robust scale of spiked data: the uniform-cell approximation
    q_sigma = std::sqrt(std::max(total * total - r.quantization * r.quantization / 12.0,
                                 std::pow(kMinDitherRatio * r.quantization, 2)));
  else
    q_sigma = pre_rounding_noise(logs, p, r.quantization, opt.g, dof);
  return {total, std::max(q_sigma, kMinDitherRatio * r.quantization)};
}

}  // namespace seahop::sysid

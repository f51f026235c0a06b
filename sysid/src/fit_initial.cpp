#include "fit_initial.h"

#include <algorithm>
#include <array>
#include <cmath>

namespace seahop::sysid {

double median(std::vector<double> v) {
  if (v.empty()) return 0.0;
  const size_t m = v.size() / 2;
  std::nth_element(v.begin(), v.begin() + long(m), v.end());
  return v[m];
}

std::vector<double> median_filter(const std::vector<double>& x, int width) {
  const long n = long(x.size()), h = width / 2;
  std::vector<double> out(x.size()), win;
  for (long j = 0; j < n; ++j) {
    const long a = std::max(0L, j - h), b = std::min(n - 1, j + h);
    win.assign(x.begin() + a, x.begin() + b + 1);
    out[size_t(j)] = median(win);
  }
  return out;
}

namespace {

// What one log says about itself: the turnarounds of a Coulomb + viscous oscillator released at rest.
struct LogShape {
  double t_release = 0, half_period = 0, height_offset = 0, x_rest = 0;
  bool decay = false;        // enough turnarounds for E, x_eq and F/k below
  double E = 0, x_eq = 0, f_over_k = 0;
};

// Least squares for small dense systems (normal equations; well conditioned here).
bool solve3(const std::vector<std::array<double, 4>>& rows, double out[3]) {
  double A[3][3] = {}, b[3] = {};
  for (const auto& r : rows)
    for (int i = 0; i < 3; ++i) {
      b[i] += r[i] * r[3];
      for (int j = 0; j < 3; ++j) A[i][j] += r[i] * r[j];
    }
  const double det = A[0][0] * (A[1][1] * A[2][2] - A[1][2] * A[2][1]) - A[0][1] * (A[1][0] * A[2][2] - A[1][2] * A[2][0]) +
                     A[0][2] * (A[1][0] * A[2][1] - A[1][1] * A[2][0]);
  if (!(std::abs(det) > 1e-300)) return false;
  for (int c = 0; c < 3; ++c) {
    double M[3][3];
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) M[i][j] = j == c ? b[i] : A[i][j];
    out[c] = (M[0][0] * (M[1][1] * M[2][2] - M[1][2] * M[2][1]) - M[0][1] * (M[1][0] * M[2][2] - M[1][2] * M[2][0]) +
              M[0][2] * (M[1][0] * M[2][1] - M[1][1] * M[2][0])) / det;
  }
  return true;
}

LogShape log_shape(const DropLog& log, double noise) {
  LogShape sh;
  const std::vector<double> xf = median_filter(log.leg_compression, 15);
  const size_t n = xf.size();
  const double x_pre = median(std::vector<double>(xf.begin(), xf.begin() + long(std::min<size_t>(n, 10))));
  const size_t i_peak = size_t(std::max_element(xf.begin(), xf.end()) - xf.begin());
  const double amplitude = xf[i_peak] - x_pre;
  const double thr = std::max(0.02 * amplitude, 5.0 * noise);
  size_t i_rel = 0;
  while (i_rel < i_peak && xf[i_rel] - x_pre <= thr) ++i_rel;
  // x ~ (A w^2 / 2) tau^2 just after the release, A ~ amplitude / 2 and w ~ pi / (t_peak - t_release).
  double t_r = log.t[i_rel];
  for (int it = 0; it < 3; ++it) {
    const double w = M_PI / std::max(log.t[i_peak] - t_r, 1e-3);
    t_r = log.t[i_rel] - std::sqrt(2.0 * thr / std::max(0.5 * amplitude * w * w, 1e-9));
  }
  sh.t_release = t_r;
  sh.half_period = std::max(log.t[i_peak] - t_r, 1e-3);
  sh.x_rest = median(std::vector<double>(xf.end() - long(std::max<size_t>(1, n / 10)), xf.end()));
  std::vector<double> sum(n);
  for (size_t j = 0; j < n; ++j) sum[j] = log.body_height[j] + log.leg_compression[j];
  sh.height_offset = median(sum);

  // Turnarounds: every half damped period after the release, alternately maxima and minima; stop when the
  // swing drops into the noise (the body sticks).
  std::vector<double> tn{t_r}, xn{0.0};
  const double swing_min = std::max(30.0 * noise, 2e-4);
  for (int k = 1; k < 64; ++k) {
    const double tc = t_r + k * sh.half_period, w = 0.25 * sh.half_period;
    if (tc + w > log.t.back()) break;
    size_t best = n;
    for (size_t j = 0; j < n; ++j)
      if (log.t[j] >= tc - w && log.t[j] <= tc + w &&
          (best == n || ((k % 2 == 1) ? xf[j] > xf[best] : xf[j] < xf[best])))
        best = j;
    if (best == n || std::abs(xf[best] - xn.back()) < swing_min) break;
    tn.push_back(log.t[best]);
    xn.push_back(xf[best]);
  }
  if (tn.size() >= 3) {  // refine the half period from the turnaround times (n >= 1)
    double st = 0, sk = 0, skk = 0, skt = 0;
    const double m = double(tn.size() - 1);
    for (size_t k = 1; k < tn.size(); ++k) st += tn[k], sk += k, skk += double(k * k), skt += k * tn[k];
    const double slope = (m * skt - sk * st) / (m * skk - sk * sk);
    if (slope > 0) sh.half_period = slope;
  }
  // x_{n+1} = x_eq (1 + E) - s_n (F/k)(1 + E) - E x_n, s_n = +1 while compressing (n even).
  if (xn.size() >= 4) {
    std::vector<std::array<double, 4>> rows;
    for (size_t k = 0; k + 1 < xn.size(); ++k) rows.push_back({1.0, k % 2 == 0 ? -1.0 : 1.0, -xn[k], xn[k + 1]});
    double sol[3];
    if (solve3(rows, sol) && sol[2] > 0.0 && sol[2] < 1.0) {
      sh.E = sol[2];
      sh.x_eq = sol[0] / (1.0 + sh.E);
      sh.f_over_k = std::max(0.0, sol[1] / (1.0 + sh.E));
      sh.decay = true;
    }
  }
  return sh;
}

// omega^2 = omega_d^2 + sigma^2, sigma = ln(E) / half period (E = 0.66 at zeta 0.13).
double inverse_omega_squared(const LogShape& sh) {
  const double wd = M_PI / sh.half_period, sigma = sh.decay ? std::log(sh.E) / sh.half_period : 0.0;
  return 1.0 / (wd * wd + sigma * sigma);
}

}  // namespace

std::vector<double> inverse_omega_squared(const std::vector<DropLog>& logs, double noise) {
  std::vector<double> v;
  for (const DropLog& log : logs) v.push_back(inverse_omega_squared(log_shape(log, noise)));
  return v;
}

InitialGuess initial_guess(const std::vector<DropLog>& logs, double noise, double g, double nominal_mass) {
  InitialGuess ig{};
  std::vector<LogShape> shapes;
  std::vector<double> inv_w2, added;
  for (const DropLog& log : logs) {
    const LogShape sh = log_shape(log, noise);
    inv_w2.push_back(inverse_omega_squared(sh));
    added.push_back(log.added_mass);
    ig.t_release.push_back(sh.t_release);
    ig.height_offset.push_back(sh.height_offset);
    shapes.push_back(sh);
  }
  // 1 / omega^2 = M / k + added / k: a straight line in the added mass.
  const size_t m = logs.size();
  double ma = 0, my = 0;
  for (size_t i = 0; i < m; ++i) ma += added[i] / m, my += inv_w2[i] / m;
  double sxx = 0, sxy = 0;
  for (size_t i = 0; i < m; ++i) sxx += (added[i] - ma) * (added[i] - ma), sxy += (added[i] - ma) * (inv_w2[i] - my);
  bool separable = false;
  if (sxx > 1e-6 * m) {
    const double slope = sxy / sxx, intercept = my - slope * ma;
    if (slope > 0 && intercept > 0) {
      ig.k = 1.0 / slope;
      ig.M = intercept / slope;
      separable = ig.M > 0.1 && ig.M < 1e3;
    }
  }
  if (!separable) {
    ig.M = nominal_mass;
    double w2 = 0;
    for (size_t i = 0; i < m; ++i) w2 += (nominal_mass + added[i]) / inv_w2[i] / (nominal_mass * m);
    ig.k = nominal_mass * w2;
  }
  // Rest: k (p + x_eq) = (M + added) g; losses from the turnaround decay where a log shows enough of it.
  double p = 0, c = 0, f = 0;
  int nd = 0;
  for (size_t i = 0; i < m; ++i) {
    const LogShape& sh = shapes[i];
    const double Mi = ig.M + added[i];
    p += (Mi * g / ig.k - (sh.decay ? sh.x_eq : sh.x_rest)) / m;
    if (sh.decay) {
      c += -2.0 * Mi * std::log(sh.E) / sh.half_period;
      f += ig.k * sh.f_over_k;
      ++nd;
    }
  }
  ig.p = p;
  ig.c = nd ? c / nd : 2.0 * 0.1 * std::sqrt(ig.k * ig.M);
  ig.F_c = nd ? f / nd : 0.5;
  return ig;
}

}  // namespace seahop::sysid

#include "seahop/symmetry/symmetry.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <unsupported/Eigen/AutoDiff>

#include "seahop/models/simulator.h"

namespace seahop {
namespace {

// Forward-mode derivative in alpha: L_a' = alpha' dL_a/dalpha needs the derivative of eq. (7) along the law,
// which automatic differentiation gives without a hand-differentiated copy of eq. (4).
using AD = Eigen::AutoDiffScalar<Eigen::Matrix<double, 1, 1>>;

template <class T>
struct LawState {
  Vec4<T> s;  // [L, L', alpha, alpha']
  T Lddot;
  T alphaddot;
};

// The closed-form symmetric trajectory at angle alpha (see symmetry.h). Time derivatives follow from
// d/dt = u d/dalpha with u = alpha'; L(u) is differentiated by hand twice (it is a two-term closed form).
template <class T>
LawState<T> law_state(const SymmetricLaw& law, const T& alpha, const Params& p) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const double a = law.a, b = law.b, C = law.C, g = p.g;
  const double sg = a * std::sin(law.alpha_td) + b < 0 ? -1.0 : 1.0;  // sign of u over the stance
  const T u = a * sin(alpha) + b;
  const T ua = a * cos(alpha);   // du/dalpha
  const T uaa = -a * sin(alpha);  // d2u/dalpha2
  const T w = sg * u;             // |u|
  const T rw = 1.0 / sqrt(w);     // |u|^-1/2
  const T L = g / (a * u) + C * rw;
  const T Lu = -g / (a * u * u) - 0.5 * C * sg * rw / w;
  const T Luu = 2.0 * g / (a * u * u * u) + 0.75 * C * rw / (w * w);
  const T La1 = Lu * ua;                    // dL/dalpha
  const T La2 = Luu * ua * ua + Lu * uaa;  // d2L/dalpha2
  LawState<T> st;
  st.s[kL] = L;
  st.s[kLdot] = u * La1;
  st.s[kAlpha] = alpha;
  st.s[kAlphaDot] = u;
  st.Lddot = u * (ua * La1 + u * La2);
  st.alphaddot = ua * u;
  return st;
}

// 8-point Gauss-Legendre on [lo, hi].
template <class F>
double gauss_legendre(F&& f, double lo, double hi) {
  static const double x[4] = {0.1834346424956498, 0.5255324099163290, 0.7966664774136267, 0.9602898564975363};
  static const double w[4] = {0.3626837833783620, 0.3137066458778873, 0.2223810344533745, 0.1012285362903763};
  const double m = 0.5 * (lo + hi), h = 0.5 * (hi - lo);
  double s = 0;
  for (int i = 0; i < 4; ++i) s += w[i] * (f(m - h * x[i]) + f(m + h * x[i]));
  return s * h;
}

// Golden-section refinement of the maximum of f on [lo, hi] (f unimodal there).
template <class F>
double golden_max(F&& f, double lo, double hi, double fmax_seed) {
  const double r = 0.5 * (std::sqrt(5.0) - 1.0);
  double x1 = hi - r * (hi - lo), x2 = lo + r * (hi - lo);
  double f1 = f(x1), f2 = f(x2);
  for (int it = 0; it < 60 && hi - lo > 1e-13; ++it) {
    if (f1 > f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - r * (hi - lo);
      f1 = f(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + r * (hi - lo);
      f2 = f(x2);
    }
  }
  return std::max({fmax_seed, f1, f2});
}

}  // namespace

std::string to_string(SymmetryStatus s) {
  switch (s) {
    case SymmetryStatus::ok: return "ok";
    case SymmetryStatus::no_touchdown: return "no_touchdown";
    case SymmetryStatus::vertical_touchdown: return "vertical_touchdown";
    case SymmetryStatus::wrong_direction: return "wrong_direction";
    case SymmetryStatus::stalls: return "stalls";
    case SymmetryStatus::leg_collapse: return "leg_collapse";
  }
  return "?";
}

SymmetricLaw::Eval SymmetricLaw::at(double alpha, const Params& p) const {
  AD al(alpha, 1, 0);
  const LawState<AD> st = law_state(*this, al, p);
  const AD La = actuator_length_eq7<AD>(st.s, st.Lddot, p);
  Eval e;
  for (int i = 0; i < 4; ++i) e.s[i] = st.s[i].value();
  e.Lddot = st.Lddot.value();
  e.alphaddot = st.alphaddot.value();
  e.La = La.value();
  e.dLa = e.s[kAlphaDot] * La.derivatives()(0);  // d/dt = alpha' d/dalpha
  e.Lk = spring_length(e.s[kL], e.La, p);
  return e;
}

double SymmetricLaw::time_to(double alpha) const {
  // dt = dalpha / u; u keeps one sign over the stance, so the integrand is smooth.
  const int n = 16;
  double t = 0;
  for (int i = 0; i < n; ++i) {
    const double lo = alpha_td + (alpha - alpha_td) * i / n, hi = alpha_td + (alpha - alpha_td) * (i + 1) / n;
    t += gauss_legendre([&](double x) { return 1.0 / (a * std::sin(x) + b); }, lo, hi);
  }
  return t;
}

SymmetryPoint enforced_symmetry(const Params& p, double xdot, double y, double alpha_td, const SymmetryOptions& opt) {
  SymmetryPoint pt;
  pt.xdot = xdot;
  pt.y = y;
  const Touchdown td = touchdown(p, xdot, y, alpha_td);
  if (!td.ok) {
    pt.status = SymmetryStatus::no_touchdown;
    return pt;
  }
  pt.td_state = td.state;
  const double c = std::cos(alpha_td), sn = std::sin(alpha_td);
  if (std::fabs(c) < 1e-12) {
    pt.status = SymmetryStatus::vertical_touchdown;
    return pt;
  }
  const double u0 = td.state[kAlphaDot], Ld0 = td.state[kLdot], L0 = td.state[kL];
  if (!((M_PI / 2 - alpha_td) * u0 > 0)) {
    pt.status = SymmetryStatus::wrong_direction;
    return pt;
  }
  SymmetricLaw& law = pt.law;
  law.alpha_td = alpha_td;
  law.alpha_to = M_PI - alpha_td;
  law.a = -2.0 * Ld0 / (L0 * c) - p.g / (L0 * u0);
  law.b = u0 - law.a * sn;
  law.C = (L0 - p.g / (law.a * u0)) * std::sqrt(std::fabs(u0));
  // u is monotone in sin(alpha), which runs from sin(alpha_TD) up to 1 and back: u stays of one sign iff it
  // does at 90 deg.
  if (!((law.a + law.b) * u0 > 0)) {
    pt.status = SymmetryStatus::stalls;
    return pt;
  }

  // Dense scan in alpha (times accumulated piecewise by Gauss-Legendre).
  const int n = std::max(opt.dense_samples, 8);
  const double da = (law.alpha_to - alpha_td) / n;
  double t = 0, best = -1;
  int best_j = 0;
  pt.La_min = pt.Lk_min = std::numeric_limits<double>::infinity();
  pt.La_max = pt.Lk_max = -std::numeric_limits<double>::infinity();
  double L_min = std::numeric_limits<double>::infinity();
  for (int j = 0; j <= n; ++j) {
    const double al = alpha_td + j * da;
    if (j > 0) t += gauss_legendre([&](double x) { return 1.0 / (law.a * std::sin(x) + law.b); }, al - da, al);
    const SymmetricLaw::Eval e = law.at(al, p);
    L_min = std::min(L_min, e.s[kL]);
    pt.La_min = std::min(pt.La_min, e.La);
    pt.La_max = std::max(pt.La_max, e.La);
    pt.Lk_min = std::min(pt.Lk_min, e.Lk);
    pt.Lk_max = std::max(pt.Lk_max, e.Lk);
    if (std::fabs(e.dLa) > best) {
      best = std::fabs(e.dLa);
      best_j = j;
    }
    if (j == 0) pt.La_jump = e.La;  // L_a is 0 in flight
  }
  pt.stance_time = t;
  if (!(L_min > 0)) {
    pt.status = SymmetryStatus::leg_collapse;
    return pt;
  }
  // Refine the extremes between samples (each is unimodal on the two intervals around its best sample).
  auto refine = [&](int j, auto&& f, double seed) {
    const double lo = alpha_td + std::max(j - 1, 0) * da, hi = alpha_td + std::min(j + 1, n) * da;
    return golden_max(f, std::min(lo, hi), std::max(lo, hi), seed);
  };
  pt.max_abs_dLa = refine(best_j, [&](double al) { return std::fabs(law.at(al, p).dLa); }, best);
  // The L_a and L_k extremes are symmetric in alpha about 90 deg; refine them on the scan as well.
  {
    int jmin = 0, jmax = 0, kmin = 0, kmax = 0;
    double vmin = 1e300, vmax = -1e300, wmin = 1e300, wmax = -1e300;
    for (int j = 0; j <= n; ++j) {
      const SymmetricLaw::Eval e = law.at(alpha_td + j * da, p);
      if (e.La < vmin) vmin = e.La, jmin = j;
      if (e.La > vmax) vmax = e.La, jmax = j;
      if (e.Lk < wmin) wmin = e.Lk, kmin = j;
      if (e.Lk > wmax) wmax = e.Lk, kmax = j;
    }
    pt.La_max = refine(jmax, [&](double al) { return law.at(al, p).La; }, vmax);
    pt.La_min = -refine(jmin, [&](double al) { return -law.at(al, p).La; }, -vmin);
    pt.Lk_max = refine(kmax, [&](double al) { return law.at(al, p).Lk; }, wmax);
    pt.Lk_min = -refine(kmin, [&](double al) { return -law.at(al, p).Lk; }, -wmin);
  }

  pt.speed_ok = pt.max_abs_dLa <= opt.v_max;
  pt.travel_ok = pt.La_min >= p.La_min && pt.La_max <= p.La_max;
  pt.spring_ok = pt.Lk_min >= p.Lk_min;
  pt.contact_ok = pt.Lk_max <= p.Lk_max() + 1e-12;
  pt.feasible = pt.speed_ok;

  const int m = std::max(opt.curve_samples, 2);
  const SymmetrySamples cs = symmetry_samples(pt, p, m - 1);
  pt.t = cs.t;
  pt.La = cs.La;
  pt.dLa = cs.dLa;
  for (int j = 0; j < m; ++j)
    pt.Lk.push_back(law.at(alpha_td + (law.alpha_to - alpha_td) * j / (m - 1), p).Lk);
  return pt;
}

SymmetrySamples symmetry_samples(const SymmetryPoint& pt, const Params& p, int n) {
  SymmetrySamples s;
  if (pt.status != SymmetryStatus::ok || n < 1) return s;
  const SymmetricLaw& law = pt.law;
  const double da = (law.alpha_to - law.alpha_td) / n;
  double t = 0;
  for (int j = 0; j <= n; ++j) {
    const double al = law.alpha_td + j * da;
    if (j > 0) t += gauss_legendre([&](double x) { return 1.0 / (law.a * std::sin(x) + law.b); }, al - da, al);
    const SymmetricLaw::Eval e = law.at(al, p);
    s.t.push_back(t);
    s.La.push_back(e.La);
    s.dLa.push_back(e.dLa);
  }
  return s;
}

SymmetrySummary symmetry_grid(const Params& p, const SymmetryGrid& grid) {
  const SymmetryOptions& opt = grid.point;
  SymmetrySummary sum;
  const double inf = std::numeric_limits<double>::infinity();
  sum.La_min = sum.Lk_min = sum.La_jump_min = inf;
  sum.La_max = sum.Lk_max = sum.La_jump_max = -inf;
  for (int iy = 0; iy < grid.n_y; ++iy)
    for (int ix = 0; ix < grid.n_xdot; ++ix) {
      const double xd = grid.n_xdot > 1 ? grid.xdot_lo + (grid.xdot_hi - grid.xdot_lo) * ix / (grid.n_xdot - 1)
                                        : grid.xdot_lo;
      const double y = grid.n_y > 1 ? grid.y_lo + (grid.y_hi - grid.y_lo) * iy / (grid.n_y - 1) : grid.y_lo;
      SymmetryPoint pt = enforced_symmetry(p, xd, y, grid.alpha_td, opt);
      ++sum.total;
      if (pt.feasible) {
        ++sum.feasible_count;
        sum.contact_ok_count += pt.contact_ok;
        sum.travel_ok_count += pt.travel_ok;
        sum.spring_ok_count += pt.spring_ok;
        sum.La_min = std::min(sum.La_min, pt.La_min);
        sum.La_max = std::max(sum.La_max, pt.La_max);
        sum.Lk_min = std::min(sum.Lk_min, pt.Lk_min);
        sum.Lk_max = std::max(sum.Lk_max, pt.Lk_max);
        sum.La_jump_min = std::min(sum.La_jump_min, pt.La_jump);
        sum.La_jump_max = std::max(sum.La_jump_max, pt.La_jump);
      }
      sum.points.push_back(std::move(pt));
      report(grid.progress, "starts", sum.total, long(grid.n_y) * grid.n_xdot);
    }
  sum.any_feasible = sum.feasible_count > 0;
  return sum;
}

}  // namespace seahop

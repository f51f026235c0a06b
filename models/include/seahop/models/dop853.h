#pragma once
// Adaptive Dormand-Prince 8(5,3) ("DOP853", Hairer, Norsett & Wanner, "Solving ODEs I", Sec. II.10) with its
// 7th-order continuous extension. At the simulator's tolerances an 8th-order pair takes a few long steps
// where Dormand-Prince 5(4) takes many short ones: fewer evaluations and far less stage arithmetic per unit
// of accuracy. Fixed-size Eigen states, stages on the stack, no heap. Options, status and the step callback
// follow ode.h: after each accepted step `on_step(const Dop853Dense<N, Rhs>&)` returns true to stop there.
//
// The right-hand side is `Vec f(double t, const Vec& y)` or `Vec f(double t, const Vec& y, double& w)`. The
// second form also returns an integrand w(t, y) whose integral Q = int w dt is carried along with the same
// quadrature weights and continuous extension, but neither enters the stages nor steers the step: a work
// integral costs one scalar per stage instead of a state component in every stage combination.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <type_traits>

#include <Eigen/Core>

#include "seahop/models/ode.h"

namespace seahop {
namespace dop853_detail {

// Weights of the 8th-order solution on stages 0-11.
inline constexpr double kB[12] = {
    0.054293734116568765, 0.0, 0.0, 0.0, 0.0, 4.450312892752409, 1.8915178993145003, -5.801203960010585,
    0.3111643669578199, -0.1521609496625161, 0.20136540080403034, 0.04471061572777259};
// Rows 3-6 of the continuous extension on the 16 stages (rows 0-2 follow from y0, y1, f0 and f1).
inline constexpr double kD[4][16] = {
    {-8.428938276109013, 0.0, 0.0, 0.0, 0.0, 0.5667149535193777, -3.0689499459498917, 2.38466765651207,
    2.117034582445028, -0.871391583777973, 2.2404374302607883, 0.6315787787694688, -0.08899033645133331,
    18.148505520854727, -9.194632392478356, -4.436036387594894},
    {10.427508642579134, 0.0, 0.0, 0.0, 0.0, 242.28349177525817, 165.20045171727028, -374.5467547226902,
    -22.113666853125306, 7.733432668472264, -30.674084731089398, -9.332130526430229, 15.697238121770845,
    -31.139403219565178, -9.35292435884448, 35.81684148639408},
    {19.985053242002433, 0.0, 0.0, 0.0, 0.0, -387.0373087493518, -189.17813819516758, 527.8081592054236,
    -11.57390253995963, 6.8812326946963, -1.0006050966910838, 0.7777137798053443, -2.778205752353508,
    -60.19669523126412, 84.32040550667716, 11.99229113618279},
    {-25.69393346270375, 0.0, 0.0, 0.0, 0.0, -154.18974869023643, -231.5293791760455, 357.6391179106141,
    93.40532418362432, -37.45832313645163, 104.0996495089623, 29.8402934266605, -43.53345659001114,
    96.32455395918828, -39.17726167561544, -149.72683625798564}};

template <class T>
T weighted(const double* c, const std::array<T, 16>& k, int n) {
  T sum = c[0] * k[0];
  for (int j = 1; j < n; ++j)
    if (c[j] != 0) sum += c[j] * k[j];
  return sum;
}

// Calls either form of the right-hand side; w = 0 for the first.
template <class Vec, class F>
Vec call(F& f, double t, const Vec& y, double& w) {
  w = 0;
  if constexpr (std::is_invocable_v<F&, double, const Vec&, double&>)
    return f(t, y, w);
  else
    return f(t, y);
}

}  // namespace dop853_detail

// One accepted step [t0, t0 + h] and its continuous extension, for the state and the quadrature. The
// extension needs three more evaluations of f; they are made on first use, since most steps hold no event
// and never need them.
template <int N, class Rhs>
class Dop853Dense {
 public:
  using Vec = Eigen::Matrix<double, N, 1>;
  Dop853Dense(Rhs& f, double t0, double h, const Vec& y0, const Vec& y1, double q0, double q1,
              std::array<Vec, 16>& k, std::array<double, 16>& w, int& evals)
      : t0(t0), h(h), f_(f), y0_(y0), y1_(y1), q0_(q0), q1_(q1), k_(k), w_(w), evals_(evals) {}
  const double t0, h;
  double t1() const { return t0 + h; }
  const Vec& y0() const { return y0_; }
  const Vec& y1() const { return y1_; }
  double q0() const { return q0_; }  // quadrature from the start of the run to t0
  double q1() const { return q1_; }
  // State at time t in [t0, t0 + h].
  Vec operator()(double t) const {
    if (!ready_) build();
    return y0_ + horner(F_, (t - t0) / h);
  }
  double quadrature(double t) const {
    if (!ready_) build();
    return q0_ + horner(Q_, (t - t0) / h);
  }

 private:
  template <class T>
  static T horner(const std::array<T, 7>& F, double s) {
    const double s1 = 1.0 - s;
    return s * (F[0] + s1 * (F[1] + s * (F[2] + s1 * (F[3] + s * (F[4] + s1 * (F[5] + s * F[6]))))));
  }
  void build() const {
    using dop853_detail::call;
    auto& k = k_;
    auto& w = w_;
    const Vec& y0 = y0_;
    const double t0 = this->t0, h = this->h;
    auto rhs = [&](double t, const Vec& y, double& wq) { return call(f_, t, y, wq); };
    k[13] = rhs(t0 + 0.1 * h, (y0 + h * (0.056167502283047954 * k[0] + 0.25350021021662483 * k[6]
        - 0.2462390374708025 * k[7] - 0.12419142326381637 * k[8] + 0.15329179827876568 * k[9]
        + 0.00820105229563469 * k[10] + 0.007567897660545699 * k[11] - 0.008298 * k[12])).eval(), w[13]);
    k[14] = rhs(t0 + 0.2 * h, (y0 + h * (0.03183464816350214 * k[0] + 0.028300909672366776 * k[5]
        + 0.053541988307438566 * k[6] - 0.05492374857139099 * k[7] - 0.00010834732869724932 * k[10]
        + 0.0003825710908356584 * k[11] - 0.00034046500868740456 * k[12] + 0.1413124436746325 * k[13])).eval(),
                w[14]);
    k[15] = rhs(t0 + 0.7777777777777778 * h, (y0 + h * (-0.42889630158379194 * k[0] - 4.697621415361164 * k[5]
        + 7.683421196062599 * k[6] + 4.06898981839711 * k[7] + 0.3567271874552811 * k[8]
        - 0.0013990241651590145 * k[12] + 2.9475147891527724 * k[13] - 9.15095847217987 * k[14])).eval(), w[15]);
    evals_ += 3;
    F_[0] = y1_ - y0;
    F_[1] = h * k[0] - F_[0];
    F_[2] = 2.0 * F_[0] - h * (k[12] + k[0]);
    Q_[0] = q1_ - q0_;
    Q_[1] = h * w[0] - Q_[0];
    Q_[2] = 2.0 * Q_[0] - h * (w[12] + w[0]);
    for (int i = 0; i < 4; ++i) {
      F_[3 + i] = h * dop853_detail::weighted(dop853_detail::kD[i], k, 16);
      Q_[3 + i] = h * dop853_detail::weighted(dop853_detail::kD[i], w, 16);
    }
    ready_ = true;
  }
  Rhs& f_;
  const Vec &y0_, &y1_;
  const double q0_, q1_;
  std::array<Vec, 16>& k_;
  std::array<double, 16>& w_;
  int& evals_;
  mutable bool ready_ = false;
  mutable std::array<Vec, 7> F_;
  mutable std::array<double, 7> Q_;
};

// Integrates y' = f(t, y) from (t0, y0) to t_end (see ode.h for the options and the outcome), and the
// quadrature of f's integrand from 0 at t0 when f has the three-argument form.
template <int N, class F, class OnStep>
OdeRun dop853(F&& f, double t0, const Eigen::Matrix<double, N, 1>& y0, double t_end, const OdeOptions& opt,
              OnStep&& on_step) {
  using Vec = Eigen::Matrix<double, N, 1>;
  using Rhs = std::remove_reference_t<F>;
  const double span = t_end - t0;
  OdeRun run;
  run.h_next = opt.h_initial;
  if (!(span > 0)) return run;
  // Only the first `error_dims` components steer the step; a compile-time 4 covers the simulator's state.
  const int n_err = opt.error_dims > 0 && opt.error_dims < N ? opt.error_dims : N;
  std::array<Vec, 16> k;       // stages 0-11, the derivative at the step's end (12) and the extension's 13-15
  std::array<double, 16> w{};  // the quadrature's integrand at the same points
  auto rhs = [&](double t, const Vec& y, double& wq) { return dop853_detail::call(f, t, y, wq); };
  double q = 0;
  Vec y = y0;
  k[0] = rhs(t0, y, w[0]);
  int& evals = run.evaluations;
  evals = 1;
  if (!y.allFinite() || !k[0].allFinite() || !std::isfinite(w[0])) {
    run.status = OdeStatus::not_finite;
    return run;
  }
  const double h_max = opt.h_max > 0 ? opt.h_max : span;
  double h = opt.h_initial;
  if (!(h > 0)) {
    // Hairer's starting step: an explicit Euler step sized from |y| / |y'|, then h^8 |y''| ~ tolerance, with
    // y'' estimated from one more evaluation (ibid., Sec. II.4).
    const auto sc = (opt.atol + opt.rtol * y.cwiseAbs().array()).matrix();
    const double d0 = y.cwiseQuotient(sc).norm(), d1 = k[0].cwiseQuotient(sc).norm();
    const double h0 = std::min(d0 < 1e-5 || d1 < 1e-5 ? 1e-6 : 0.01 * d0 / d1, h_max);
    double w1;
    const Vec f1 = rhs(t0 + h0, (y + h0 * k[0]).eval(), w1);
    ++evals;
    const double d2 = (f1 - k[0]).cwiseQuotient(sc).norm() / h0;
    const double dm = std::max(d1, d2);
    const double h1 = dm <= 1e-15 ? std::max(1e-6, h0 * 1e-3) : std::pow(0.01 / dm, 0.125);
    h = std::min({100 * h0, h1, h_max});
  }
  Vec y_new, err5, err3;
  auto trial = [&](double t, double h) {
    k[1] = rhs(t + 0.05260015195876773 * h, (y + h * (0.05260015195876773 * k[0])).eval(), w[1]);
    k[2] = rhs(t + 0.0789002279381516 * h, ((y + h * (0.0197250569845379 * k[0])) + (0.0591751709536137 * h) *
        k[1]).eval(), w[2]);
    k[3] = rhs(t + 0.1183503419072274 * h, ((y + h * (0.02958758547680685 * k[0])) + (0.08876275643042054 * h)
        * k[2]).eval(), w[3]);
    k[4] = rhs(t + 0.2816496580927726 * h, ((y + h * (0.2413651341592667 * k[0] - 0.8845494793282861 * k[2])) +
        (0.924834003261792 * h) * k[3]).eval(), w[4]);
    k[5] = rhs(t + 0.3333333333333333 * h, ((y + h * (0.037037037037037035 * k[0] + 0.17082860872947386 *
        k[3])) + (0.12546768756682242 * h) * k[4]).eval(), w[5]);
    k[6] = rhs(t + 0.25 * h, ((y + h * (0.037109375 * k[0] + 0.17025221101954405 * k[3] + 0.06021653898045596 *
        k[4])) - (0.017578125 * h) * k[5]).eval(), w[6]);
    k[7] = rhs(t + 0.3076923076923077 * h, ((y + h * (0.03709200011850479 * k[0] + 0.17038392571223998 * k[3] +
        0.10726203044637328 * k[4] - 0.015319437748624402 * k[5])) + (0.008273789163814023 * h) * k[6]).eval(),
        w[7]);
    k[8] = rhs(t + 0.6512820512820513 * h, ((y + h * (0.6241109587160757 * k[0] - 3.3608926294469414 * k[3] -
        0.868219346841726 * k[4] + 27.59209969944671 * k[5] + 20.154067550477894 * k[6])) - (43.48988418106996
        * h) * k[7]).eval(), w[8]);
    k[9] = rhs(t + 0.6 * h, ((y + h * (0.47766253643826434 * k[0] - 2.4881146199716677 * k[3] -
        0.590290826836843 * k[4] + 21.230051448181193 * k[5] + 15.279233632882423 * k[6] - 33.28821096898486 *
        k[7])) - (0.020331201708508627 * h) * k[8]).eval(), w[9]);
    k[10] = rhs(t + 0.8571428571428571 * h, ((y + h * (-0.9371424300859873 * k[0] + 5.186372428844064 * k[3] +
        1.0914373489967295 * k[4] - 8.149787010746927 * k[5] - 18.52006565999696 * k[6] + 22.739487099350505 *
        k[7] + 2.4936055526796523 * k[8])) - (3.0467644718982196 * h) * k[9]).eval(), w[10]);
    k[11] = rhs(t + 1.0 * h, ((y + h * (2.273310147516538 * k[0] - 10.53449546673725 * k[3] -
        2.0008720582248625 * k[4] - 17.9589318631188 * k[5] + 27.94888452941996 * k[6] - 2.8589982771350235 *
        k[7] - 8.87285693353063 * k[8] + 12.360567175794303 * k[9])) + (0.6433927460157636 * h) *
        k[10]).eval(), w[11]);
    y_new = y + h * (0.054293734116568765 * k[0] + 4.450312892752409 * k[5] + 1.8915178993145003 * k[6]
        - 5.801203960010585 * k[7] + 0.3111643669578199 * k[8] - 0.1521609496625161 * k[9]
        + 0.20136540080403034 * k[10] + 0.04471061572777259 * k[11]);
    err5 = 0.01312004499419488 * k[0] - 1.2251564463762044 * k[5] - 0.4957589496572502 * k[6]
        + 1.6643771824549864 * k[7] - 0.35032884874997366 * k[8] + 0.3341791187130175 * k[9]
        + 0.08192320648511571 * k[10] - 0.022355307863886294 * k[11];
    err3 = -0.18980075407240762 * k[0] + 4.450312892752409 * k[5] + 1.8915178993145003 * k[6]
        - 5.801203960010585 * k[7] - 0.4226823213237919 * k[8] - 0.1521609496625161 * k[9]
        + 0.20136540080403034 * k[10] + 0.02265179219836082 * k[11];
    evals += 11;
    // Hairer's error measure: the 5th-order estimate, damped by the 3rd-order one where that is small,
    // err = h |e5|^2 / sqrt(n (|e5|^2 + 0.01 |e3|^2)) with components scaled by atol + rtol max(|y|, |y_new|).
    const Vec scale = (opt.atol + opt.rtol * y.cwiseAbs().cwiseMax(y_new.cwiseAbs()).array()).matrix();
    double s5 = 0, s3 = 0;
    for (int i = 0; i < n_err; ++i) {
      s5 += (err5[i] / scale[i]) * (err5[i] / scale[i]);
      s3 += (err3[i] / scale[i]) * (err3[i] / scale[i]);
    }
    const double den = s5 + 0.01 * s3;
    const double err = den > 0 ? std::fabs(h) * s5 / std::sqrt(den * n_err) : 0.0;
    return y_new.allFinite() ? err : std::numeric_limits<double>::quiet_NaN();
  };
  // 0.9 err^(-1/8), err^(1/8) by three square roots.
  auto factor = [](double err) { return 0.9 / std::max(std::sqrt(std::sqrt(std::sqrt(err))), 1e-30); };
  auto accept = [&](double t, double h) {
    k[12] = rhs(t + h, y_new, w[12]);
    ++evals;
    const double q_new = q + h * dop853_detail::weighted(dop853_detail::kB, w, 12);
    if (on_step(Dop853Dense<N, Rhs>(f, t, h, y, y_new, q, q_new, k, w, evals))) return OdeStatus::stopped;
    y = y_new;
    q = q_new;
    k[0] = k[12];  // first same as last
    w[0] = w[12];
    return k[0].allFinite() && std::isfinite(q) ? OdeStatus::reached_end : OdeStatus::not_finite;
  };
  detail::drive(t0, t_end, h, h_max, opt, {1.0 / 3, 6.0}, run, trial, factor, accept);
  return run;
}

}  // namespace seahop

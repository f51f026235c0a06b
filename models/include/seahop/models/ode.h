#pragma once
// Adaptive explicit Runge-Kutta integration with dense output: the options and outcome shared by the
// integrators, and Dormand-Prince 5(4) with the method's 4th-order dense output (Hairer, Norsett & Wanner,
// "Solving ODEs I", Sec. II.5-6). dop853.h holds the 8th-order pair the simulator uses. Fixed-size Eigen
// states, no heap. The caller sees every accepted step through its dense interpolant and decides whether an
// event lies inside it; see roots.h.
#include <algorithm>
#include <cmath>
#include <limits>

#include <Eigen/Core>

// A right-hand side is called a dozen times per step; inlining it lets the compiler overlap its square root
// and division with the stage arithmetic of the next stage.
#if defined(__GNUC__)
#define SEAHOP_ALWAYS_INLINE __attribute__((always_inline))
#else
#define SEAHOP_ALWAYS_INLINE
#endif

namespace seahop {

struct OdeOptions {
  double rtol = 1e-10;
  double atol = 1e-12;
  double h_initial = 0;  // 0: chosen from the tolerance
  double h_max = 0;      // 0: unbounded
  // Only the first `error_dims` components control the step (-1: all). Quadratures appended to a state
  // (e.g. work integrals that start at 0) would otherwise force tiny steps through the absolute tolerance.
  int error_dims = -1;
  // Most step attempts (accepted or rejected) before giving up: the trip count of every loop is bounded,
  // whatever the data (a huge stiffness or a tiny mass would otherwise ask for steps without end).
  int max_steps = 100000;
};

enum class OdeStatus {
  reached_end,     // integrated up to t_end
  stopped,         // on_step asked to stop
  step_budget,     // max_steps attempts spent
  not_finite,      // the state or its derivative is not finite (no step size can fix that)
  step_underflow,  // the step size fell below the resolution of t
};

struct OdeRun {
  int evaluations = 0;
  int steps = 0;      // step attempts, accepted and rejected
  double h_next = 0;  // the step it would take next: continue across a breakpoint without a restart
  OdeStatus status = OdeStatus::reached_end;
  bool failed() const { return status != OdeStatus::reached_end && status != OdeStatus::stopped; }
};

namespace detail {
// The start of every step attempt: land exactly on t_end, and where two steps of at most h are left, take two
// equal ones (a full step would leave a sliver before t_end: a whole step's work for a tiny advance, and the
// next run would start from that tiny step); end the run (false, status set) once the budget is spent or h
// no longer moves t (below a few ulps of t).
inline bool begin_step(double t, double t_end, const OdeOptions& opt, double& h, bool& last, OdeRun& run) {
  const double rest = t_end - t;
  if (rest <= 1.01 * h) {
    h = rest;
    last = true;
  } else if (rest <= 2.02 * h) {
    h = 0.5 * rest;
  }
  const bool too_small = !last && !(h > 8 * 2.2e-16 * std::max(1.0, std::fabs(t)));
  if (run.steps >= opt.max_steps || too_small) {
    run.status = run.steps >= opt.max_steps ? OdeStatus::step_budget : OdeStatus::step_underflow;
    return false;
  }
  ++run.steps;
  return true;
}

// Limits of the step-size factor after an accepted step; a rejected one shrinks by [0.2, 1].
struct StepGrowth {
  double min, max;
};

// The accept/reject loop both integrators share. `trial(t, h)` makes a trial step from the current state and
// returns its error norm (<= 1: acceptable; not finite: the trial overflowed, retried with a 5x shorter step);
// `factor(err)` is the method's raw step-size factor, 0.9 err^(-1/(order+1)); `accept(t, h)` commits
// the trial, shows it to the caller and returns reached_end to go on, or stopped / not_finite to end the
// run there. h_next is always the step the controller would take next, also after a stop; a step shortened to
// land on t_end does not shrink it.
template <class Trial, class Factor, class Accept>
void drive(double t, double t_end, double h, double h_max, const OdeOptions& opt, StepGrowth growth, OdeRun& run,
           Trial&& trial, Factor&& factor, Accept&& accept) {
  while (t < t_end) {
    bool last = false;
    double h_try = h;
    if (!begin_step(t, t_end, opt, h_try, last, run)) break;
    const double err = trial(t, h_try);
    if (!std::isfinite(err)) {
      h = 0.2 * h_try;
      continue;
    }
    const double fac = factor(err);
    if (!(err <= 1.0)) {
      h = h_try * std::clamp(fac, 0.2, 1.0);
      continue;
    }
    const double grown = std::min(h_try * std::clamp(fac, growth.min, growth.max), h_max);
    h = grown >= h_try ? std::max(grown, h) : grown;
    const OdeStatus s = accept(t, h_try);
    if (s != OdeStatus::reached_end) {
      run.status = s;
      break;
    }
    t = last ? t_end : t + h_try;
  }
  run.h_next = h;
}
}  // namespace detail

// One accepted step [t0, t0 + h] and its continuous extension.
template <int N>
class DenseStep {
 public:
  using Vec = Eigen::Matrix<double, N, 1>;
  DenseStep(double t0, double h, const Vec& y0, const Vec& y1, const Vec& k1, const Vec& k3, const Vec& k4,
            const Vec& k5, const Vec& k6, const Vec& k7)
      : t0(t0), h(h), y0_(y0), y1_(y1), k1_(k1), k3_(k3), k4_(k4), k5_(k5), k6_(k6), k7_(k7) {}
  const double t0, h;
  double t1() const { return t0 + h; }
  const Vec& y0() const { return y0_; }
  const Vec& y1() const { return y1_; }
  // State at time t in [t0, t0 + h]. The coefficients are built on first use: most steps hold no event
  // and never need them.
  Vec operator()(double t) const {
    if (!ready_) build();
    const double s = (t - t0) / h, s1 = 1.0 - s;
    return r1_ + s * (r2_ + s1 * (r3_ + s * (r4_ + s1 * r5_)));
  }

 private:
  void build() const {
    constexpr double d1 = -12715105075.0 / 11282082432.0, d3 = 87487479700.0 / 32700410799.0,
                     d4 = -10690763975.0 / 1880347072.0, d5 = 701980252875.0 / 199316789632.0,
                     d6 = -1453857185.0 / 822651844.0, d7 = 69997945.0 / 29380423.0;
    r1_ = y0_;
    r2_ = y1_ - y0_;
    r3_ = h * k1_ - r2_;
    r4_ = r2_ - h * k7_ - r3_;
    r5_ = h * (d1 * k1_ + d3 * k3_ + d4 * k4_ + d5 * k5_ + d6 * k6_ + d7 * k7_);
    ready_ = true;
  }
  const Vec &y0_, &y1_, &k1_, &k3_, &k4_, &k5_, &k6_, &k7_;
  mutable bool ready_ = false;
  mutable Vec r1_, r2_, r3_, r4_, r5_;
};

// Integrates y' = f(t, y) from (t0, y0) to t_end. After each accepted step calls
// `on_step(const DenseStep<N>&)`, which returns true to stop there.
template <int N, class F, class OnStep>
OdeRun dopri5(F&& f, double t0, const Eigen::Matrix<double, N, 1>& y0, double t_end, const OdeOptions& opt,
              OnStep&& on_step) {
  using Vec = Eigen::Matrix<double, N, 1>;
  constexpr double c2 = 1.0 / 5, c3 = 3.0 / 10, c4 = 4.0 / 5, c5 = 8.0 / 9;
  constexpr double a21 = 1.0 / 5;
  constexpr double a31 = 3.0 / 40, a32 = 9.0 / 40;
  constexpr double a41 = 44.0 / 45, a42 = -56.0 / 15, a43 = 32.0 / 9;
  constexpr double a51 = 19372.0 / 6561, a52 = -25360.0 / 2187, a53 = 64448.0 / 6561, a54 = -212.0 / 729;
  constexpr double a61 = 9017.0 / 3168, a62 = -355.0 / 33, a63 = 46732.0 / 5247, a64 = 49.0 / 176,
                   a65 = -5103.0 / 18656;
  constexpr double a71 = 35.0 / 384, a73 = 500.0 / 1113, a74 = 125.0 / 192, a75 = -2187.0 / 6784,
                   a76 = 11.0 / 84;
  constexpr double e1 = 71.0 / 57600, e3 = -71.0 / 16695, e4 = 71.0 / 1920, e5 = -17253.0 / 339200,
                   e6 = 22.0 / 525, e7 = -1.0 / 40;

  const double span = t_end - t0;
  OdeRun run;
  run.h_next = opt.h_initial;
  if (!(span > 0)) return run;
  const int n_err = opt.error_dims > 0 && opt.error_dims < N ? opt.error_dims : N;
  Vec y = y0;
  Vec k1 = f(t0, y);
  int& evals = run.evaluations;
  evals = 1;
  if (!y.allFinite() || !k1.allFinite()) {
    run.status = OdeStatus::not_finite;
    return run;
  }
  const double h = opt.h_initial > 0 ? opt.h_initial : 0.01 * std::pow(opt.rtol, 0.2);
  const double h_max = opt.h_max > 0 ? opt.h_max : span;
  Vec k2, k3, k4, k5, k6, k7, y_new;
  auto trial = [&](double t, double h) {
    k2 = f(t + c2 * h, y + h * (a21 * k1));
    k3 = f(t + c3 * h, y + h * (a31 * k1 + a32 * k2));
    k4 = f(t + c4 * h, y + h * (a41 * k1 + a42 * k2 + a43 * k3));
    k5 = f(t + c5 * h, y + h * (a51 * k1 + a52 * k2 + a53 * k3 + a54 * k4));
    k6 = f(t + h, y + h * (a61 * k1 + a62 * k2 + a63 * k3 + a64 * k4 + a65 * k5));
    y_new = y + h * (a71 * k1 + a73 * k3 + a74 * k4 + a75 * k5 + a76 * k6);
    k7 = f(t + h, y_new);
    evals += 6;
    const Vec err = h * (e1 * k1 + e3 * k3 + e4 * k4 + e5 * k5 + e6 * k6 + e7 * k7);
    // Error scale per component: atol + rtol * (|y| + h |y'|). The derivative term keeps the relative
    // control meaningful where a component crosses zero (L' at mid-stance).
    const Vec scale =
        (opt.atol + opt.rtol * (y.cwiseAbs().cwiseMax(y_new.cwiseAbs()) + h * k1.cwiseAbs()).array()).matrix();
    const double e2 = err.cwiseQuotient(scale).head(n_err).squaredNorm() / n_err;
    return y_new.allFinite() ? e2 : std::numeric_limits<double>::quiet_NaN();
  };
  // 0.9 e^(-1/5), with e^(-1/5) = (e^2)^(-1/10). A heuristic factor needs no double precision:
  // single-precision pow is several times cheaper and still deterministic.
  auto factor = [](double e2) {
    return 0.9 * static_cast<double>(std::pow(static_cast<float>(std::max(e2, 1e-30)), -0.1f));
  };
  auto accept = [&](double t, double h) {
    if (on_step(DenseStep<N>(t, h, y, y_new, k1, k3, k4, k5, k6, k7))) return OdeStatus::stopped;
    y = y_new;
    k1 = k7;  // first same as last
    return OdeStatus::reached_end;
  };
  detail::drive(t0, t_end, h, h_max, opt, {0.2, 5.0}, run, trial, factor, accept);
  return run;
}

}  // namespace seahop

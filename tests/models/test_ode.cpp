// The integrators and their dense output against exact solutions (harmonic oscillator), and their bounded work.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <vector>

#include "seahop/models/dop853.h"
#include "seahop/models/ode.h"
#include "seahop/models/roots.h"

using namespace seahop;
using V2 = Eigen::Matrix<double, 2, 1>;

namespace {
// Every test goes through these three instantiations of the integrators, with type-erased right-hand sides and
// observers: a lambda per call instantiates the whole step driver (12 stages of Eigen expressions) again, which
// made this file the slowest of the build, by far under the sanitizers.
using Rhs = std::function<V2(double, const V2&)>;
using RhsQ = std::function<V2(double, const V2&, double&)>;  // with the quadrature's integrand
using Step5 = DenseStep<2>;
using Step853 = Dop853Dense<2, const Rhs>;
using Step853Q = Dop853Dense<2, const RhsQ>;

OdeRun run5(const Rhs& f, V2 y0, double t_end, const OdeOptions& opt, const std::function<bool(const Step5&)>& on_step) {
  return dopri5<2>(f, 0.0, y0, t_end, opt, on_step);
}
OdeRun run853(const Rhs& f, V2 y0, double t_end, const OdeOptions& opt,
              const std::function<bool(const Step853&)>& on_step) {
  return dop853<2>(f, 0.0, y0, t_end, opt, on_step);
}
OdeRun run853q(const RhsQ& f, V2 y0, double t_end, const OdeOptions& opt,
               const std::function<bool(const Step853Q&)>& on_step) {
  return dop853<2>(f, 0.0, y0, t_end, opt, on_step);
}
}  // namespace

TEST(Dopri5, HarmonicOscillatorEndpointAndDenseOutput) {
  const double w = 16.0;
  auto f = [&](double, const V2& y) { return V2(y[1], -w * w * y[0]); };
  OdeOptions opt;
  double max_err = 0, max_dense = 0;
  V2 y_end;
  run5(f, V2(1, 0), 1.0, opt, [&](const Step5& d) {
    const V2& y = d.y1();
    y_end = y;
    max_err = std::max(max_err, std::fabs(y[0] - std::cos(w * d.t1())));
    for (int k = 1; k < 10; ++k) {
      const double t = d.t0 + d.h * k / 10.0;
      max_dense = std::max(max_dense, std::fabs(d(t)[0] - std::cos(w * t)));
    }
    return false;
  });
  EXPECT_LT(max_err, 1e-8);
  // The 4th-order continuous extension is about as accurate as the steps themselves.
  EXPECT_LT(max_dense, 1e-8);
  EXPECT_NEAR(y_end[0], std::cos(w), 1e-8);
}

TEST(Dopri5, GlobalErrorFollowsTheTolerance) {
  auto f = [](double, const V2& y) { return V2(y[1], -y[0]); };
  double prev = 1;
  for (double tol : {1e-6, 1e-8, 1e-10}) {
    OdeOptions opt;
    opt.rtol = tol;
    opt.atol = tol * 1e-2;
    V2 y_end;
    run5(f, V2(1, 0), 10.0, opt, [&](const Step5& d) {
      const V2& y = d.y1();
      y_end = y;
      return false;
    });
    const double err = std::fabs(y_end[0] - std::cos(10.0));
    EXPECT_LT(err, 1e3 * tol);
    EXPECT_LT(err, prev);
    prev = err;
  }
}

TEST(Brent, FindsRootsToTolerance) {
  const double r = brent_root([](double x) { return std::cos(x) - x; }, 0.0, 1.0, 1.0, std::cos(1.0) - 1.0, 1e-14);
  EXPECT_NEAR(r, 0.7390851332151607, 1e-13);
}

// DOP853: the harmonic oscillator's exact solution, for the steps, the 7th-order continuous extension and the
// quadrature carried along (int_0^t cos(w s) ds = sin(w t) / w).
TEST(Dop853, HarmonicOscillatorStepsDenseOutputAndQuadrature) {
  const double w = 16.0;
  auto f = [&](double, const V2& y, double& q) {
    q = y[0];
    return V2(y[1], -w * w * y[0]);
  };
  OdeOptions opt;
  double max_err = 0, max_dense = 0, max_quad = 0;
  V2 y_end;
  const OdeRun run = run853q(f, V2(1, 0), 1.0, opt, [&](const Step853Q& d) {
    y_end = d.y1();
    max_err = std::max(max_err, std::fabs(d.y1()[0] - std::cos(w * d.t1())));
    max_quad = std::max(max_quad, std::fabs(d.q1() - std::sin(w * d.t1()) / w));
    for (int k = 1; k < 10; ++k) {
      const double t = d.t0 + d.h * k / 10.0;
      max_dense = std::max(max_dense, std::fabs(d(t)[0] - std::cos(w * t)));
      max_quad = std::max(max_quad, std::fabs(d.quadrature(t) - std::sin(w * t) / w));
    }
    return false;
  });
  EXPECT_EQ(run.status, OdeStatus::reached_end);
  EXPECT_LT(max_err, 1e-9);
  EXPECT_LT(max_dense, 1e-9);
  EXPECT_LT(max_quad, 1e-10);
  EXPECT_NEAR(y_end[0], std::cos(w), 1e-9);
  // An 8th-order pair: far fewer steps than Dormand-Prince 5(4) at the same tolerance.
  const OdeRun r5 = run5([&](double, const V2& y) { return V2(y[1], -w * w * y[0]); }, V2(1, 0), 1.0,
                     opt, [](const Step5&) { return false; });
  EXPECT_LT(run.steps * 3, r5.steps);
}

TEST(Dop853, GlobalErrorFollowsTheToleranceAtEighthOrder) {
  auto f = [](double, const V2& y) { return V2(y[1], -y[0]); };
  double prev = 1;
  int prev_steps = 0;
  for (double tol : {1e-6, 1e-8, 1e-10, 1e-12}) {
    OdeOptions opt;
    opt.rtol = tol;
    opt.atol = tol * 1e-2;
    V2 y_end;
    const OdeRun run = run853(f, V2(1, 0), 10.0, opt, [&](const Step853& d) {
      y_end = d.y1();
      return false;
    });
    const double err = std::fabs(y_end[0] - std::cos(10.0));
    EXPECT_LT(err, 1e2 * tol) << tol;
    EXPECT_LT(err, prev) << tol;
    // Steps grow like tol^(-1/8): a hundredfold tighter tolerance costs well under twice the steps.
    if (prev_steps > 0) {
      EXPECT_LT(run.steps, 2 * prev_steps) << tol;
    }
    prev = err;
    prev_steps = run.steps;
  }
}

// Bounded work whatever the data: a step budget, non-finite states and vanishing steps end the run with a
// status instead of a loop without end.
TEST(Dop853, StepBudgetEndsTheRun) {
  auto f = [](double, const V2& y) { return V2(y[1], -1e6 * y[0]); };  // 160 periods in 1 s
  OdeOptions opt;
  opt.max_steps = 50;
  const OdeRun run = run853(f, V2(1, 0), 1.0, opt, [](const Step853&) { return false; });
  EXPECT_EQ(run.status, OdeStatus::step_budget);
  EXPECT_TRUE(run.failed());
  EXPECT_EQ(run.steps, 50);
  EXPECT_LE(run.evaluations, 2 + 50 * 12);
}

TEST(Dop853, NonFiniteStateIsAStatus) {
  OdeOptions opt;
  auto nan_rhs = [](double, const V2&) { return V2(NAN, 0); };
  const OdeRun a = run853(nan_rhs, V2(1, 0), 1.0, opt, [](const Step853&) { return false; });
  EXPECT_EQ(a.status, OdeStatus::not_finite);
  EXPECT_EQ(a.steps, 0);
  // A finite start that overflows: every trial step is rejected, the step shrinks, the run ends.
  auto blow_up = [](double, const V2& y) { return V2(1e300 * y[0] * y[0], 0); };
  const OdeRun b = run853(blow_up, V2(1e10, 0), 1.0, opt, [](const Step853&) { return false; });
  EXPECT_TRUE(b.failed());
  EXPECT_LE(b.steps, opt.max_steps);
}

TEST(Dopri5, StepBudgetAndNonFiniteEndTheRun) {
  OdeOptions opt;
  opt.max_steps = 30;
  auto stiff = [](double, const V2& y) { return V2(y[1], -1e6 * y[0]); };
  const OdeRun run = run5(stiff, V2(1, 0), 1.0, opt, [](const Step5&) { return false; });
  EXPECT_EQ(run.status, OdeStatus::step_budget);
  EXPECT_EQ(run.steps, 30);
  auto nan_rhs = [](double, const V2&) { return V2(NAN, 0); };
  EXPECT_EQ(run5(nan_rhs, V2(1, 0), 1.0, opt, [](const Step5&) { return false; }).status,
            OdeStatus::not_finite);
}

// The step control both integrators share. The steps that land on t_end are never slivers: where two steps of at
// most h are left, two equal ones are taken. For every t_end on a fine grid, the last step is at least a third
// of the step before it (a full step then the remainder would leave last steps down to nothing), and the
// step carried to a following run (h_next) is not shrunk by the landing.
template <class Integrate>
void expect_no_sliver_steps(Integrate&& integrate) {
  for (int j = 0; j <= 40; ++j) {
    const double t_end = 1.0 + 0.01 * j;
    std::vector<double> h;
    const OdeRun run = integrate(t_end, [&](double step) { h.push_back(step); });
    ASSERT_EQ(run.status, OdeStatus::reached_end);
    ASSERT_GE(h.size(), 3u) << t_end;
    const double h_max = *std::max_element(h.begin(), h.end());
    EXPECT_GE(h.back(), h[h.size() - 2] / 3) << t_end;
    EXPECT_GE(run.h_next, 0.5 * h_max) << t_end;
  }
}

// The oscillator of the step-control tests, at a tolerance that takes a few dozen steps per period.
const auto oscillator = [](double, const V2& y) { return V2(y[1], -256.0 * y[0]); };
OdeOptions step_control_options() {
  OdeOptions opt;
  opt.rtol = 1e-8;
  opt.atol = 1e-10;
  return opt;
}

TEST(StepControl, LandingOnTheEndTakesNoSliverStep) {
  const auto f = oscillator;
  const OdeOptions opt = step_control_options();
  expect_no_sliver_steps([&](double t_end, auto&& take) {
    return run853(f, V2(1, 0), t_end, opt, [&](const Step853& d) { return take(d.h), false; });
  });
  expect_no_sliver_steps([&](double t_end, auto&& take) {
    return run5(f, V2(1, 0), t_end, opt, [&](const Step5& d) { return take(d.h), false; });
  });
}

// After a stop both integrators report the step the controller would take next: the step the same run takes
// after that point when it is not stopped.
TEST(StepControl, StepAfterAStopIsTheNextStepOfTheRun) {
  const auto f = oscillator;
  const OdeOptions opt = step_control_options();
  for (int stop_at : {1, 3}) {
    std::vector<double> h853, h5;
    run853(f, V2(1, 0), 10.0, opt, [&](const Step853& d) { return h853.push_back(d.h), false; });
    run5(f, V2(1, 0), 10.0, opt, [&](const Step5& d) { return h5.push_back(d.h), false; });
    int n = 0;
    const OdeRun a = run853(f, V2(1, 0), 10.0, opt, [&](const Step853&) { return ++n == stop_at; });
    n = 0;
    const OdeRun b = run5(f, V2(1, 0), 10.0, opt, [&](const Step5&) { return ++n == stop_at; });
    EXPECT_EQ(a.status, OdeStatus::stopped);
    EXPECT_EQ(b.status, OdeStatus::stopped);
    EXPECT_EQ(a.h_next, h853[stop_at]);
    EXPECT_EQ(b.h_next, h5[stop_at]);
  }
}

// The integrators and their dense output against exact solutions (harmonic oscillator), and their bounded work.
#include <gtest/gtest.h>

#include <cmath>

#include "seahop/models/dop853.h"
#include "seahop/models/ode.h"
#include "seahop/models/roots.h"

using namespace seahop;
using V2 = Eigen::Matrix<double, 2, 1>;

TEST(Dopri5, HarmonicOscillatorEndpointAndDenseOutput) {
  const double w = 16.0;
  auto f = [&](double, const V2& y) { return V2(y[1], -w * w * y[0]); };
  OdeOptions opt;
  double max_err = 0, max_dense = 0;
  V2 y_end;
  dopri5<2>(f, 0.0, V2(1, 0), 1.0, opt, [&](const DenseStep<2>& d) {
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
    dopri5<2>(f, 0.0, V2(1, 0), 10.0, opt, [&](const DenseStep<2>& d) {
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
  const OdeRun run = dop853<2>(f, 0.0, V2(1, 0), 1.0, opt, [&](const auto& d) {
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
  const OdeRun run5 = dopri5<2>([&](double, const V2& y) { return V2(y[1], -w * w * y[0]); }, 0.0, V2(1, 0), 1.0,
                                opt, [](const DenseStep<2>&) { return false; });
  EXPECT_LT(run.steps * 3, run5.steps);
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
    const OdeRun run = dop853<2>(f, 0.0, V2(1, 0), 10.0, opt, [&](const auto& d) {
      y_end = d.y1();
      return false;
    });
    const double err = std::fabs(y_end[0] - std::cos(10.0));
    EXPECT_LT(err, 1e2 * tol) << tol;
    EXPECT_LT(err, prev) << tol;
    // Steps grow like tol^(-1/8): a hundredfold tighter tolerance costs well under twice the steps.
    if (prev_steps > 0) EXPECT_LT(run.steps, 2 * prev_steps) << tol;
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
  const OdeRun run = dop853<2>(f, 0.0, V2(1, 0), 1.0, opt, [](const auto&) { return false; });
  EXPECT_EQ(run.status, OdeStatus::step_budget);
  EXPECT_TRUE(run.failed());
  EXPECT_EQ(run.steps, 50);
  EXPECT_LE(run.evaluations, 2 + 50 * 12);
}

TEST(Dop853, NonFiniteStateIsAStatus) {
  OdeOptions opt;
  auto nan_rhs = [](double, const V2&) { return V2(NAN, 0); };
  const OdeRun a = dop853<2>(nan_rhs, 0.0, V2(1, 0), 1.0, opt, [](const auto&) { return false; });
  EXPECT_EQ(a.status, OdeStatus::not_finite);
  EXPECT_EQ(a.steps, 0);
  // A finite start that overflows: every trial step is rejected, the step shrinks, the run ends.
  auto blow_up = [](double, const V2& y) { return V2(1e300 * y[0] * y[0], 0); };
  const OdeRun b = dop853<2>(blow_up, 0.0, V2(1e10, 0), 1.0, opt, [](const auto&) { return false; });
  EXPECT_TRUE(b.failed());
  EXPECT_LE(b.steps, opt.max_steps);
}

TEST(Dopri5, StepBudgetAndNonFiniteEndTheRun) {
  OdeOptions opt;
  opt.max_steps = 30;
  auto stiff = [](double, const V2& y) { return V2(y[1], -1e6 * y[0]); };
  const OdeRun run = dopri5<2>(stiff, 0.0, V2(1, 0), 1.0, opt, [](const DenseStep<2>&) { return false; });
  EXPECT_EQ(run.status, OdeStatus::step_budget);
  EXPECT_EQ(run.steps, 30);
  auto nan_rhs = [](double, const V2&) { return V2(NAN, 0); };
  EXPECT_EQ(dopri5<2>(nan_rhs, 0.0, V2(1, 0), 1.0, opt, [](const DenseStep<2>&) { return false; }).status,
            OdeStatus::not_finite);
}

// The integrator and its dense output against the harmonic oscillator's exact solution.
#include <gtest/gtest.h>

#include <cmath>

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

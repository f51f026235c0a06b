// The transcription and the Ipopt adapter on problems with analytic answers.
#include <cmath>

#include <gtest/gtest.h>

#include "seahop/ocp/collocation.h"
#include "seahop/ocp/ipopt_solver.h"

namespace seahop::ocp {
namespace {

// x'' = u, |u| <= 1.
struct DoubleIntegrator {
  static constexpr int kStates = 2, kControls = 1, kPath = 0;
  template <class T>
  void rhs(const T* z, const T* u, T* zd) const {
    zd[0] = z[1];
    zd[1] = u[0];
  }
  template <class T>
  void path(const T*, const T*, T*) const {}
};

// x'' = -x (no control): x(t) = cos t from (1, 0).
struct Oscillator {
  static constexpr int kStates = 2, kControls = 1, kPath = 0;
  template <class T>
  void rhs(const T* z, const T*, T* zd) const {
    zd[0] = z[1];
    zd[1] = -z[0];
  }
  template <class T>
  void path(const T*, const T*, T*) const {}
};

// Objective T: the duration itself.
struct Duration {
  template <class T>
  void operator()(const T* in, T* out) const {
    out[0] = in[0];
  }
};

double min_time_transfer(Scheme scheme, int N, Summary* sum) {
  Nlp nlp;
  TranscriptionOptions o;
  o.scheme = scheme;
  o.intervals = N;
  o.duration_lo = 0.1;
  o.duration_hi = 10;
  o.duration_init = 3;
  o.control_lo = {-1};
  o.control_hi = {1};
  const Mesh m = transcribe(nlp, DoubleIntegrator{}, o);
  // Rest at 0 to rest at 1; a straight-line initial guess.
  for (int k = 0; k <= N; ++k) nlp.set_initial(m.state(k, 0), double(k) / N);
  nlp.set_bounds(m.state(0, 0), 0, 0);
  nlp.set_bounds(m.state(0, 1), 0, 0);
  nlp.set_bounds(m.state(N, 0), 1, 1);
  nlp.set_bounds(m.state(N, 1), 0, 0);
  nlp.add_cost({"T", make_autodiff_block<1, 1>(Duration{}), {m.duration}, 1.0});
  std::vector<double> x;
  *sum = solve(nlp, SolverOptions{}, &x);
  return x.empty() ? NAN : x[m.duration];
}

TEST(Collocation, DoubleIntegratorMinimumTimeMatchesBangBang) {
  // Analytic optimum for rest-to-rest over distance d with |u| <= a: T* = 2 sqrt(d / a) = 2.
  // The switch falls on the middle knot for even N, where the first-order hold may jump, so both schemes
  // represent the bang-bang control exactly.
  for (Scheme s : {Scheme::hermite_simpson, Scheme::trapezoid}) {
    Summary sum;
    const double T = min_time_transfer(s, 10, &sum);
    ASSERT_TRUE(sum.success()) << to_string(s) << ": " << sum.ipopt_status;
    EXPECT_NEAR(T, 2.0, 1e-6) << to_string(s);
    EXPECT_LT(sum.constraint_violation, 1e-8);
    EXPECT_NEAR(sum.objective, T, 1e-12);
    EXPECT_GT(sum.iterations, 0);
  }
}

TEST(Collocation, LbfgsReachesTheSameOptimum) {
  Nlp nlp;
  Summary sum;
  SolverOptions opt;
  opt.hessian = HessianMode::lbfgs;
  TranscriptionOptions o;
  o.intervals = 10;
  o.duration_lo = 0.1;
  o.duration_hi = 10;
  o.duration_init = 3;
  o.control_lo = {-1};
  o.control_hi = {1};
  const Mesh m = transcribe(nlp, DoubleIntegrator{}, o);
  for (int k = 0; k <= 10; ++k) nlp.set_initial(m.state(k, 0), k / 10.0);
  nlp.set_bounds(m.state(0, 0), 0, 0);
  nlp.set_bounds(m.state(0, 1), 0, 0);
  nlp.set_bounds(m.state(10, 0), 1, 1);
  nlp.set_bounds(m.state(10, 1), 0, 0);
  nlp.add_cost({"T", make_autodiff_block<1, 1>(Duration{}), {m.duration}, 1.0});
  std::vector<double> x;
  sum = solve(nlp, opt, &x);
  ASSERT_TRUE(sum.success()) << sum.ipopt_status;
  EXPECT_NEAR(x[m.duration], 2.0, 1e-6);
}

TEST(Collocation, InfeasibleProblemIsAStatusNotACrash) {
  // Rest to 1 within T <= 1 is impossible with |u| <= 1 (needs T >= 2).
  Nlp nlp;
  TranscriptionOptions o;
  o.intervals = 6;
  o.duration_lo = 0.5;
  o.duration_hi = 1.0;
  o.control_lo = {-1};
  o.control_hi = {1};
  const Mesh m = transcribe(nlp, DoubleIntegrator{}, o);
  nlp.set_bounds(m.state(0, 0), 0, 0);
  nlp.set_bounds(m.state(0, 1), 0, 0);
  nlp.set_bounds(m.state(6, 0), 1, 1);
  nlp.set_bounds(m.state(6, 1), 0, 0);
  nlp.add_cost({"T", make_autodiff_block<1, 1>(Duration{}), {m.duration}, 1.0});
  std::vector<double> x;
  const Summary sum = solve(nlp, SolverOptions{}, &x);
  EXPECT_FALSE(sum.success());
  EXPECT_GT(sum.constraint_violation, 1e-3);
}

// Error in x(T) of the oscillator solved by collocation at fixed T = 2, against cos(2).
double oscillator_error(Scheme scheme, int N) {
  Nlp nlp;
  TranscriptionOptions o;
  o.scheme = scheme;
  o.intervals = N;
  o.duration_lo = o.duration_hi = o.duration_init = 2.0;
  const Mesh m = transcribe(nlp, Oscillator{}, o);
  for (int k = 0; k < N; ++k) {  // the control does not enter: fix it
    nlp.set_bounds(m.control(k, 0, 0), 0, 0);
    nlp.set_bounds(m.control(k, 1, 0), 0, 0);
  }
  nlp.set_bounds(m.state(0, 0), 1, 1);
  nlp.set_bounds(m.state(0, 1), 0, 0);
  std::vector<double> x;
  const Summary sum = solve(nlp, SolverOptions{}, &x);
  EXPECT_TRUE(sum.success()) << sum.ipopt_status;
  return std::abs(x[m.state(N, 0)] - std::cos(2.0)) + std::abs(x[m.state(N, 1)] + std::sin(2.0));
}

TEST(Collocation, ErrorShrinksAtTheSchemesOrder) {
  for (Scheme s : {Scheme::hermite_simpson, Scheme::trapezoid}) {
    const double order_expected = s == Scheme::hermite_simpson ? 4.0 : 2.0;
    double prev = oscillator_error(s, 4);
    for (int N : {8, 16}) {
      const double e = oscillator_error(s, N);
      const double order = std::log2(prev / e);
      EXPECT_NEAR(order, order_expected, 0.25) << to_string(s) << " N=" << N << " e=" << e;
      prev = e;
    }
  }
}

}  // namespace
}  // namespace seahop::ocp

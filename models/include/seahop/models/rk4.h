#pragma once
// A classical fixed-step Runge-Kutta 4 step, templated on the state and the scalar so the same code runs on
// doubles (simulation) and on dual numbers (derivatives). Fixed steps keep a derivative of the result smooth
// in the parameters; callers that have breakpoints (jumps in the right-hand side) must stop at them.
namespace seahop {

// One step of x' = f(t, x) from (t, x) over h. `State` needs +, and scalar * (Eigen vectors do).
template <class State, class Scalar, class F>
State rk4_step(const F& f, const Scalar& t, const State& x, const Scalar& h) {
  const Scalar half = h * 0.5;
  const State k1 = f(t, x);
  const State k2 = f(t + half, State(x + half * k1));
  const State k3 = f(t + half, State(x + half * k2));
  const State k4 = f(t + h, State(x + h * k3));
  return State(x + (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4));
}

// `n` equal steps from t0 to t1.
template <class State, class Scalar, class F>
State rk4_integrate(const F& f, const Scalar& t0, const Scalar& t1, State x, int n) {
  const Scalar h = (t1 - t0) / double(n);
  for (int i = 0; i < n; ++i) x = rk4_step(f, t0 + double(i) * h, x, h);
  return x;
}

}  // namespace seahop

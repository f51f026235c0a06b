// One apex-to-apex map (accelerated step, default tolerance): seahop's event-located DOPRI5 against the same
// map built from Boost.Odeint's controlled dopri5 with dense output and event bisection at the same accuracy.
// Goal: <= 20 us per map on one core and no slower than the Odeint baseline.
#include <array>
#include <cmath>
#include <cstdio>

#include <boost/numeric/odeint.hpp>

#include "ratio_reporter.h"
#include "seahop/models/simulator.h"

namespace {

namespace odeint = boost::numeric::odeint;
using State = std::array<double, 5>;  // [L, L', alpha, alpha', actuator work]: the same outputs as seahop

const seahop::Params kParams = seahop::preset("initial");
const double kAlpha = 100.0 * M_PI / 180;
const seahop::ActuatorProfile kMotion = seahop::ActuatorProfile::accelerated_step(0.05, 0.08, 0.5, 10.0);

// The baseline: the same equations and outputs (actuator work integral, shortest spring at the steps),
// integrated piece by piece of the actuator profile with Odeint's dense output stepper; take-off located by
// bisection on calc_state to 1e-13 s.
int g_odeint_evals = 0;

seahop::Vec4<double> odeint_apex(double* stance_time) {
  g_odeint_evals = 0;
  const auto& p = kParams;
  const seahop::Touchdown td = seahop::touchdown(p, 1.0, 0.7, kAlpha);
  State s{td.state[0], td.state[1], td.state[2], td.state[3], 0.0};
  double min_Lk = p.Lk_max();
  auto stepper = odeint::make_dense_output(1e-12, 1e-10, odeint::runge_kutta_dopri5<State>());
  for (size_t i = 0; i < kMotion.piece_count(); ++i) {
    const double ta = kMotion.knot(i);
    const double tb = i + 1 < kMotion.piece_count() ? kMotion.knot(i + 1) : p.t_max;
    auto rhs = [&](const State& x, State& dx, double t) {
      ++g_odeint_evals;
      const seahop::Vec4<double> d = seahop::stance_rhs(seahop::Vec4<double>(x[0], x[1], x[2], x[3]),
                                                        kMotion.eval(i, t, 0), p);
      for (int k = 0; k < 4; ++k) dx[k] = d[k];
      const double la = kMotion.eval(i, t, 0);
      dx[4] = seahop::spring_force(seahop::spring_length(x[0], la, p), p) * kMotion.eval(i, t, 1);
    };
    auto g = [&](const State& x, double t) { return x[0] - p.L_f - kMotion.eval(i, t, 0) - p.Lk_max(); };
    stepper.initialize(s, ta, i == 0 ? 1e-4 : stepper.current_time_step());
    while (stepper.current_time() < tb) {
      const double t_prev = stepper.current_time();
      const State x_prev = stepper.current_state();
      stepper.do_step(rhs);
      double t_now = stepper.current_time();
      State x_now = stepper.current_state();
      if (t_now > tb) {
        t_now = tb;
        stepper.calc_state(tb, x_now);
      }
      min_Lk = std::min(min_Lk, seahop::spring_length(x_now[0], kMotion.eval(i, t_now, 0), p));
      if (g(x_prev, t_prev) < 0 && g(x_now, t_now) >= 0) {
        double lo = t_prev, hi = t_now;
        State x;
        while (hi - lo > 1e-13) {
          const double mid = 0.5 * (lo + hi);
          stepper.calc_state(mid, x);
          (g(x, mid) < 0 ? lo : hi) = mid;
        }
        stepper.calc_state(hi, x);
        *stance_time = hi;
        benchmark::DoNotOptimize(min_Lk);
        benchmark::DoNotOptimize(x[4]);
        return seahop::takeoff_to_apex(seahop::Vec4<double>(x[0], x[1], x[2], x[3]),
                                       p.L_f + kMotion.eval(i, hi, 0) + p.Lk_max(), p);
      }
      if (t_now >= tb) {
        s = x_now;
        break;
      }
    }
  }
  *stance_time = NAN;
  return seahop::Vec4<double>::Constant(NAN);
}

void BM_seahop_apex_map(benchmark::State& state) {
  seahop::StepResult r;
  for (auto _ : state) {
    r = seahop::apex_step(kParams, 1.0, 0.7, kAlpha, kMotion);
    benchmark::DoNotOptimize(r.y);
  }
  state.counters["rhs_evals"] = r.rhs_evaluations;
}
BENCHMARK(BM_seahop_apex_map);

void BM_odeint_apex_map(benchmark::State& state) {
  double t = 0;
  seahop::Vec4<double> apex;
  for (auto _ : state) {
    apex = odeint_apex(&t);
    benchmark::DoNotOptimize(apex);
  }
  // Both methods must agree, or the timing comparison means nothing.
  const seahop::StepResult r = seahop::apex_step(kParams, 1.0, 0.7, kAlpha, kMotion);
  state.counters["apex_diff_m"] = std::fabs(apex[2] - r.y) + std::fabs(apex[0] - r.x);
  state.counters["apex_speed_diff_mps"] = std::fabs(apex[1] - r.xdot);
  state.counters["rhs_evals"] = g_odeint_evals;
}
BENCHMARK(BM_odeint_apex_map);

}  // namespace

SEAHOP_BENCHMARK_MAIN_WITH_RATIOS({{"BM_seahop_apex_map", "BM_odeint_apex_map"}})

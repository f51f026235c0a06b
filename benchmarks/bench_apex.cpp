// One apex-to-apex map (the accelerated step below, one core): seahop's event-located DOP853 on the Cartesian
// stance against the same map built from Boost.Odeint's controlled runge_kutta_dopri5 (with its dense output)
// and runge_kutta_fehlberg78, at the same accuracy. "Same accuracy" is measured, not assumed: every method,
// seahop included, gets by the same search the loosest tolerance from which on its next apex stays within 1e-9
// of a 1e-13 reference. (seahop's library default, rtol 1e-10, is ten times more accurate than that target, as
// the test suite needs; it is timed too and printed for information, it does not enter the ratio.)
// Goal: seahop in at most a third of the time of the faster Odeint stepper. The last line reads
//   ratio seahop / odeint_best = X (seahop T1 us, odeint_best T2 us, stepper NAME)
// CPU time per map, the minimum over repetitions (--benchmark_repetitions=N) on a shared machine.
// Before it, the batch of maps (seahop::apex_batch on parallel/ threads): its wall time per map on one thread
// against the single map above (goal: at most 1.3x) and its speed-up on two threads (goal: 1.8x; on a loaded
// machine only reported), both measured in this run.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <thread>

#include <benchmark/benchmark.h>
#include <boost/numeric/odeint.hpp>

#include "seahop/models/roots.h"
#include "seahop/models/simulator.h"
#include "seahop/reach/apex_batch.h"

namespace {

namespace odeint = boost::numeric::odeint;
using seahop::Vec4;
using State = std::array<double, 5>;  // the stance state and the actuator work, as seahop integrates them

const seahop::Params kParams = seahop::preset("initial");
const double kXdot = 1.0, kY = 0.7, kAlpha = 100.0 * M_PI / 180;
const seahop::ActuatorProfile kMotion = seahop::ActuatorProfile::accelerated_step(0.05, 0.08, 0.5, 10.0);
constexpr double kTarget = 1e-9;       // next-apex error every method must reach [m, m/s]
constexpr double kEventTol = 1e-13;    // take-off located to this [s], as in seahop

// The stance equations handed to Odeint: the model's polar form (the one the optimiser also uses) or the
// Cartesian form seahop's simulator integrates. Each maps the touchdown state in and the take-off state out.
struct Polar {
  static Vec4<double> from_polar(const Vec4<double>& s) { return s; }
  static Vec4<double> to_polar(const Vec4<double>& s) { return s; }
  static Vec4<double> rhs(const Vec4<double>& s, double la) { return seahop::stance_rhs(s, la, kParams); }
  static double leg(const Vec4<double>& s) { return s[seahop::kL]; }
};
struct Cartesian {
  static Vec4<double> from_polar(const Vec4<double>& s) { return seahop::cartesian_from_polar(s); }
  static Vec4<double> to_polar(const Vec4<double>& q) { return seahop::polar_from_cartesian(q); }
  static Vec4<double> rhs(const Vec4<double>& q, double la) { return seahop::stance_rhs_cartesian(q, la, kParams); }
  static double leg(const Vec4<double>& q) { return seahop::leg_length(q); }
};

Vec4<double> head(const State& x) { return {x[0], x[1], x[2], x[3]}; }

enum class Stepper { dopri5, fehlberg78 };
const char* name(Stepper s) { return s == Stepper::dopri5 ? "runge_kutta_dopri5" : "runge_kutta_fehlberg78"; }

struct OdeintApex {
  Vec4<double> apex = Vec4<double>::Constant(NAN);  // [x, xdot, y, vy_TO]
  int evaluations = 0;
};

// The map piece by piece of the actuator profile (stopping at every breakpoint), the shortest spring tracked at
// the step ends and the take-off located by Brent's method: on dopri5's dense output, and for fehlberg78 (which
// has none) on the state reached by one fixed step of the same method from the step's start.
template <class Form>
OdeintApex odeint_apex(Stepper which, double rtol) {
  const auto& p = kParams;
  OdeintApex out;
  const seahop::Touchdown td = seahop::touchdown(p, kXdot, kY, kAlpha);
  const Vec4<double> q0 = Form::from_polar(td.state);
  State s{q0[0], q0[1], q0[2], q0[3], 0.0};
  double min_Lk = p.Lk_max(), h = 1e-4;
  auto dense = odeint::make_dense_output(1e-2 * rtol, rtol, odeint::runge_kutta_dopri5<State>());
  auto controlled = odeint::make_controlled(1e-2 * rtol, rtol, odeint::runge_kutta_fehlberg78<State>());
  odeint::runge_kutta_fehlberg78<State> fixed;
  for (size_t i = 0; i < kMotion.piece_count(); ++i) {
    const double ta = kMotion.knot(i);
    const double tb = i + 1 < kMotion.piece_count() ? kMotion.knot(i + 1) : p.t_max;
    auto rhs = [&](const State& x, State& dx, double t) {
      ++out.evaluations;
      const double la = kMotion.eval(i, t, 0);
      const Vec4<double> d = Form::rhs(head(x), la);
      for (int k = 0; k < 4; ++k) dx[k] = d[k];
      dx[4] = seahop::spring_force(seahop::spring_length(Form::leg(head(x)), la, p), p) * kMotion.eval(i, t, 1);
    };
    auto g = [&](const State& x, double t) {
      return seahop::spring_length(Form::leg(head(x)), kMotion.eval(i, t, 0), p) - p.Lk_max();
    };
    auto finish = [&](const State& x, double t) {
      benchmark::DoNotOptimize(min_Lk);
      benchmark::DoNotOptimize(x[4]);
      out.apex = seahop::takeoff_to_apex(Form::to_polar(head(x)), p.L_f + kMotion.eval(i, t, 0) + p.Lk_max(), p);
      return out;
    };
    double t = ta;
    if (which == Stepper::dopri5) dense.initialize(s, ta, i == 0 ? 1e-4 : dense.current_time_step());
    while (t < tb) {
      const double t_prev = t;
      const State x_prev = which == Stepper::dopri5 ? dense.current_state() : s;
      State x_now;
      if (which == Stepper::dopri5) {
        dense.do_step(rhs);
        t = dense.current_time();
        x_now = dense.current_state();
        if (t > tb) {
          t = tb;
          dense.calc_state(tb, x_now);
        }
      } else {
        h = std::min(h, tb - t);
        x_now = s;
        while (controlled.try_step(rhs, x_now, t, h) == odeint::fail) {
        }
        s = x_now;
      }
      min_Lk = std::min(min_Lk, seahop::spring_length(Form::leg(head(x_now)), kMotion.eval(i, t, 0), p));
      const double ga = g(x_prev, t_prev), gb = g(x_now, t);
      if (ga < 0 && gb >= 0) {
        State x;
        auto at = [&](double tt) {
          if (which == Stepper::dopri5)
            dense.calc_state(tt, x);
          else
            fixed.do_step(rhs, x_prev, t_prev, x, tt - t_prev);
          return g(x, tt);
        };
        const double t_hit = seahop::brent_root(at, t_prev, t, ga, gb, kEventTol);
        at(t_hit);
        return finish(x, t_hit);
      }
      if (t >= tb) {
        s = x_now;
        break;
      }
    }
  }
  return out;
}

OdeintApex odeint_apex(Stepper which, double rtol, bool cartesian) {
  return cartesian ? odeint_apex<Cartesian>(which, rtol) : odeint_apex<Polar>(which, rtol);
}

const seahop::StepResult& reference() {
  static const seahop::StepResult r = [] {
    seahop::StepOptions o;
    o.rtol = 1e-13;
    o.atol = 1e-15;
    return seahop::apex_step(kParams, kXdot, kY, kAlpha, kMotion, o);
  }();
  return r;
}

double apex_error(double x, double xdot, double y) {
  const auto& ref = reference();
  return std::max({std::fabs(x - ref.x), std::fabs(xdot - ref.xdot), std::fabs(y - ref.y)});
}
double apex_error(const OdeintApex& a) { return apex_error(a.apex[0], a.apex[1], a.apex[2]); }

seahop::StepOptions seahop_options(double rtol) {
  seahop::StepOptions o;
  o.rtol = rtol;
  o.atol = 1e-2 * rtol;
  return o;
}
double seahop_error(double rtol) {
  const seahop::StepResult r = seahop::apex_step(kParams, kXdot, kY, kAlpha, kMotion, seahop_options(rtol));
  return r.status == seahop::StepStatus::ok ? apex_error(r.x, r.xdot, r.y) : NAN;
}

// The loosest rtol (atol = rtol / 100) on a grid of quarter decades from which on every tighter one down to
// 1e-13 keeps the next apex within kTarget of the reference. The same search for every method, seahop included.
template <class ErrorAt>
double tuned_rtol(ErrorAt&& error_at) {
  double best = NAN;
  for (int k = 28; k >= 0; --k) {  // 1e-13 up to 1e-6
    const double rtol = std::pow(10.0, -6.0 - 0.25 * k);
    if (!(error_at(rtol) <= kTarget)) break;
    best = rtol;
  }
  return best;
}
double tuned_rtol(Stepper which, bool cartesian) {
  return tuned_rtol([&](double rtol) { return apex_error(odeint_apex(which, rtol, cartesian)); });
}

struct Entry {
  std::string label;
  Stepper stepper;
  bool cartesian;
  double rtol;
};

// Minimum CPU (and wall) time per iteration over repetitions, by benchmark name.
class MinCpuReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const auto& r : runs)
      if (r.run_type == Run::RT_Iteration && r.iterations > 0) {
        const double scale = 1e6 / benchmark::GetTimeUnitMultiplier(r.time_unit);
        keep_min(us_, r.run_name.function_name, r.GetAdjustedCPUTime() * scale);
        keep_min(wall_us_, r.run_name.function_name, r.GetAdjustedRealTime() * scale);
      }
  }
  double us(const std::string& name) const { return find(us_, name); }
  double wall_us(const std::string& name) const { return find(wall_us_, name); }

 private:
  static void keep_min(std::map<std::string, double>& m, const std::string& name, double us) {
    auto it = m.find(name);
    if (it == m.end() || us < it->second) m[name] = us;
  }
  static double find(const std::map<std::string, double>& m, const std::string& name) {
    const auto it = m.find(name);
    return it == m.end() ? NAN : it->second;
  }
  std::map<std::string, double> us_, wall_us_;
};

// The batch: kBatch copies of the map above (the same motion through ActuatorProfile::step), so its time per
// map compares with the single map's.
constexpr int kBatch = 1024;
seahop::Params batch_params() {
  seahop::Params p = kParams;
  p.v_max = 0.5;  // kMotion's limits
  p.a_max = 10.0;
  return p;
}
// What two threads can get on this machine now (it may be shared): two copies of a fixed amount of arithmetic
// side by side against one, as throughput; 2.0 on two idle cores. The batch's speed-up is read against it.
double two_thread_capacity() {
  auto spin = [] {
    volatile double s = 0;
    for (int i = 0; i < 20000000; ++i) s = s + 1e-9 * i;
  };
  auto wall = [](auto&& f) {
    const auto t = std::chrono::steady_clock::now();
    f();
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
  };
  const double one = wall(spin);
  const double two = wall([&] {
    std::thread other(spin);
    spin();
    other.join();
  });
  return 2 * one / two;
}

seahop::ApexBatchResult run_batch(const seahop::StepOptions& opt, int threads) {
  static const std::vector<double> t0(kBatch, 0.05), amp(kBatch, 0.08);
  return seahop::apex_batch(batch_params(), kXdot, kY, kAlpha, seahop::MotionClass::accel, t0.data(), amp.data(),
                            kBatch, opt, threads);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;

  const seahop::StepResult seahop_default = seahop::apex_step(kParams, kXdot, kY, kAlpha, kMotion);
  const double seahop_rtol = tuned_rtol(seahop_error);
  const seahop::StepOptions seahop_tuned = seahop_options(seahop_rtol);
  const seahop::StepResult seahop_run = seahop::apex_step(kParams, kXdot, kY, kAlpha, kMotion, seahop_tuned);
  const OdeintApex cross = odeint_apex(Stepper::fehlberg78, 1e-13, false);
  std::printf("reference: seahop at rtol 1e-13; Odeint fehlberg78 at rtol 1e-13 agrees to %.2g\n", apex_error(cross));

  std::vector<Entry> odeint_entries;
  for (bool cartesian : {false, true})
    for (Stepper s : {Stepper::dopri5, Stepper::fehlberg78})
      odeint_entries.push_back({std::string("odeint_") + (s == Stepper::dopri5 ? "dopri5" : "fehlberg78") +
                                    (cartesian ? "_cartesian" : "_polar"),
                                s, cartesian, tuned_rtol(s, cartesian)});

  benchmark::RegisterBenchmark("seahop_apex_map", [seahop_tuned](benchmark::State& st) {
    for (auto _ : st) {
      seahop::StepResult r = seahop::apex_step(kParams, kXdot, kY, kAlpha, kMotion, seahop_tuned);
      benchmark::DoNotOptimize(r.y);
    }
  });
  benchmark::RegisterBenchmark("seahop_apex_map_default", [](benchmark::State& st) {
    for (auto _ : st) {
      seahop::StepResult r = seahop::apex_step(kParams, kXdot, kY, kAlpha, kMotion);
      benchmark::DoNotOptimize(r.y);
    }
  });
  for (int threads : {1, 2})
    benchmark::RegisterBenchmark(threads == 1 ? "apex_batch_1thread" : "apex_batch_2threads",
                                 [seahop_tuned, threads](benchmark::State& st) {
                                   for (auto _ : st) {
                                     seahop::ApexBatchResult r = run_batch(seahop_tuned, threads);
                                     benchmark::DoNotOptimize(r.y.data());
                                   }
                                 })
        ->UseRealTime();
  for (const Entry& e : odeint_entries)
    benchmark::RegisterBenchmark(e.label.c_str(), [e](benchmark::State& st) {
      for (auto _ : st) {
        OdeintApex a = odeint_apex(e.stepper, e.rtol, e.cartesian);
        benchmark::DoNotOptimize(a.apex);
      }
    });
  MinCpuReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();

  const double t_seahop = reporter.us("seahop_apex_map");
  std::printf("\n%-28s %-14s %-12s %-12s %s\n", "method", "rtol", "rhs_evals", "apex_error", "cpu_us");
  std::printf("%-28s %-14.3g %-12d %-12.2g %.3g\n", "seahop (tuned rtol)", seahop_rtol,
              seahop_run.rhs_evaluations, apex_error(seahop_run.x, seahop_run.xdot, seahop_run.y), t_seahop);
  std::printf("%-28s %-14.3g %-12d %-12.2g %.3g\n", "seahop (default options)", seahop::StepOptions{}.rtol,
              seahop_default.rhs_evaluations, apex_error(seahop_default.x, seahop_default.xdot, seahop_default.y),
              reporter.us("seahop_apex_map_default"));
  const Entry* best = nullptr;
  for (const Entry& e : odeint_entries) {
    const OdeintApex a = odeint_apex(e.stepper, e.rtol, e.cartesian);
    std::printf("%-28s %-14.3g %-12d %-12.2g %.3g\n", e.label.c_str(), e.rtol, a.evaluations, apex_error(a),
                reporter.us(e.label));
    // The baseline: Odeint on the model's polar equations, as the map was written before seahop's own form.
    if (!e.cartesian && (!best || reporter.us(e.label) < reporter.us(best->label))) best = &e;
  }
  const Entry* best_cart = nullptr;
  for (const Entry& e : odeint_entries)
    if (e.cartesian && (!best_cart || reporter.us(e.label) < reporter.us(best_cart->label))) best_cart = &e;
  const bool seahop_accurate = apex_error(seahop_run.x, seahop_run.xdot, seahop_run.y) <= kTarget;
  std::printf("seahop at its tuned rtol reaches the %.0e target: %s\n", kTarget, seahop_accurate ? "yes" : "NO");
  if (best_cart)
    std::printf("for comparison, Odeint on seahop's Cartesian form: ratio seahop / %s = %.3f\n",
                best_cart->label.c_str(), t_seahop / reporter.us(best_cart->label));
  const seahop::ApexBatchResult batch = run_batch(seahop_tuned, 2);
  const bool batch_same = batch.status[kBatch - 1] == seahop_run.status && batch.y[kBatch - 1] == seahop_run.y &&
                          batch.xdot[kBatch - 1] == seahop_run.xdot;
  const double batch1 = reporter.wall_us("apex_batch_1thread") / kBatch;
  const double batch2 = reporter.wall_us("apex_batch_2threads") / kBatch;
  std::printf("apex_batch (%d maps, the map above: %s): %.3g us per map on 1 thread = %.3f x the single map's wall time "
              "(goal <= 1.3); 2 threads: speed-up %.2f (goal >= 1.8; two threads of plain arithmetic get %.2f here now)\n",
              kBatch, batch_same ? "same result" : "DIFFERENT RESULT", batch1,
              batch1 / reporter.wall_us("seahop_apex_map"), batch1 / batch2, two_thread_capacity());
  if (best)
    std::printf("ratio seahop / odeint_best = %.3f (seahop %.3g us, odeint_best %.3g us, stepper %s)\n",
                t_seahop / reporter.us(best->label), t_seahop, reporter.us(best->label), name(best->stepper));
  return 0;
}

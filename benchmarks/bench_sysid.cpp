// Fit time of the joint drop fit: 50 logs of 3 s at 1 kHz (25 drops at 0 and 1.5 kg, the reference
// data), one thread, autodiff against central numeric differentiation of the same templated functor.
// Goal: under 2 s on one core. Prints the autodiff / numeric time ratio of the run.
#include <chrono>
#include <cstdio>

#include <benchmark/benchmark.h>

#include "seahop/sysid/fit.h"
#include "seahop/sysid/simulate.h"

namespace {

using namespace seahop::sysid;

const std::vector<DropLog>& fifty_logs() {
  static const std::vector<DropLog> logs = [] {
    SimulateOptions o;  // defaults: 25 per mass at 0 and 1.5 kg, 1 kHz, 15 um, 5 um, seed 1
    o.length_min = o.length_max = 3.0;
    std::vector<DropLog> out;
    for (auto& d : simulate_drops(DropTruth{}, o)) out.push_back(std::move(d.log));
    return out;
  }();
  return logs;
}

double g_time[2] = {0, 0};  // mean solve time per differentiation mode [s]

void BM_DropFit(benchmark::State& state) {
  const bool numeric = state.range(0) == 1;
  const bool covariance = state.range(1) == 1;
  FitOptions o;
  o.numeric_diff = numeric;
  o.compute_covariance = covariance;
  o.workers = 1;
  double total = 0;
  int n = 0, iterations = 0;
  for (auto _ : state) {
    const FitResult r = fit_drops(fifty_logs(), o);
    benchmark::DoNotOptimize(r.k.value);
    if (r.status != FitStatus::converged) state.SkipWithError("fit did not converge");
    total += r.time;
    iterations = r.iterations;
    ++n;
  }
  state.counters["solver_s"] = total / n;
  state.counters["lm_iterations"] = iterations;
  if (!covariance) g_time[numeric ? 1 : 0] = total / n;
}
BENCHMARK(BM_DropFit)
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->ArgNames({"numeric", "covariance"})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(2);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  if (g_time[0] > 0 && g_time[1] > 0)
    std::printf("drop fit, 50 logs x 3 s at 1 kHz, 1 thread: autodiff %.3f s, numeric %.3f s, "
                "autodiff / numeric = %.2f (goal: fit under 2 s)\n",
                g_time[0], g_time[1], g_time[0] / g_time[1]);
  return 0;
}

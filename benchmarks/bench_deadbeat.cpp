// Cost of the deadbeat controller (reach/deadbeat.h): one TD decision (seed scan + Newton) for the new set,
// accelerated step, flat ground and a 5 cm rise, and one hop continued from the previous hop's command (what
// `seahop run` does every hop).
#include <benchmark/benchmark.h>

#include "seahop/deadbeat/deadbeat.h"

namespace {

using namespace seahop;

void BM_DeadbeatDecision(benchmark::State& state) {
  const Params p = preset("new");
  const double alpha = neutral_touchdown_angle(p, 1.0, 0.7).alpha_td;
  const double dh = state.range(0) * 0.01;
  int sims = 0;
  for (auto _ : state) {
    const DeadbeatCommand c = deadbeat_for_dh(p, alpha, 1.0, 0.7, dh);
    sims = c.simulations;
    benchmark::DoNotOptimize(c.t0);
  }
  state.counters["simulations"] = sims;
}
BENCHMARK(BM_DeadbeatDecision)->Arg(0)->Arg(5)->Unit(benchmark::kMillisecond);

void BM_DeadbeatDecisionWithHint(benchmark::State& state) {
  const Params p = preset("new");
  const double alpha = neutral_touchdown_angle(p, 1.0, 0.7).alpha_td;
  const DeadbeatCommand flat = deadbeat_for_dh(p, alpha, 1.0, 0.7, 0.0);
  for (auto _ : state) {
    const DeadbeatCommand c = deadbeat_for_dh(p, alpha, 1.0, 0.7, 0.02, {}, {{flat.t0, flat.A}});
    benchmark::DoNotOptimize(c.t0);
  }
}
BENCHMARK(BM_DeadbeatDecisionWithHint)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();

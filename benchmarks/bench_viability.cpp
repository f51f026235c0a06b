// Viability kernels. The passive SLIP reference case (180 states x 161 angles, the grid code of Heim &
// Sprowitz takes 7 minutes for it on this kind of machine, docs/viability.md): goal under 1 s on 2 cores.
// The default command (new set, accelerated steps on an 11 x 11 family, D = 0.05 m, 41 x 41 states, 31
// angles, 9 dh values; the check at 4x finer terrain included): goal at most 60 s on 2 cores and at least
// 1.8x faster on 2 workers than on 1. A fixed arithmetic loop on one and two threads measures what the
// machine gives two threads in this run.
#include <thread>

#include "ratio_reporter.h"
#include "seahop/viability/reference_case.h"

namespace {

using namespace seahop;

void reference(int workers) {
  static const Params p = viability::reference_slip();
  viability::ViabilityOptions o = viability::reference_slip_options(p);
  o.workers = workers;
  benchmark::DoNotOptimize(viability::viability(p, o).conservative.size());
}

void default_run(int workers) {
  static const Params p = preset("new");
  viability::ViabilityOptions o = viability::default_viability_options(p);
  o.workers = workers;
  benchmark::DoNotOptimize(viability::viability(p, o).conservative.size());
}

void BM_reference_slip_2workers(benchmark::State& state) {
  for (auto _ : state) reference(2);
}
BENCHMARK(BM_reference_slip_2workers)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_reference_slip_1worker(benchmark::State& state) {
  for (auto _ : state) reference(1);
}
BENCHMARK(BM_reference_slip_1worker)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_default_command_1worker(benchmark::State& state) {
  for (auto _ : state) default_run(1);
}
BENCHMARK(BM_default_command_1worker)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

void BM_default_command_2workers(benchmark::State& state) {
  for (auto _ : state) default_run(2);
}
BENCHMARK(BM_default_command_2workers)->Unit(benchmark::kSecond)->UseRealTime()->Iterations(1);

void spin(long n) {
  double x = 1;
  for (long i = 0; i < n; ++i) x = x * 1.0000001 + 1e-9;
  benchmark::DoNotOptimize(x);
}
constexpr long kSpin = 20'000'000;

void BM_machine_1thread(benchmark::State& state) {
  for (auto _ : state) spin(kSpin);
}
BENCHMARK(BM_machine_1thread)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_machine_2threads(benchmark::State& state) {
  for (auto _ : state) {
    std::thread other(spin, kSpin / 2);
    spin(kSpin / 2);
    other.join();
  }
}
BENCHMARK(BM_machine_2threads)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

SEAHOP_BENCHMARK_MAIN_WITH_RATIOS({{"BM_default_command_1worker/iterations:1/real_time",
                                    "BM_default_command_2workers/iterations:1/real_time"},
                                   {"BM_reference_slip_1worker/real_time", "BM_reference_slip_2workers/real_time"},
                                   {"BM_machine_1thread/real_time", "BM_machine_2threads/real_time"}})

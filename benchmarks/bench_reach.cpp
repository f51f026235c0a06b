// The full Fig. 4 computation: 3 actuator classes x 41x41 grid of (t0, A), both spring-limit settings
// (convex and concave hulls of each), on one thread and on two. Goal: under 0.5 s on one core and at
// least 1.8x faster on two. A fixed arithmetic loop split over one and two threads measures what the machine
// gives two threads in this run: on a shared machine whose cores are busy, that is well under 2x, and the
// Fig. 4 scaling can only be judged against it.
#include <cmath>
#include <thread>

#include "ratio_reporter.h"
#include "seahop/reach/families.h"

namespace {

void fig4(int threads) {
  const seahop::Params p = seahop::preset("initial");
  static const double alpha = seahop::neutral_touchdown_angle(p, 1.0, 0.7).alpha_td;
  seahop::FamilyGrid g;
  g.workers = threads;
  const auto families = seahop::family_regions(
      p, {1.0, 0.7, alpha}, {seahop::MotionClass::unit, seahop::MotionClass::ramp, seahop::MotionClass::accel}, g);
  benchmark::DoNotOptimize(families.back().concave[0].area());
}

void BM_fig4_1thread(benchmark::State& state) {
  for (auto _ : state) fig4(1);
}
BENCHMARK(BM_fig4_1thread)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_fig4_2threads(benchmark::State& state) {
  for (auto _ : state) fig4(2);
}
BENCHMARK(BM_fig4_2threads)->Unit(benchmark::kMillisecond)->UseRealTime();

// The sampling alone (no hulls), to separate simulation from geometry.
void BM_fig4_sampling_only(benchmark::State& state) {
  const seahop::Params p = seahop::preset("initial");
  const double alpha = seahop::neutral_touchdown_angle(p, 1.0, 0.7).alpha_td;
  for (auto _ : state)
    for (auto m : {seahop::MotionClass::unit, seahop::MotionClass::ramp, seahop::MotionClass::accel})
      benchmark::DoNotOptimize(seahop::sample_family(p, {1.0, 0.7, alpha}, m, {}));
}
BENCHMARK(BM_fig4_sampling_only)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same fixed work (no memory traffic, no sharing) on one thread and split over two.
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

SEAHOP_BENCHMARK_MAIN_WITH_RATIOS({{"BM_fig4_1thread/real_time", "BM_fig4_2threads/real_time"},
                                   {"BM_machine_1thread/real_time", "BM_machine_2threads/real_time"},
                                   {"BM_fig4_sampling_only/real_time", "BM_fig4_1thread/real_time"}})

// The full Fig. 4 computation: 3 actuator classes x 41x41 grid of (t0, A), both spring-limit settings
// (convex and concave hulls of each), on one thread and on two. Goal: under 0.5 s on one core and at
// least 1.8x faster on two.
#include <cmath>

#include "ratio_reporter.h"
#include "seahop/reach/families.h"

namespace {

void fig4(int threads) {
  const seahop::Params p = seahop::preset("initial");
  static const double alpha = seahop::neutral_touchdown_angle(p, 1.0, 0.7).alpha_td;
  seahop::FamilyGrid g;
  g.threads = threads;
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

}  // namespace

SEAHOP_BENCHMARK_MAIN_WITH_RATIOS({{"BM_fig4_1thread/real_time", "BM_fig4_2threads/real_time"},
                                   {"BM_fig4_sampling_only/real_time", "BM_fig4_1thread/real_time"}})

// Region operations at the size `seahop reach` uses: a 41x41 grid of apex points, warped and unevenly spaced
// like the image of the (t0, A) grid. The Fig. 4 computation builds 6 convex and 6 concave hulls of this size.
#include <cmath>
#include <vector>

#include <benchmark/benchmark.h>

#include "seahop/region/region.h"

namespace {

std::vector<seahop::Point2> warped_grid(int n, double shift = 0.0) {
  std::vector<seahop::Point2> pts;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double u = std::pow(i / (n - 1.0), 1.5), v = j / (n - 1.0);
      pts.emplace_back(0.8 + 0.6 * u + 0.3 * v * v + shift, 0.5 + 0.4 * v + 0.1 * std::sin(3 * u));
    }
  return pts;
}

void BM_ConvexHull(benchmark::State& state) {
  const auto pts = warped_grid(41);
  for (auto _ : state) benchmark::DoNotOptimize(seahop::Region::convex_hull(pts).area());
}
BENCHMARK(BM_ConvexHull)->Unit(benchmark::kMicrosecond);

void BM_ConcaveHull(benchmark::State& state) {
  const auto pts = warped_grid(41);
  for (auto _ : state) benchmark::DoNotOptimize(seahop::Region::concave_hull(pts).area());
}
BENCHMARK(BM_ConcaveHull)->Unit(benchmark::kMicrosecond);

void BM_CompareRegions(benchmark::State& state) {
  const auto a = seahop::Region::concave_hull(warped_grid(41));
  const auto b = seahop::Region::concave_hull(warped_grid(41, 0.05));
  for (auto _ : state) benchmark::DoNotOptimize(seahop::compare_regions(a, b).intersection_area);
}
BENCHMARK(BM_CompareRegions)->Unit(benchmark::kMicrosecond);

void BM_Hausdorff(benchmark::State& state) {
  const auto a = seahop::Region::concave_hull(warped_grid(41));
  const auto b = seahop::Region::concave_hull(warped_grid(41, 0.05));
  for (auto _ : state) benchmark::DoNotOptimize(seahop::hausdorff_distance(a, b));
}
BENCHMARK(BM_Hausdorff)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();

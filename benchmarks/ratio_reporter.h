#pragma once
// A console reporter that also prints, at the end of the run, the time of each benchmark relative to a
// baseline measured in the same run: `ratio NAME / BASELINE = r`. Use from a bench's main():
//   SEAHOP_BENCHMARK_MAIN_WITH_RATIOS({{"BM_seahop", "BM_odeint"}, ...})
#include <benchmark/benchmark.h>

#include <cstdio>
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace seahop::bench {

class RatioReporter : public benchmark::ConsoleReporter {
 public:
  explicit RatioReporter(std::vector<std::pair<std::string, std::string>> pairs) : pairs_(std::move(pairs)) {}
  void ReportRuns(const std::vector<Run>& runs) override {
    ConsoleReporter::ReportRuns(runs);
    for (const auto& r : runs)
      if (r.run_type == Run::RT_Iteration && r.iterations > 0) {
        const double unit = benchmark::GetTimeUnitMultiplier(r.time_unit);
        seconds_[r.benchmark_name()] = {r.GetAdjustedRealTime() / unit, r.GetAdjustedCPUTime() / unit};
      }
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    for (const auto& [num, den] : pairs_) {
      const auto a = seconds_.find(num), b = seconds_.find(den);
      if (a == seconds_.end() || b == seconds_.end()) continue;
      // Wall time for parallel work, CPU time for single-threaded work on a shared machine.
      std::printf("ratio %s / %s = %.3f wall, %.3f cpu  (wall %.3g s vs %.3g s; cpu %.3g s vs %.3g s)\n",
                  num.c_str(), den.c_str(), a->second.first / b->second.first, a->second.second / b->second.second,
                  a->second.first, b->second.first, a->second.second, b->second.second);
    }
  }

 private:
  std::vector<std::pair<std::string, std::string>> pairs_;
  std::map<std::string, std::pair<double, double>> seconds_;  // wall, cpu per iteration
};

inline int main_with_ratios(int argc, char** argv, std::vector<std::pair<std::string, std::string>> pairs) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  RatioReporter reporter(std::move(pairs));
  benchmark::RunSpecifiedBenchmarks(&reporter);
  benchmark::Shutdown();
  return 0;
}

}  // namespace seahop::bench

#define SEAHOP_BENCHMARK_MAIN_WITH_RATIOS(...) \
  int main(int argc, char** argv) { return seahop::bench::main_with_ratios(argc, argv, __VA_ARGS__); }

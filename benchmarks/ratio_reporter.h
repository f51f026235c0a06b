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
    for (const auto& r : runs) {
      const double unit = benchmark::GetTimeUnitMultiplier(r.time_unit);
      const std::pair<double, double> t{r.GetAdjustedRealTime() / unit, r.GetAdjustedCPUTime() / unit};
      // With repetitions the median stands for the benchmark (the repetitions, best interleaved with
      // --benchmark_enable_random_interleaving, spread a drift of the machine's speed over both sides).
      if (r.run_type == Run::RT_Aggregate && r.aggregate_name == "median" && !r.error_occurred) {
        seconds_[r.run_name.str()] = t;
        medians_[r.run_name.str()] = r.repetitions;
      } else if (r.run_type == Run::RT_Iteration && r.iterations > 0 && !medians_.count(r.run_name.str())) {
        seconds_[r.run_name.str()] = t;
      }
    }
  }
  void Finalize() override {
    ConsoleReporter::Finalize();
    for (const auto& [num, den] : pairs_) {
      const auto a = seconds_.find(num), b = seconds_.find(den);
      if (a == seconds_.end() || b == seconds_.end()) continue;
      // Wall time for parallel work, CPU time for single-threaded work on a shared machine.
      const auto m = medians_.find(num);
      const std::string of = m == medians_.end() ? "" : " (medians of " + std::to_string(m->second) + ")";
      std::printf("ratio %s / %s = %.3f wall, %.3f cpu  (wall %.3g s vs %.3g s; cpu %.3g s vs %.3g s)%s\n",
                  num.c_str(), den.c_str(), a->second.first / b->second.first, a->second.second / b->second.second,
                  a->second.first, b->second.first, a->second.second, b->second.second, of.c_str());
    }
  }

 private:
  std::vector<std::pair<std::string, std::string>> pairs_;
  std::map<std::string, std::pair<double, double>> seconds_;  // wall, cpu per iteration
  std::map<std::string, int64_t> medians_;                      // benchmarks given by their median: repetitions
};

// default_flags go before the command line's own, which override them.
inline int main_with_ratios(int argc, char** argv, std::vector<std::pair<std::string, std::string>> pairs,
                            std::vector<std::string> default_flags = {}) {
  std::vector<char*> args{argv[0]};
  for (auto& f : default_flags) args.push_back(f.data());
  for (int i = 1; i < argc; ++i) args.push_back(argv[i]);
  argc = static_cast<int>(args.size());
  args.push_back(nullptr);
  argv = args.data();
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

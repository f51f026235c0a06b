// Design sweeps: designs per second of `seahop sweep` on 1 and 2 threads and on `mpirun -n 2`, for a
// sampled-metric sweep (sampled families, neutral angle, passive precompression) and an OCP-metric sweep (true
// boundaries: worker processes, since MUMPS is not thread-safe). Every engine runs the same seahop binary as a
// child process, so start-up costs are alike. Goal: 2 workers at least 1.8x one, MPI within 10 % of threads.
// Ratios at the end: threads1 / threads2 is the speed-up on two workers (efficiency = speed-up / 2), mpi2 /
// threads2 the cost of MPI against threads on one machine.
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <string>

#include "ratio_reporter.h"

namespace {

std::string seahop_binary() {
  if (const char* b = std::getenv("SEAHOP_BIN")) return b;
  char buf[4096];
  const ssize_t n = ::readlink("/proc/self/exe", buf, sizeof buf - 1);
  std::string self(buf, n > 0 ? static_cast<size_t>(n) : 0);
  return self.substr(0, self.rfind('/')) + "/../cli/seahop";  // build/benchmarks -> build/cli
}

const char* const kSampled = R"(preset: initial
vary:
  k: {from: 1500, to: 2500, steps: 10}
  precompression: {from: 0.0, to: 0.06, steps: 24}
metrics: [neutral_alpha_td, min_precompression_passive, family_area]
options:
  family_area: {grid: 81x81}
)";  // about 30 s on one thread: mpirun's fixed start-up (~0.65 s) is then a few per cent, as in real sweeps

// 72 designs whose boundaries cost different amounts (the actuator speed changes the region's size): enough
// that the last design in flight leaves a worker idle for a small part of the run only.
const char* const kOcp = R"(preset: initial
vary:
  v_max: {from: 0.3, to: 1.2, steps: 72, scale: log}
metrics: [ocp_area]
options:
  ocp_area: {points: 8, intervals: 12, mesh: uniform, trace: rays, refine: off, probe: off}
)";  // a fixed coarse mesh: seconds per design (the engine is measured, not the boundary's accuracy)

int designs_of(const std::string& name) { return name == "sampled" ? 240 : 72; }

// Sum of the designs' time_s (the last CSV column): worker-seconds spent inside designs.
double design_seconds(const std::string& csv_path) {
  std::ifstream in(csv_path);
  std::string line;
  std::getline(in, line);  // header
  double sum = 0;
  while (std::getline(in, line)) sum += std::strtod(line.c_str() + line.rfind(',') + 1, nullptr);
  return sum;
}

// `workers`: designs computed at once (threads x ranks). Besides designs per second it reports busy_fraction,
// the worker-seconds spent inside designs over wall time x workers: the engine's own efficiency (hand-out,
// start-up, writing), which a shared, loaded machine does not hide the way it hides the speed-up.
void sweep(benchmark::State& state, const std::string& name, const std::string& launcher, int threads, int workers) {
  const std::string dir = "/tmp/seahop_bench_sweep_" + std::to_string(::getpid()) + "_" + name;
  std::system(("mkdir -p " + dir).c_str());
  std::ofstream(dir + "/spec.yaml") << (name == "sampled" ? kSampled : kOcp);
  const std::string cmd = launcher + seahop_binary() + " sweep " + dir + "/spec.yaml --out " + dir + "/out --threads " +
                          std::to_string(threads) + " >" + dir + "/log 2>&1";
  double busy = 0, wall = 0;
  for (auto _ : state) {
    std::system(("rm -rf " + dir + "/out").c_str());
    const auto t0 = std::chrono::steady_clock::now();
    const int rc = std::system(cmd.c_str());
    const double t = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    state.SetIterationTime(t);
    if (rc != 0) state.SkipWithError(("failed: " + cmd).c_str());
    busy += design_seconds(dir + "/out/sweep.csv");
    wall += t;
  }
  state.counters["busy_fraction"] = busy / (wall * workers);
  // The designs' own cost per run: more on two workers than on one means they slow each other down (shared
  // cache and memory bandwidth), which no hand-out can win back.
  state.counters["design_s"] = busy / static_cast<double>(state.iterations());
  state.counters["designs_per_s"] = benchmark::Counter(designs_of(name), benchmark::Counter::kIsIterationInvariantRate);
}

const std::string kMpirun = [] {
  setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);  // containers often run as root
  setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
  return std::string("mpirun -n 2 --oversubscribe ");
}();

void BM_sweep_sampled_threads1(benchmark::State& s) { sweep(s, "sampled", "", 1, 1); }
void BM_sweep_sampled_threads2(benchmark::State& s) { sweep(s, "sampled", "", 2, 2); }
void BM_sweep_sampled_mpi2(benchmark::State& s) { sweep(s, "sampled", kMpirun, 1, 2); }
void BM_sweep_ocp_threads1(benchmark::State& s) { sweep(s, "ocp", "", 1, 1); }
void BM_sweep_ocp_threads2(benchmark::State& s) { sweep(s, "ocp", "", 2, 2); }
void BM_sweep_ocp_mpi2(benchmark::State& s) { sweep(s, "ocp", kMpirun, 1, 2); }

#define SWEEP_BENCH(fn) BENCHMARK(fn)->Unit(benchmark::kSecond)->UseManualTime()->Iterations(1)
SWEEP_BENCH(BM_sweep_sampled_threads1);
SWEEP_BENCH(BM_sweep_sampled_threads2);
SWEEP_BENCH(BM_sweep_sampled_mpi2);
SWEEP_BENCH(BM_sweep_ocp_threads1);
SWEEP_BENCH(BM_sweep_ocp_threads2);
SWEEP_BENCH(BM_sweep_ocp_mpi2);

}  // namespace

// Three repetitions of each, in random order, and the ratios of their medians: this machine's speed drifts by
// 20 % over minutes, and one run of each side by side left a ratio at the mercy of the drift (the command line's
// --benchmark_repetitions=1 gives the single run).
int main(int argc, char** argv) {
  const std::string s = "/iterations:1/manual_time";
  return seahop::bench::main_with_ratios(argc, argv,
                                         {{"BM_sweep_sampled_threads1" + s, "BM_sweep_sampled_threads2" + s},
                                          {"BM_sweep_sampled_mpi2" + s, "BM_sweep_sampled_threads2" + s},
                                          {"BM_sweep_ocp_threads1" + s, "BM_sweep_ocp_threads2" + s},
                                          {"BM_sweep_ocp_mpi2" + s, "BM_sweep_ocp_threads2" + s}},
                                         {"--benchmark_repetitions=3", "--benchmark_enable_random_interleaving=true"});
}

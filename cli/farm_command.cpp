// The engine of a farmed command (farm_command.h).
#include "farm_command.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <thread>

#include "output_session.h"
#include "seahop/base/errors.h"
#include "seahop/base/validate.h"
#include "seahop/parallel/farm_mpi.h"

namespace seahop::cli {
namespace {

volatile std::sig_atomic_t g_signal = 0;
extern "C" void on_farm_signal(int sig) { g_signal = sig; }

bool uses_mpi(const FarmCommandOptions& o) {
  return o.engine == "mpi" || (o.engine == "auto" && parallel::launched_by_mpi());
}

}  // namespace

void check_farm_options(const FarmCommandOptions& o) {
  if (o.engine != "auto" && o.engine != "threads" && o.engine != "mpi")
    throw InputError("--engine '" + o.engine + "': expected auto, threads or mpi");
  if (o.threads < 0 || o.threads > 1024) throw InputError("--threads: expected 1..1024");
  if (!(o.worker_timeout_s > 0)) throw InputError("--worker-timeout: expected seconds > 0");
  if (o.worker_timeout_s < parallel::kMinWorkerTimeout) {
    char b[200];
    std::snprintf(b, sizeof b,
                  "--worker-timeout %g: expected at least %g s (a worker's heartbeat comes every timeout/4, at most "
                  "every second; a shorter timeout would declare a busy rank dead)",
                  o.worker_timeout_s, parallel::kMinWorkerTimeout);
    throw InputError(b);
  }
  // Bounded, so that the deadline it sets never overflows.
  if (o.worker_timeout_s > 1e6) throw InputError("--worker-timeout " + format_value(o.worker_timeout_s) + ": expected at most 1e6 s");
  if (o.engine != "threads" && parallel::launched_by_mpi() && !parallel::mpi_engine_available())
    throw InputError("started by an MPI launcher, but this seahop was built without MPI (install libopenmpi-dev and "
                     "rebuild, or pass --engine threads)");
}

void install_farm_signal_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_farm_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

bool farm_interrupted() { return g_signal != 0; }
int farm_signal() { return g_signal; }

int run_farm_command(const FarmCommandOptions& o, const parallel::FarmTasks& tasks,
                     const std::function<int(parallel::RemoteWorkers*, int)>& coordinate) {
  if (!uses_mpi(o)) {
    const int threads = o.threads > 0 ? o.threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    return coordinate(nullptr, threads);
  }
  if (!parallel::mpi_engine_available())
    throw InputError("--engine mpi: this seahop was built without MPI (install libopenmpi-dev and rebuild)");
  parallel::MpiFarmOptions m;
  m.threads = o.threads;
  m.worker_timeout_s = o.worker_timeout_s;
  m.interrupted = farm_interrupted;
  m.before_exit = commit_output_before_exit;  // main() would move the files into place, but the process ends early
  return parallel::run_farm_mpi(tasks, m, coordinate);
}

std::function<void(int, int, int)> farm_test_hooks() {
  int exit_rank = -2, exit_index = -1;
  if (const char* t = std::getenv("SEAHOP_SWEEP_TEST_WORKER_EXIT"))
    if (std::sscanf(t, "%d:%d", &exit_rank, &exit_index) != 2) exit_rank = -2;
  double delay = 0;
  if (const char* t = std::getenv("SEAHOP_SWEEP_TEST_TASK_DELAY")) delay = std::atof(t);
  if (exit_rank == -2 && !(delay > 0)) return {};
  auto first = std::make_shared<std::atomic<bool>>(true);
  return [=](int rank, int index, int attempt) {
    if (delay > 0 && rank > 0) std::this_thread::sleep_for(std::chrono::duration<double>(delay));
    if (rank != exit_rank) return;
    if ((exit_index >= 0 && index != exit_index) || (exit_index < 0 && !first->exchange(false)) || attempt > 0) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));  // mid-task
    std::_Exit(3);
  };
}

int farm_test_signal_after() {
  const char* t = std::getenv("SEAHOP_SWEEP_TEST_SIGNAL_AFTER");
  return t ? std::atoi(t) : -1;
}

}  // namespace seahop::cli

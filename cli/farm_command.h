#pragma once
// What a command that farms its tasks (seahop/parallel/farm.h) shares: the choice of engine (threads of this
// process, or the ranks of an MPI job when started by mpirun/srun), the checks of its options, the signals
// that stop it with the journal kept, and the tests' hooks. The command keeps its own options' help texts,
// its journal and its files; `seahop sweep` is the first such command.
#include <functional>
#include <string>

#include "seahop/parallel/farm.h"

namespace seahop::cli {

struct FarmCommandOptions {
  int threads = 0;                // --threads; 0: all cores (under MPI shared by the ranks of a node)
  std::string engine = "auto";    // --engine auto|threads|mpi
  double worker_timeout_s = 30;   // --worker-timeout [s]
};

// Checks --engine, --threads and --worker-timeout, and that a launch by mpirun/srun has an MPI engine to run
// on. Throws InputError naming the option.
void check_farm_options(const FarmCommandOptions& o);

// SIGINT and SIGTERM set a flag the farm polls (farm_interrupted()): it stops handing out tasks, and the
// command ends with 128 + farm_signal(), its journal kept.
void install_farm_signal_handlers();
bool farm_interrupted();
int farm_signal();

// Runs `coordinate` on the engine the options pick: threads: coordinate(nullptr, threads of this machine) in
// this process; MPI: rank 0 runs coordinate(the other ranks, threads per rank), the other ranks work on
// `tasks`. Returns the exit code. Throws InputError for --engine mpi in a build without MPI.
int run_farm_command(const FarmCommandOptions& o, const parallel::FarmTasks& tasks,
                     const std::function<int(parallel::RemoteWorkers* remote, int threads)>& coordinate);

// Tests' hooks, empty unless the variables are set:
//   SEAHOP_SWEEP_TEST_WORKER_EXIT=RANK:INDEX  a worker of that rank (0: the local workers of the threads
//       engine or of rank 0) dies in the middle of task INDEX (-1: of its first task), the first time it runs;
//   SEAHOP_SWEEP_TEST_TASK_DELAY=SECONDS      a worker of a rank > 0 sleeps that long as each task starts
//       (a task longer than --worker-timeout).
std::function<void(int rank, int index, int attempt)> farm_test_hooks();
// SEAHOP_SWEEP_TEST_SIGNAL_AFTER=K: the coordinator sends itself SIGTERM after K tasks of this run (the path
// a real kill takes); -1 when unset.
int farm_test_signal_after();

}  // namespace seahop::cli

#pragma once
// The MPI engine of `seahop sweep` (cmd_sweep_mpi.cpp, built when MPI is found). MPI is initialised only
// here, and only when the process was started by an MPI launcher (mpirun, srun), so every other command and
// a plain `seahop sweep` never touch MPI.
#include <functional>
#include <string>
#include <vector>

#include "seahop/sweep/sweep.h"

namespace seahop::cli {

struct SweepCommandOptions {
  std::string spec, out;
  int threads = 0;            // 0: all cores (shared by the ranks on one node)
  bool resume = false;
  bool time_column = true;
  std::string engine = "auto";
  double worker_timeout_s = 30;
  std::string progress = "auto";  // --progress on|off|auto
};

// Tests: SEAHOP_SWEEP_TEST_WORKER_EXIT=RANK:INDEX makes a worker of that rank (0: the local workers of the
// threads engine or of rank 0) die in the middle of that design (-1: of its first design), the first time it is tried. Empty otherwise.
std::function<void(int index, int attempt)> test_worker_exit(int rank);

// Started by mpirun/srun (Open MPI, PMIx or PMI environment variables)?
bool launched_by_mpi();
// Is the MPI engine built in?
bool mpi_engine_available();

// Runs the sweep on MPI: rank 0 coordinates (and computes on `threads` threads of its own) through
// `coordinate(remote, threads)` (the threads engine's code with the other ranks as remote workers); the other
// ranks are workers of `threads` threads each. Returns the process exit code.
int run_sweep_mpi(const SweepCommandOptions& o, const SweepSpec& spec, const std::vector<SweepDesign>& designs,
                  const std::function<int(RemoteWorkers* remote, int threads)>& coordinate,
                  const std::function<bool()>& interrupted);

}  // namespace seahop::cli

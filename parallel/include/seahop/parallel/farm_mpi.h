#pragma once
// The MPI engine of a farm (farm.h): rank 0 coordinates (journal, files, and computing on threads of its
// own), the other ranks are workers of `threads` threads each, fed one task at a time as they free up.
//
// Built twice from one file (parallel/mpi/farm_mpi.cpp): seahop_parallel_mpi with MPI (when found), and
// seahop_parallel_no_mpi without it, where mpi_engine_available() is false. Only executables link either, so
// no library, test or the Python module carries libmpi, and nothing but a command started by mpirun/srun
// initialises MPI.
#include <functional>

#include "seahop/parallel/farm.h"

namespace seahop::parallel {

// Started by mpirun/srun (Open MPI, PMIx or PMI environment variables)?
bool launched_by_mpi();
// Is the MPI engine built in?
bool mpi_engine_available();

// The shortest worker timeout accepted: a worker sends a heartbeat every timeout/4 (at most every second)
// while it holds tasks, whatever the tasks do, so a live rank is heard several times within any timeout
// at least this long, also on a loaded machine.
constexpr double kMinWorkerTimeout = 0.5;  // [s]

struct MpiFarmOptions {
  int threads = 0;                // per rank; 0: the node's cores shared among its ranks
  double worker_timeout_s = 30;   // without a message from a rank holding tasks: its tasks are handed out again
  std::function<bool()> interrupted;
  // Rank 0, before the process ends without MPI_Finalize (a rank was lost, so MPI_Finalize would wait for it
  // forever): what must not be lost (the command's files into place).
  std::function<void()> before_exit;
};

// Runs the farm on MPI: rank 0 returns coordinate(remote, threads) (run_farm with the other ranks as
// remote workers); the other ranks work until told to stop. Returns the process exit code.
int run_farm_mpi(const FarmTasks& tasks, const MpiFarmOptions& o,
                 const std::function<int(RemoteWorkers* remote, int threads)>& coordinate);

}  // namespace seahop::parallel

// The MPI engine of a farm (farm_mpi.h): rank 0 hands tasks out one at a time as workers free up (a task's
// cost varies by 100x), collects the results and writes every file; each worker computes on its own threads.
// A worker that stops sending heartbeats (it died, or its node did) loses its tasks to the queue.
#include "seahop/parallel/farm_mpi.h"

#include <algorithm>
#include <cstdlib>
#include <stdexcept>
#include <thread>

#ifdef SEAHOP_HAVE_MPI
#include <dlfcn.h>
#define OMPI_SKIP_MPICXX 1  // the C API only: no deprecated C++ bindings
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#include <unistd.h>
#if defined(__SANITIZE_ADDRESS__)
#include <sanitizer/lsan_interface.h>
#endif

#include <chrono>
#include <cstdio>
#include <cstring>
#include <deque>
#include <map>
#include <set>
#endif

namespace seahop::parallel {

bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK", "PMI_SIZE"})
    if (std::getenv(v)) return true;
  return false;
}

#ifndef SEAHOP_HAVE_MPI

bool mpi_engine_available() { return false; }
int run_farm_mpi(const FarmTasks&, const MpiFarmOptions&, const std::function<int(RemoteWorkers*, int)>&) {
  throw std::logic_error("run_farm_mpi: this build has no MPI engine (check mpi_engine_available() first)");
}

#else

bool mpi_engine_available() { return true; }

namespace {

enum Tag { kReady = 1, kAssign = 2, kResult = 3, kHeartbeat = 4, kStop = 5 };
constexpr int kSkipFinalize = -1;  // work(): end without MPI_Finalize (a peer died)
using Clock = std::chrono::steady_clock;

// Ipopt's sequential MUMPS carries its own MPI stubs: the Fortran mpi_*_ it calls, and C MPI_Init,
// MPI_Comm_rank, MPI_Finalize, MPI_Wtime that nothing calls. Open MPI's libmpi defines only C names, so MUMPS
// keeps its stubs; this checks it before MPI starts (a build that also loaded Open MPI's Fortran library would
// send MUMPS's calls to the real MPI). The farm calls the PMPI_ names of the four C symbols both define.
void check_mumps_stubs() {
  void* ipopt = dlopen("libipopt.so.1", RTLD_NOW | RTLD_NOLOAD);
  if (!ipopt) return;
  void* own = dlsym(ipopt, "mpi_comm_rank_");
  void* global = dlsym(RTLD_DEFAULT, "mpi_comm_rank_");
  if (own && global && own != global)
    throw std::runtime_error("this seahop sends MUMPS's sequential MPI stubs (mpi_comm_rank_) to the MPI library: "
                             "do not link Open MPI's Fortran bindings");
}

// Open MPI keeps what MPI_Init and MPI_Finalize allocate until exit. Many of those blocks come from glibc
// (asprintf and the like, called by Open MPI), and LeakSanitizer's fast unwinder stops at glibc's first frame,
// which has no frame pointer: the stack then names no Open MPI library to suppress (.ci/lsan.supp). In a
// sanitizer build the allocations made inside these two calls, on this thread, are therefore not
// leak-checked; everything seahop allocates between them still is.
#if defined(__SANITIZE_ADDRESS__)
struct MpiOwnAllocations {
  MpiOwnAllocations() { __lsan_disable(); }
  ~MpiOwnAllocations() { __lsan_enable(); }
};
#else
struct MpiOwnAllocations {
  ~MpiOwnAllocations() {}  // (a guard object, not an unused variable)
};
#endif

void init_mpi() {
  const MpiOwnAllocations own;
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);  // only this thread calls MPI
}

void finalize_mpi() {
  const MpiOwnAllocations own;
  PMPI_Finalize();
}

int comm_rank() {
  int r = 0;
  PMPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}

// Rank 0's view of the other ranks.
class MpiWorkers : public RemoteWorkers {
 public:
  MpiWorkers(const FarmTasks& tasks, int size, double timeout_s) : tasks_(tasks), timeout_s_(timeout_s) {
    for (int w = 1; w < size; ++w) workers_[w] = Worker{true, Clock::now(), {}};
  }
  Event poll() override {
    if (events_.empty()) receive();
    if (events_.empty()) check_timeouts();
    if (events_.empty()) return {};
    Event e = std::move(events_.front());
    events_.pop_front();
    return e;
  }
  void assign(int w, int index) override {
    Worker& k = workers_.at(w);
    if (!k.alive) {
      lost(index, w);
      return;
    }
    k.held.insert(index);
    if (k.held.size() == 1) k.heard = Clock::now();  // the timeout counts from the first task held
    MPI_Send(&index, 1, MPI_INT, w, kAssign, MPI_COMM_WORLD);
  }
  void finish() override {
    if (finished_) return;
    finished_ = true;
    // Every worker, also those declared lost (a slow one is still waiting); non-blocking, since a dead one
    // never receives.
    // The payload says whether a worker was lost: then MPI_Finalize would wait for it forever, so every rank
    // ends without it (Open MPI's --enable-recovery lets such a job end with status 0).
    static int lost;
    lost = lost_any() ? 1 : 0;
    for (auto& [w, k] : workers_) {
      MPI_Request req;
      MPI_Isend(&lost, 1, MPI_INT, w, kStop, MPI_COMM_WORLD, &req);
      MPI_Request_free(&req);
    }
  }
  bool lost_any() const {
    for (const auto& [w, k] : workers_)
      if (!k.alive) return true;
    return false;
  }
  bool any_alive() const override {
    for (const auto& [w, k] : workers_)
      if (k.alive) return true;
    return false;
  }

 private:
  struct Worker {
    bool alive = true;
    Clock::time_point heard;
    std::set<int> held;
  };
  void lost(int index, int w) {
    Event e;
    e.kind = Event::lost;
    e.worker = w;
    e.index = index;
    events_.push_back(std::move(e));
  }
  void receive() {
    for (;;) {
      int flag = 0;
      MPI_Status st;
      MPI_Iprobe(MPI_ANY_SOURCE, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
      if (!flag) return;
      int count = 0;
      MPI_Get_count(&st, MPI_CHAR, &count);
      std::string buf(static_cast<size_t>(count), '\0');
      MPI_Recv(buf.data(), count, MPI_CHAR, st.MPI_SOURCE, st.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      auto it = workers_.find(st.MPI_SOURCE);
      if (it == workers_.end() || !it->second.alive) continue;  // declared lost: its tasks run elsewhere
      Worker& k = it->second;
      k.heard = Clock::now();
      if (st.MPI_TAG == kReady) {
        int slots = 1;
        std::memcpy(&slots, buf.data(), std::min<size_t>(sizeof slots, buf.size()));
        for (int i = 0; i < slots; ++i) events_.push_back(free_slot(st.MPI_SOURCE));
      } else if (st.MPI_TAG == kResult && buf.size() >= sizeof(int)) {  // [task index][result line]
        Event e;
        e.kind = Event::finished;
        e.worker = st.MPI_SOURCE;
        std::memcpy(&e.index, buf.data(), sizeof e.index);
        e.line = buf.substr(sizeof e.index);
        k.held.erase(e.index);
        events_.push_back(std::move(e));
        events_.push_back(free_slot(st.MPI_SOURCE));
      }
      if (!events_.empty()) return;
    }
  }
  Event free_slot(int w) {
    Event e;
    e.kind = Event::free_slot;
    e.worker = w;
    return e;
  }
  void check_timeouts() {
    const auto now = Clock::now();
    for (auto& [w, k] : workers_)
      if (k.alive && !k.held.empty() && std::chrono::duration<double>(now - k.heard).count() > timeout_s_) {
        k.alive = false;
        std::fprintf(stderr, "seahop %s: worker rank %d silent for %.0f s: its %zu %s(s) go back to the queue\n",
                     tasks_.name.c_str(), w, timeout_s_, k.held.size(), tasks_.task.c_str());
        for (int index : k.held) lost(index, w);
        k.held.clear();
      }
  }
  const FarmTasks& tasks_;
  double timeout_s_;
  bool finished_ = false;
  std::map<int, Worker> workers_;
  std::deque<Event> events_;
};

// A worker rank: tasks in, results out, a heartbeat while it holds tasks: every timeout/4, at most every
// second, from this loop, which only waits for messages and results (the tasks run on the local workers), so
// a long task never delays it.
int work(const FarmTasks& tasks, int threads, int rank, const MpiFarmOptions& o) {
  LocalWorkers pool(tasks, threads, rank);
  // A rank of thread workers holds one task more per thread than it runs, so that the next task is here when
  // one ends instead of a round trip to rank 0 away (two polls of up to 2 ms: viability's 800 short chunks
  // of the first round left rank 1 idle for a second). Worker processes take one task each.
  int slots = tasks.thread_safe ? 2 * threads : threads;
  MPI_Send(&slots, 1, MPI_INT, 0, kReady, MPI_COMM_WORLD);
  const auto period = std::chrono::duration<double>(std::min(1.0, o.worker_timeout_s / 4));
  auto beat = Clock::now();
  for (;;) {
    if (o.interrupted && o.interrupted()) std::_Exit(128 + 15);
    int flag = 0;
    MPI_Status st;
    MPI_Iprobe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st);
    if (flag) {
      int index = 0;
      MPI_Recv(&index, 1, MPI_INT, 0, st.MPI_TAG, MPI_COMM_WORLD, MPI_STATUS_IGNORE);
      if (st.MPI_TAG == kStop) return index ? kSkipFinalize : 0;  // index: a worker was lost
      pool.give(index);
      continue;
    }
    int index = -1;
    std::string line;
    if (pool.take(&index, &line)) {
      std::string msg(reinterpret_cast<const char*>(&index), sizeof index);
      msg += line;
      MPI_Send(msg.data(), static_cast<int>(msg.size()), MPI_CHAR, 0, kResult, MPI_COMM_WORLD);
      continue;
    }
    if (pool.busy() > 0 && Clock::now() - beat > period) {
      MPI_Send(nullptr, 0, MPI_CHAR, 0, kHeartbeat, MPI_COMM_WORLD);
      beat = Clock::now();
    }
    pool.wait(0.002);  // sleeps: Open MPI's blocking receive would spin a core
  }
  return 0;
}

}  // namespace

int run_farm_mpi(const FarmTasks& tasks, const MpiFarmOptions& o,
                 const std::function<int(RemoteWorkers*, int)>& coordinate) {
  check_mumps_stubs();
  init_mpi();
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  const int rank = comm_rank();
  int threads = o.threads;
  if (threads <= 0) {  // the node's cores shared among the ranks on it
    int local = 1;
    if (const char* l = std::getenv("OMPI_COMM_WORLD_LOCAL_SIZE")) local = std::max(1, std::atoi(l));
    threads = std::max(1, static_cast<int>(std::thread::hardware_concurrency()) / local);
  }
  auto end_without_finalize = [](int code) {
    std::fflush(stdout);
    std::fflush(stderr);
    std::_Exit(code);
  };
  if (rank != 0) {
    const int code = work(tasks, threads, rank, o);
    if (code == kSkipFinalize) end_without_finalize(0);
    finalize_mpi();
    return code;
  }
  MpiWorkers remote(tasks, size, o.worker_timeout_s);
  int code = 0;
  try {
    code = coordinate(&remote, threads);
  } catch (...) {
    remote.finish();  // the workers must not wait for tasks that never come
    if (remote.lost_any()) throw;  // (the exception ends the process without MPI_Finalize)
    finalize_mpi();
    throw;
  }
  if (remote.lost_any()) {
    if (o.before_exit) o.before_exit();  // the caller's exit path is not taken: the process ends here
    end_without_finalize(code);
  }
  finalize_mpi();
  return code;
}

#endif

}  // namespace seahop::parallel

#pragma once
// A farm: n independent tasks handed out one at a time to whichever worker is free, local (threads or forked
// processes of this process) or remote (the ranks of an MPI job, farm_mpi.h), each finished result journaled
// at once (journal.h), so a killed run resumes with only the missing tasks. For long tasks of uneven cost
// (a sweep's designs, a kernel round's transition maps) where a batch (batch.h) would hold every result until
// the end and lose all of them with the process.
//
// Results travel as JSON lines: the journal's lines, the bytes through a worker process's pipe and an MPI
// message are the same text (one codec: FarmCodec below). The coordinator keeps them in task order, so the
// files written from them do not depend on the engine, the number of workers or the order of completion.
//
// A local worker process that dies in the middle of a task is replaced and the task run again; a task that
// kills two workers gets the result tasks.died(index). A remote worker that falls silent loses its tasks to
// the queue.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "seahop/parallel/journal.h"

namespace seahop::parallel {

// The tasks of a farm. A result line is one JSON object as text, without a newline.
struct FarmTasks {
  int n = 0;
  std::string name = "farm";  // messages: "seahop NAME: worker process P died during TASK I", "every NAME worker ..."
  std::string task = "task";  // what a task is called in messages ("design")
  std::function<std::string(int index)> run;   // the result line of a task
  std::function<std::string(int index)> died;  // the result line of a task that killed two workers
  bool thread_safe = true;                     // false: the local workers are processes (Ipopt with MUMPS)
  // Called on the worker as a task starts, with the worker's rank (0: this process) and the number of
  // workers that died on it before (the tests' hook for a worker dying mid-task). May be empty.
  std::function<void(int rank, int index, int attempt)> on_start;
};

// The workers of one process: tasks given one at a time (give), finished ones taken back (take, non-blocking).
class LocalWorkers {
 public:
  LocalWorkers(const FarmTasks& tasks, int workers, int rank = 0);
  ~LocalWorkers();
  void give(int index);
  bool take(int* index, std::string* line);  // false if none is ready
  int busy() const;                          // tasks given and not yet taken
  void wait(double seconds);                 // until a result is ready, at most this long
  // Interrupted: the destructor leaves tasks in flight running (detached) instead of waiting for them; the
  // process is about to exit.
  void abandon() { abandon_ = true; }
  bool uses_processes() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  bool abandon_ = false;
};

// Workers elsewhere (an MPI job's other ranks): events polled by the coordinator.
class RemoteWorkers {
 public:
  struct Event {
    enum Kind { none, free_slot, finished, lost } kind = none;
    int worker = 0;
    int index = -1;    // finished: the task; lost: a task the worker held (one event per task)
    std::string line;  // finished: its result line
  };
  virtual ~RemoteWorkers() = default;
  virtual Event poll() = 0;  // non-blocking
  virtual void assign(int worker, int index) = 0;
  virtual void finish() = 0;  // no more work: tell every worker to stop
  virtual bool any_alive() const = 0;
};

struct FarmOptions {
  int threads = 1;                    // local workers (0 with remote workers: rank 0 only coordinates)
  std::function<bool()> interrupted;  // polled; true: stop handing out, return (journal kept)
  std::function<void(int done, int total, int index, const std::string& line)> on_result;  // after each journal line
};

// Runs every task not yet in the journal; returns the result lines in task order (empty for tasks not run
// when interrupted). Throws when every remote worker was lost and there are no local ones.
std::vector<std::string> run_farm(const FarmTasks& tasks, JournalFile& journal, const FarmOptions& opt,
                                  RemoteWorkers* remote = nullptr);

// A farm of typed results: Codec as for Journal<Codec> (to_json, from_json, index).
template <class Codec>
std::vector<typename Codec::Result> run_farm(const FarmTasks& tasks, Journal<Codec>& journal,
                                             const FarmOptions& opt, RemoteWorkers* remote = nullptr) {
  std::vector<typename Codec::Result> out(tasks.n);
  const std::vector<std::string> lines = run_farm(tasks, journal.file(), opt, remote);
  for (size_t i = 0; i < lines.size(); ++i)
    if (!lines[i].empty()) out[i] = Codec::from_json(nlohmann::json::parse(lines[i]));
  return out;
}

}  // namespace seahop::parallel

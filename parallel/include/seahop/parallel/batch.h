#pragma once
// A batch: n independent tasks 0..n-1, run by a number of workers, their results in task order.
//
// A worker is one thread or one process that, until none is left, claims the next unclaimed task (a shared
// counter: a long task does not hold up a static share of the others), runs it and delivers its result.
// workers = 1 runs every task in the calling thread, in order; workers is capped at n.
//
// Why results do not depend on the number of workers: a task depends only on inputs fixed before the batch
// (never on another task of the same batch or on the order of completion), writes only its own result, and
// the results are used in task order.
//
// Progress: on_done(done, n) is called on the calling thread only (never from a worker), with done rising;
// the calling thread works too, and reports after each of its tasks and while it waits for the others.
//
//   run_on_threads     threads of this process; the first exception of a task (or of on_done) stops the
//                      claiming, is rethrown once every thread is joined.
//   run_in_processes   forked worker processes; each result comes back as bytes (wire.h). A worker that
//                      dies or whose task throws loses only what it did not deliver: those tasks run again
//                      in the caller.
//
// Why processes for OCP solves, not threads: Ipopt 3.11 and Debian's MUMPS are not safe to call from several
// threads at once (MUMPS keeps Fortran state and its sequential MPI stub is global; Ipopt only became
// thread-safe in later versions, and Ipopt 3.14 still serialises MUMPS calls for that reason). Serialising
// only MUMPS would serialise the factorisations, which are most of the time. A forked worker runs on a
// copy-on-write image of the parent (the problem, the guesses): nothing is sent to it.
#include <functional>
#include <string>
#include <type_traits>
#include <vector>

#include "seahop/parallel/wire.h"

namespace seahop::parallel {

using OnDone = std::function<void(int done, int n)>;

void run_on_threads(int n, int workers, const std::function<void(int)>& task, const OnDone& on_done = {});

// run_on_threads collecting task(i)'s value into element i (R default-constructible).
template <class Task>
auto map_on_threads(int n, int workers, Task&& task, const OnDone& on_done = {}) {
  using R = std::decay_t<decltype(task(0))>;
  static_assert(!std::is_same<R, bool>::value, "vector<bool> packs bits: threads would share words");
  std::vector<R> out(n > 0 ? n : 0);
  run_on_threads(n, workers, [&](int i) { out[i] = task(i); }, on_done);
  return out;
}

// The tasks must not print or report progress when workers > 1 (they run in the children).
std::vector<std::string> run_in_processes(int n, int workers, const std::function<std::string(int)>& task,
                                          const OnDone& on_done = {});

// run_in_processes with each result sent through Codec (wire.h) and decoded in task order.
template <class Codec, class Task>
auto map_in_processes(int n, int workers, Task&& task, const OnDone& on_done = {}) {
  using R = std::decay_t<decltype(task(0))>;
  const std::vector<std::string> bytes =
      run_in_processes(n, workers, [&](int i) { return wire::encode<Codec>(task(i)); }, on_done);
  std::vector<R> out;
  out.reserve(bytes.size());
  for (const std::string& b : bytes) out.push_back(wire::decode<Codec, R>(b));
  return out;
}

}  // namespace seahop::parallel

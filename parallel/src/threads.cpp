// Batches on threads (batch.h): a shared claim counter, the calling thread one of the workers.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

#include "seahop/parallel/batch.h"

namespace seahop::parallel {

void run_on_threads(int n, int workers, const std::function<void(int)>& task, const OnDone& on_done) {
  if (n <= 0) return;
  const int w = std::max(1, std::min(workers, n));
  if (w == 1) {
    for (int i = 0; i < n; ++i) {
      task(i);
      if (on_done) on_done(i + 1, n);
    }
    return;
  }
  std::atomic<int> next{0}, finished{0};
  std::atomic<bool> stop{false};
  std::mutex mu;
  std::condition_variable changed;  // a task finished, or a helper thread left
  int helpers_running = w - 1;      // guarded by mu
  std::exception_ptr error;         // the first failure, guarded by mu
  auto fail = [&] {
    std::lock_guard<std::mutex> lock(mu);
    if (!error) error = std::current_exception();
    stop = true;
  };
  auto claim = [&] { return stop ? n : next.fetch_add(1); };
  auto helper = [&] {
    try {
      for (int i; (i = claim()) < n;) {
        task(i);
        ++finished;
        changed.notify_one();
      }
    } catch (...) {
      fail();
    }
    std::lock_guard<std::mutex> lock(mu);
    --helpers_running;
    changed.notify_one();
  };
  std::vector<std::thread> pool;
  pool.reserve(w - 1);
  for (int t = 1; t < w; ++t) pool.emplace_back(helper);
  int reported = 0;  // what the caller has seen (and told on_done): the wait below sleeps until it changes
  auto report = [&] {
    const int f = finished.load();
    if (f <= reported) return;
    reported = f;
    if (on_done && !stop) on_done(f, n);
  };
  try {
    for (int i; (i = claim()) < n;) {
      task(i);
      ++finished;
      report();
    }
    // The helpers' last tasks: report them as they finish. A notification lost between the check and the
    // wait only delays a report (the wait is bounded); the last helper's leaving is seen under the lock.
    for (;;) {
      {
        std::unique_lock<std::mutex> lock(mu);
        changed.wait_for(lock, std::chrono::milliseconds(20),
                         [&] { return helpers_running == 0 || finished.load() > reported; });
        if (helpers_running == 0) break;
      }
      report();
    }
    report();
  } catch (...) {
    fail();
  }
  for (std::thread& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace seahop::parallel

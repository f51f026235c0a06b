#pragma once
// Tasks of one round on threads, claimed from a shared counter (long tasks do not hold up a static share);
// progress is reported on the calling thread. A task must write only its own results, so that what a round
// computes does not depend on the number of workers.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace seahop::viability::detail {

// Runs task(0..n-1) on `workers` threads claiming from a shared counter, and reports each finished task on
// the calling thread (n small enough to report at the end of each task's batch).
inline void for_each_task(int n, int workers, const std::function<void(int)>& task, const std::function<void(int)>& done) {
  const int w = std::max(1, std::min(workers, n));
  if (w == 1) {
    for (int k = 0; k < n; ++k) {
      task(k);
      if (done) done(k + 1);
    }
    return;
  }
  std::atomic<int> next{0}, finished{0};
  std::atomic<bool> failed{false};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  std::vector<std::thread> threads;
  for (int t = 0; t < w; ++t)
    threads.emplace_back([&] {
      try {
        for (int k; (k = next++) < n;) {
          task(k);
          ++finished;
        }
      } catch (...) {
        std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        next = n;
        failed = true;
      }
    });
  if (done) {
    for (int reported = 0; reported < n && !failed;) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      const int f = finished.load();
      if (f > reported) done(reported = f);
    }
  }
  for (auto& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);
}

}  // namespace seahop::viability::detail

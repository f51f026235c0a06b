// run_on_threads: every task exactly once, results in task order whatever the completion order, the first
// exception rethrown after the threads are joined, progress only on the calling thread and never backwards.
#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "seahop/parallel/batch.h"

namespace seahop::parallel {
namespace {

// Uneven tasks: the order of completion differs from the order of the tasks.
void uneven(int i) { std::this_thread::sleep_for(std::chrono::microseconds(200 * ((i * 7) % 5))); }

TEST(RunOnThreads, EveryTaskExactlyOnceOnEveryWorkerCount) {
  for (int workers : {1, 2, 3, 8, 100}) {
    const int n = 57;
    std::vector<std::atomic<int>> runs(n);
    run_on_threads(n, workers, [&](int i) {
      uneven(i);
      ++runs[i];
    });
    for (int i = 0; i < n; ++i) EXPECT_EQ(runs[i].load(), 1) << "task " << i << " on " << workers << " workers";
  }
}

TEST(RunOnThreads, ResultsInTaskOrderFromSeveralThreads) {
  const auto caller = std::this_thread::get_id();
  std::atomic<int> elsewhere{0};
  const auto out = map_on_threads(40, 4, [&](int i) {
    uneven(i);
    if (std::this_thread::get_id() != caller) ++elsewhere;
    return 3 * i + 1;
  });
  ASSERT_EQ(out.size(), 40u);
  for (int i = 0; i < 40; ++i) EXPECT_EQ(out[i], 3 * i + 1);
  EXPECT_GT(elsewhere.load(), 0);  // the other threads did take tasks
}

TEST(RunOnThreads, ProgressOnTheCallingThreadRisingToN) {
  const auto caller = std::this_thread::get_id();
  for (int workers : {1, 3}) {
    std::vector<int> heard;
    run_on_threads(25, workers, uneven, [&](int done, int n) {
      EXPECT_EQ(std::this_thread::get_id(), caller);
      EXPECT_EQ(n, 25);
      heard.push_back(done);
    });
    ASSERT_FALSE(heard.empty());
    EXPECT_EQ(heard.back(), 25);
    for (size_t k = 1; k < heard.size(); ++k) EXPECT_LT(heard[k - 1], heard[k]);
    if (workers == 1) {
      EXPECT_EQ(heard.size(), 25u);  // one report per task, in order
    }
  }
}

TEST(RunOnThreads, ATaskExceptionIsRethrownAndStopsTheClaiming) {
  for (int workers : {1, 2, 4}) {
    std::atomic<int> started{0};
    try {
      run_on_threads(1000, workers, [&](int i) {
        ++started;
        uneven(i);
        if (i == 5) throw std::runtime_error("task 5 failed");
      });
      ADD_FAILURE() << "no exception on " << workers << " workers";
    } catch (const std::runtime_error& e) {
      EXPECT_STREQ(e.what(), "task 5 failed");
    }
    // After the failure at most the tasks already claimed finish: far fewer than all.
    EXPECT_LT(started.load(), 1000) << workers;
  }
}

TEST(RunOnThreads, AProgressExceptionStopsTheBatch) {
  struct Stop {};
  std::atomic<int> started{0};
  EXPECT_THROW(run_on_threads(
                   1000, 3,
                   [&](int i) {
                     ++started;
                     uneven(i);
                   },
                   [](int done, int) {
                     if (done >= 3) throw Stop{};
                   }),
               Stop);
  EXPECT_LT(started.load(), 1000);
}

TEST(RunOnThreads, NoTasksNoCalls) {
  bool called = false;
  run_on_threads(0, 4, [&](int) { called = true; }, [&](int, int) { called = true; });
  EXPECT_FALSE(called);
  EXPECT_TRUE(map_on_threads(0, 2, [](int i) { return i; }).empty());
}

}  // namespace
}  // namespace seahop::parallel

// run_in_processes: results in task order from the worker processes, progress here, and the tasks of a
// worker that dies (or whose task throws) run again in the caller; map_in_processes through a codec.
#include <unistd.h>

#include <cstring>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "seahop/parallel/batch.h"

namespace seahop::parallel {
namespace {

// What a task reports: the process that ran it and its index.
struct Ran {
  pid_t pid = 0;
  int index = -1;
  std::string note;
};

struct RanCodec {
  template <class IO, class R>
  static void fields(IO& io, R& r) {
    io.raw(r.pid);
    io.raw(r.index);
    io.str(r.note);
  }
};

Ran ran(int i) { return {::getpid(), i, "task " + std::to_string(i)}; }

TEST(RunInProcesses, ResultsInTaskOrderFromWorkersAndProgressHere) {
  const pid_t parent = ::getpid();
  const auto caller = std::this_thread::get_id();
  std::vector<int> heard;
  const int n = 9;
  const auto out = map_in_processes<RanCodec>(
      n, 2,
      [](int i) {
        ::usleep(1000 * (i % 3));  // uneven tasks: completion order differs from task order
        return ran(i);
      },
      [&](int done, int total) {
        EXPECT_EQ(std::this_thread::get_id(), caller);
        EXPECT_EQ(total, n);
        heard.push_back(done);
      });
  ASSERT_EQ(out.size(), static_cast<size_t>(n));
  for (int i = 0; i < n; ++i) {
    EXPECT_NE(out[i].pid, parent) << "task " << i << " ran in the parent";
    EXPECT_EQ(out[i].index, i);
    EXPECT_EQ(out[i].note, "task " + std::to_string(i));
  }
  std::vector<int> expect;
  for (int i = 1; i <= n; ++i) expect.push_back(i);
  EXPECT_EQ(heard, expect);
  // One worker: everything in this process.
  for (const Ran& r : map_in_processes<RanCodec>(3, 1, ran)) EXPECT_EQ(r.pid, parent);
}

// A worker killed in the middle of a task (or whose task throws) takes that task with it: the parent runs it
// itself; the worker's other tasks are taken by the other worker, and every result is there, in order.
TEST(RunInProcesses, AKilledWorkersTaskRunsAgainInTheCaller) {
  const pid_t parent = ::getpid();
  const auto out = map_in_processes<RanCodec>(8, 2, [parent](int i) {
    if (::getpid() != parent && i == 2) ::_exit(3);
    if (::getpid() != parent && i == 5) throw std::runtime_error("lost in a worker");
    return ran(i);
  });
  ASSERT_EQ(out.size(), 8u);
  for (int i = 0; i < 8; ++i) {
    EXPECT_EQ(out[i].index, i);
    if (i == 2 || i == 5) {
      EXPECT_EQ(out[i].pid, parent) << i;
    }
  }
}

TEST(RunInProcesses, RawBytesComeBackUnchanged) {
  // Bytes a text channel would mangle: NULs, newlines, every byte value.
  auto bytes = [](int i) {
    std::string s;
    for (int b = 0; b < 256; ++b) s.push_back(static_cast<char>((b + i) & 0xff));
    return s;
  };
  const auto out = run_in_processes(5, 3, bytes);
  ASSERT_EQ(out.size(), 5u);
  for (int i = 0; i < 5; ++i) EXPECT_EQ(out[i], bytes(i));
  EXPECT_TRUE(run_in_processes(0, 3, bytes).empty());
}

}  // namespace
}  // namespace seahop::parallel

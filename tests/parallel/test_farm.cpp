// The farm on local workers: every task once and the results in task order on threads and on processes; a
// resumed farm runs only what its journal lacks; a worker process killed mid-task is replaced and the task
// run again, and a task that kills two workers gets its died() result.
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>

#include <gtest/gtest.h>

#include "seahop/parallel/farm.h"

namespace seahop::parallel {
namespace {

std::string farm_journal_path(const std::string& name) {
  const std::string d = ::testing::TempDir() + "seahop_farm_" + name;
  std::system(("rm -rf " + d + " && mkdir -p " + d).c_str());
  return d + "/journal.jsonl";
}

int line_index(const nlohmann::json& j) { return j.at("index").get<int>(); }

// Task i: its square, with the process that ran it.
FarmTasks squares(int n) {
  FarmTasks t;
  t.n = n;
  t.run = [](int i) {
    ::usleep(200 * (i % 4));
    return nlohmann::json({{"index", i}, {"square", i * i}, {"pid", ::getpid()}}).dump();
  };
  t.died = [](int i) { return nlohmann::json({{"index", i}, {"died", true}}).dump(); };
  return t;
}

JournalFile open_journal(const std::string& path, int n, bool resume) {
  return JournalFile(path, {{"journal", "squares"}}, "identity", "squares", n, resume, line_index);
}

TEST(Farm, EveryTaskOnceInTaskOrderOnThreadsAndProcesses) {
  for (bool threads : {true, false}) {
    const std::string path = farm_journal_path(threads ? "threads" : "processes");
    FarmTasks t = squares(23);
    t.thread_safe = threads;
    JournalFile j = open_journal(path, t.n, false);
    FarmOptions o;
    o.threads = 3;
    std::vector<int> heard;
    o.on_result = [&](int done, int total, int index, const std::string& line) {
      EXPECT_EQ(total, 23);
      EXPECT_EQ(line_index(nlohmann::json::parse(line)), index);
      heard.push_back(done);
    };
    const auto lines = run_farm(t, j, o);
    ASSERT_EQ(lines.size(), 23u);
    for (int i = 0; i < 23; ++i) {
      const auto r = nlohmann::json::parse(lines[i]);
      EXPECT_EQ(r["index"], i);
      EXPECT_EQ(r["square"], i * i);
      EXPECT_EQ(r["pid"] != ::getpid(), !threads) << "task " << i;
    }
    ASSERT_EQ(heard.size(), 23u);
    EXPECT_EQ(heard.back(), 23);
    // The journal holds the header and each task once.
    JournalFile back = open_journal(path, t.n, true);
    EXPECT_EQ(back.done().size(), 23u);
  }
}

TEST(Farm, AResumedFarmRunsOnlyWhatTheJournalLacks) {
  const std::string path = farm_journal_path("resume");
  {
    JournalFile j = open_journal(path, 10, false);
    for (int i : {1, 4, 7}) j.append(nlohmann::json({{"index", i}, {"square", -1}}).dump());
  }
  std::atomic<int> ran{0};
  FarmTasks t = squares(10);
  const auto run = t.run;
  t.run = [&](int i) {
    EXPECT_TRUE(i != 1 && i != 4 && i != 7) << "task " << i << " was journaled";
    ++ran;
    return run(i);
  };
  JournalFile j = open_journal(path, 10, true);
  FarmOptions o;
  o.threads = 2;
  const auto lines = run_farm(t, j, o);
  EXPECT_EQ(ran.load(), 7);
  for (int i = 0; i < 10; ++i)
    EXPECT_EQ(nlohmann::json::parse(lines[i])["square"], (i == 1 || i == 4 || i == 7) ? -1 : i * i) << i;
}

TEST(Farm, AKilledWorkerProcessIsReplacedAndItsTaskRunAgain) {
  const std::string path = farm_journal_path("killed");
  FarmTasks t = squares(8);
  t.thread_safe = false;
  // Task 3 kills its first worker only; task 5 kills every worker that takes it.
  t.on_start = [](int rank, int index, int attempt) {
    EXPECT_EQ(rank, 0);
    if ((index == 3 && attempt == 0) || index == 5) ::_exit(9);
  };
  JournalFile j = open_journal(path, t.n, false);
  FarmOptions o;
  o.threads = 2;
  const auto lines = run_farm(t, j, o);
  for (int i = 0; i < 8; ++i) {
    const auto r = nlohmann::json::parse(lines[i]);
    EXPECT_EQ(r["index"], i);
    if (i == 5) {
      EXPECT_EQ(r.value("died", false), true);
    } else {
      EXPECT_EQ(r["square"], i * i) << i;
    }
  }
}

}  // namespace
}  // namespace seahop::parallel

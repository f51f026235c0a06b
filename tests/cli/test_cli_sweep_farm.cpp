// `seahop sweep` on its farm: a journal path that is a directory is named (exit 2, nothing written), a
// worker timeout too short for the workers' heartbeat is refused, and a rank whose designs take longer than
// --worker-timeout stays alive on its heartbeat (the same CSV, no rank declared silent).
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <string>

#include "cli_run.h"

namespace sweep_farm {  // (a name of its own: the unity build joins this file with test_cli_sweep.cpp)
namespace {

const AllowMpiAsRoot g_env;


const std::string kBin = SEAHOP_BIN;
const char* const kSpec = "preset: initial\nvary:\n  k: [1800, 2000, 2200]\nmetrics: [neutral_alpha_td]\n";

std::string mpirun(int n) { return "timeout -k 5 240 mpirun -n " + std::to_string(n) + " --oversubscribe "; }

TEST(CliSweepFarm, AJournalPathThatIsADirectoryIsNamed) {
  const std::string d = fresh_dir("sweep_journal_dir");
  const std::string spec = write_file(d + "/spec.yaml", kSpec);
  ASSERT_EQ(sh("mkdir -p " + d + "/out/journal.jsonl"), 0);
  for (const std::string resume : {" --resume", ""}) {
    std::string log;
    EXPECT_EQ(sh(kBin + " sweep " + spec + " --out " + d + "/out --no-time" + resume, &log), 2) << log;
    EXPECT_NE(log.find(d + "/out/journal.jsonl: expected the journal file here, found a directory"), std::string::npos)
        << log;
    EXPECT_EQ(log.find("basic_filebuf"), std::string::npos) << log;
    EXPECT_FALSE(std::ifstream(d + "/out/sweep.csv").good());
  }
}

TEST(CliSweepFarm, AWorkerTimeoutTooShortForTheHeartbeatIsRefused) {
  const std::string d = fresh_dir("sweep_short_timeout");
  const std::string spec = write_file(d + "/spec.yaml", kSpec);
  std::string log;
  EXPECT_EQ(sh(kBin + " sweep " + spec + " --out " + d + "/out --worker-timeout 0.1", &log), 2) << log;
  EXPECT_NE(log.find("--worker-timeout 0.1: expected at least 0.5 s"), std::string::npos) << log;
  EXPECT_FALSE(std::ifstream(d + "/out/journal.jsonl").good());  // refused before anything is written
}

TEST(CliSweepFarm, ARankBusierThanTheWorkerTimeoutStaysAliveOnItsHeartbeat) {
  if (!have_mpirun()) GTEST_SKIP() << "mpirun not installed";
  const std::string d = fresh_dir("sweep_heartbeat");
  const std::string spec = write_file(d + "/spec.yaml", kSpec);
  std::string log;
  ASSERT_EQ(sh(kBin + " sweep " + spec + " --out " + d + "/ref --no-time --threads 1", &log), 0) << log;
  // Each design of rank 1 takes 2.5 s, three times the timeout: only its heartbeat tells rank 0 it lives.
  ASSERT_EQ(sh("SEAHOP_SWEEP_TEST_TASK_DELAY=2.5 " + mpirun(2) + kBin + " sweep " + spec + " --out " + d +
                   "/m2 --no-time --threads 1 --worker-timeout 0.8",
               &log),
            0)
      << log;
  EXPECT_EQ(log.find("silent"), std::string::npos) << log;
  EXPECT_EQ(slurp(d + "/m2/sweep.csv"), slurp(d + "/ref/sweep.csv"));
}

}  // namespace
}  // namespace sweep_farm

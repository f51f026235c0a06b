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

struct Env {
  Env() {
    // Open MPI refuses to start as root without these; the tests may run as root in containers.
    setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
    setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
  }
} const g_env;

int sh(const std::string& cmd, std::string* out = nullptr) {
  static int n = 0;
  const std::string log = ::testing::TempDir() + "seahop_farm_sh_" + std::to_string(::getpid()) + "_" + std::to_string(++n);
  const int st = std::system(("(" + cmd + ") >" + log + " 2>&1").c_str());
  if (out) *out = slurp(log);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

const std::string kBin = SEAHOP_BIN;
const char* const kSpec = "preset: initial\nvary:\n  k: [1800, 2000, 2200]\nmetrics: [neutral_alpha_td]\n";

bool have_mpirun() { return sh("command -v mpirun") == 0; }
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

// `seahop viability` on its farm: the same viability.json from 1 and 2 threads and from mpirun -n 2, a run
// killed in its first round resumed to the same file (a SIGTERM, and a process that dies mid-chunk), an MPI
// worker rank lost mid-chunk survived, a journal of another problem refused (another target resumes only
// where it leaves the transitions), no journal left by a run without files, and the farm's options checked
// as for `seahop sweep`.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include <CLI/CLI.hpp>

#include "app.h"
#include "cli_run.h"
#include "../support/sanitizer_pass.h"
#include "seahop/base/errors.h"

namespace viability_farm {  // (a name of its own: the unity build joins this file with the other CLI tests)
namespace {

const AllowMpiAsRoot g_env;


const std::string kBin = SEAHOP_BIN;
// 9 x 9 states and 8 angles: 648 (state, angle) pairs, 11 chunks of the first round.
const std::string kProblem =
    " viability --grid 9x9 --alpha 90:118:8 --family-grid 4x4 --terrain 0.1 --terrain-grid 5 --progress off";

std::string mpirun(int n) { return "timeout -k 5 240 mpirun -n " + std::to_string(n) + " --oversubscribe "; }

// viability.json without what says when and how it was run.
std::string result(const std::string& dir) {
  nlohmann::json j = nlohmann::json::parse(slurp(dir + "/viability.json"));
  for (const char* k : {"seahop_version", "git_commit", "command_line", "time_s"}) j.erase(k);
  return j.dump();
}

std::string run(const std::string& prefix, const std::string& dir, const std::string& extra, std::string* log = nullptr) {
  std::string l;
  const int code = sh(prefix + kBin + kProblem + " --out " + dir + " " + extra, &l);
  if (log) *log = l;
  EXPECT_EQ(code, 0) << l;
  return code == 0 ? result(dir) : std::string();
}

TEST(CliViabilityFarm, OneResultFromThreadsOneAndTwoAndMpirunTwo) {
  const std::string d = fresh_dir("vfarm_engines");
  const std::string ref = run("", d + "/t1", "--threads 1");
  ASSERT_FALSE(ref.empty());
  EXPECT_EQ(run("", d + "/t2", "--threads 2"), ref);
  EXPECT_EQ(run("", d + "/e2", "--engine threads --threads 2"), ref);
  // The journal: a header and one line per chunk of 64 (state, angle) pairs.
  std::ifstream journal(d + "/t2/journal.jsonl");
  int lines = 0;
  for (std::string line; std::getline(journal, line);) ++lines;
  EXPECT_EQ(lines, 1 + (81 * 8 + 63) / 64);
  if (!have_mpirun()) GTEST_SKIP() << "mpirun not installed";
  std::string log;
  EXPECT_EQ(run(mpirun(2), d + "/m2", "--threads 1", &log), ref);
  EXPECT_NE(log.find("of them in the first round on the farm"), std::string::npos) << log;
}

TEST(CliViabilityFarm, MpiWorkerRankThatDiesMidChunkIsSurvived) {
  if (!have_mpirun()) GTEST_SKIP() << "mpirun not installed";
  const std::string d = fresh_dir("vfarm_rankdies");
  const std::string ref = run("", d + "/ref", "--threads 1");
  ASSERT_FALSE(ref.empty());
  // Open MPI keeps the job alive after a rank dies only with --enable-recovery; rank 0 notices the missing
  // heartbeats and hands the chunk to another worker.
  std::string log;
  EXPECT_EQ(run("SEAHOP_SWEEP_TEST_WORKER_EXIT=1:-1 " + mpirun(3) + "--enable-recovery ", d + "/m3",
                "--threads 1 --worker-timeout 2", &log),
            ref);
  EXPECT_NE(log.find("worker rank 1 silent"), std::string::npos) << log;
}

TEST(CliViabilityFarm, KilledRunResumesToTheSameResult) {
  SEAHOP_SKIP_IN_SANITIZER_PASS("a killed run and its resume; the journal and the resume run in "
                                "Farm.AResumedFarmRunsOnlyWhatTheJournalLacks and Journal.* (tests/parallel)");
  const std::string d = fresh_dir("vfarm_resume");
  const std::string ref = run("", d + "/ref", "--threads 1");
  ASSERT_FALSE(ref.empty());
  const std::string out = d + "/run";
  // SIGTERM after 3 chunks: the journal keeps them, no viability.json is written.
  std::string log;
  EXPECT_EQ(sh("SEAHOP_SWEEP_TEST_SIGNAL_AFTER=3 " + kBin + kProblem + " --out " + out + " --threads 1", &log), 128 + 15)
      << log;
  EXPECT_NE(log.find("--resume"), std::string::npos) << log;
  EXPECT_FALSE(std::ifstream(out + "/viability.json").good());
  // Without --resume the journal is not overwritten.
  EXPECT_EQ(sh(kBin + kProblem + " --out " + out, &log), 2);
  EXPECT_NE(log.find("journal.jsonl"), std::string::npos) << log;
  // A torn last line (killed while writing) is dropped and that chunk runs again.
  std::ofstream(out + "/journal.jsonl", std::ios::app) << "{\"index\":7,\"pai";
  EXPECT_EQ(run("", out, "--threads 2 --resume", &log), ref);
  EXPECT_NE(log.find("resuming: 3 of 11 chunks"), std::string::npos) << log;
  // A finished run resumes evaluating nothing of the first round, to the same file.
  EXPECT_EQ(run("", out, "--resume --threads 1"), ref);
  // A process that dies in the middle of chunk 5 (no signal handler runs) resumes the same way.
  const std::string died = d + "/died";
  EXPECT_EQ(sh("SEAHOP_SWEEP_TEST_WORKER_EXIT=0:5 " + kBin + kProblem + " --out " + died + " --threads 1", &log), 3) << log;
  EXPECT_FALSE(std::ifstream(died + "/viability.json").good());
  EXPECT_EQ(run("", died, "--threads 2 --resume"), ref);
  // Another problem does not resume from this journal.
  EXPECT_EQ(sh(kBin + kProblem + " --spring-limit off --out " + out + " --resume", &log), 2);
  EXPECT_NE(log.find("--resume needs the same problem"), std::string::npos) << log;
  if (!have_mpirun()) GTEST_SKIP() << "mpirun not installed";
  const std::string m = d + "/mpi";
  EXPECT_NE(sh("SEAHOP_SWEEP_TEST_SIGNAL_AFTER=3 " + mpirun(2) + kBin + kProblem + " --out " + m + " --threads 1", &log), 0);
  EXPECT_NE(log.find("interrupted"), std::string::npos) << log;
  EXPECT_FALSE(std::ifstream(m + "/viability.json").good());
  EXPECT_EQ(run(mpirun(2), m, "--threads 1 --resume", &log), ref);
  EXPECT_NE(log.find("resuming"), std::string::npos) << log;
}

TEST(CliViabilityFarm, FarmOptionsAreCheckedAsForTheSweep) {
  const std::string d = fresh_dir("vfarm_bad");
  struct Case {
    std::string args, names;
  };
  const Case cases[] = {
      {"--engine cluster", "--engine 'cluster'"},
      {"--worker-timeout 0.1", "--worker-timeout 0.1: expected at least 0.5 s"},
      {"--threads -1", "--threads"},
  };
  for (const Case& c : cases) {
    std::string log;
    EXPECT_EQ(sh(kBin + kProblem + " " + c.args + " --out " + d + "/out", &log), 2) << c.args << "\n" << log;
    EXPECT_NE(log.find(c.names), std::string::npos) << c.args << ": " << log;
    EXPECT_FALSE(std::ifstream(d + "/out/journal.jsonl").good()) << c.args;  // refused before anything is written
  }
}

// The capture target does not change a transition where the family's start times are given, so another
// target resumes the journal (to the result of a fresh run with it); without --t0-range the target apex sets
// the start times, and the journal is another problem's.
TEST(CliViabilityFarm, AnotherTargetResumesOnlyWhereItLeavesTheTransitions) {
  SEAHOP_SKIP_IN_SANITIZER_PASS("a second kernel over one journal; the resume runs in "
                                "Farm.AResumedFarmRunsOnlyWhatTheJournalLacks (tests/parallel)");
  const std::string d = fresh_dir("vfarm_target");
  const std::string t0 = " --t0-range 0,0.2", target = " --target 1.2,0.8";
  ASSERT_FALSE(run("", d + "/a", "--threads 1" + t0).empty());
  std::string log;
  const std::string resumed = run("", d + "/a", "--threads 2 --resume" + t0 + target, &log);
  EXPECT_NE(log.find("resuming: 11 of 11 chunks"), std::string::npos) << log;
  EXPECT_EQ(resumed, run("", d + "/fresh", "--threads 1" + t0 + target));
  ASSERT_FALSE(run("", d + "/b", "--threads 1").empty());
  EXPECT_EQ(sh(kBin + kProblem + " --out " + d + "/b --resume" + target, &log), 2);
  EXPECT_NE(log.find("--resume needs the same problem"), std::string::npos) << log;
}

// In-process without files (the Python module without out=): the journal goes to a folder of its own and is
// removed, so nothing appears under --out, a second run does not meet a journal, and --resume has nothing.
TEST(CliViabilityFarm, ARunWithoutFilesLeavesNoJournal) {
  const std::string d = fresh_dir("vfarm_nofiles") + "/out";
  std::vector<std::string> args{"viability", "--grid", "5x5", "--alpha", "90:118:4", "--family-grid", "3x3",
                                "--terrain-grid", "3", "--progress", "off", "--threads", "2", "--out", d};
  nlohmann::json first;
  for (int k = 0; k < 2; ++k) {
    seahop::cli::OutputSession session(/*write_files=*/false);
    const auto app = seahop::cli::make_app();
    seahop::cli::run_command(*app, args, session);
    ASSERT_TRUE(session.has_result());
    nlohmann::json j = session.result();
    j.erase("time_s");
    if (k == 0) first = j;
    else EXPECT_EQ(j.dump(), first.dump());
    EXPECT_FALSE(std::ifstream(d + "/journal.jsonl").good());
  }
  EXPECT_EQ(first["counts"]["nodes"], 25);
  args.push_back("--resume");
  seahop::cli::OutputSession session(/*write_files=*/false);
  const auto app = seahop::cli::make_app();
  EXPECT_THROW(seahop::cli::run_command(*app, args, session), seahop::InputError);
}

}  // namespace
}  // namespace viability_farm

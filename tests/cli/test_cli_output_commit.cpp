// The commit of an output folder is one rename (cli/folder_swap.h): a run killed at any step of it leaves
// the folder wholly old or wholly new, and the next run removes what the killed one left beside it.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <map>

#include "cli_run.h"
#include "folder_swap.h"
#include "output_session.h"

namespace fs = std::filesystem;
using seahop::cli::OutputSession;

namespace {

// Every file below `d` (relative path -> content).
std::map<std::string, std::string> files_below(const fs::path& d) {
  std::map<std::string, std::string> t;
  for (const auto& e : fs::recursive_directory_iterator(d))
    if (e.is_regular_file()) t[e.path().lexically_relative(d).generic_string()] = slurp(e.path().string());
  return t;
}

std::vector<std::string> listing(const fs::path& d) {
  std::vector<std::string> n;
  for (const auto& e : fs::directory_iterator(d)) n.push_back(e.path().filename().string());
  std::sort(n.begin(), n.end());
  return n;
}

// The new outputs of one run: two files written (one below a sub-folder), one retired.
void stage_new_outputs(OutputSession& s, const fs::path& out) {
  s.stage(out.string(), "a.json", "new a");
  s.stage(out.string(), "sub/c.csv", "new c");
  s.retire(out.string(), "b.svg");
}

// Runs the commit in a child process that ends (like a kill) at `step`; returns its exit code.
int commit_aborted_at(const fs::path& out, const std::string& step) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setenv("SEAHOP_TEST_COMMIT_ABORT_AT", step.c_str(), 1);
    OutputSession s;
    stage_new_outputs(s, out);
    s.commit();
    ::_exit(0);
  }
  int status = 0;
  ::waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace

TEST(OutputCommit, AFolderIsWhollyOldOrWhollyNewAfterAKillAtEveryStep) {
  const std::map<std::string, std::string> old_tree{
      {"a.json", "old a"}, {"b.svg", "old b"}, {"keep.txt", "not ours"}, {"sub/c.csv", "old c"}, {"sub/d.csv", "old d"}};
  const std::map<std::string, std::string> new_tree{
      {"a.json", "new a"}, {"keep.txt", "not ours"}, {"sub/c.csv", "new c"}, {"sub/d.csv", "old d"}};
  for (const std::string step : {"before_fill", "before_swap", "before_cleanup"}) {
    const fs::path root = fresh_dir("commit_" + step), out = root / "out";
    for (const auto& [name, text] : old_tree) {
      fs::create_directories((out / name).parent_path());
      write_file((out / name).string(), text);
    }
    EXPECT_EQ(commit_aborted_at(out, step), seahop::cli::folder_swap::kAbortExitCode) << step;
    EXPECT_EQ(files_below(out), step == "before_cleanup" ? new_tree : old_tree) << step;
    EXPECT_EQ(listing(root).size(), 2u) << step;  // the killed run's staging folder is still there
    // The next run removes it, then commits as usual.
    {
      OutputSession s;
      stage_new_outputs(s, out);
      s.commit();
    }
    EXPECT_EQ(files_below(out), new_tree) << step;
    EXPECT_EQ(listing(root), std::vector<std::string>{"out"}) << step;
  }
}

TEST(OutputCommit, AKillBeforeTheFirstCommitLeavesNoFolder) {
  for (const std::string step : {"before_fill", "before_swap"}) {
    const fs::path root = fresh_dir("commit_new_" + step);
    EXPECT_EQ(commit_aborted_at(root / "out", step), seahop::cli::folder_swap::kAbortExitCode);
    EXPECT_FALSE(fs::exists(root / "out")) << step;
    {
      OutputSession s;
      s.stage((root / "out").string(), "a.json", "new a");
      s.commit();
    }
    EXPECT_EQ(listing(root), std::vector<std::string>{"out"}) << step;
    EXPECT_EQ(listing(root / "out"), std::vector<std::string>{"a.json"}) << step;
  }
}

TEST(OutputCommit, OnlyStagingFoldersOfEndedProcessesAreRemoved) {
  const fs::path root = fresh_dir("commit_stale");
  const pid_t ended = ::fork();
  if (ended == 0) ::_exit(0);
  ::waitpid(ended, nullptr, 0);  // reaped: no process has this PID now
  const std::string dead = ".out.staging-" + std::to_string(ended) + "-1";
  const std::string alive = ".out.staging-" + std::to_string(::getppid()) + "-1";  // a running process
  fs::create_directories(root / dead / "deep");
  write_file((root / dead / "deep" / "region.json").string(), "{\"trunc");
  fs::create_directories(root / alive);
  fs::create_directories(root / "out" / (".staging-" + std::to_string(ended) + "-2"));  // inside the folder too
  fs::create_directories(root / (".other.staging-" + std::to_string(ended) + "-3"));     // another folder's
  {
    OutputSession s;
    s.stage((root / "out").string(), "a.json", "a");
    s.commit();
  }
  std::vector<std::string> kept{alive, ".other.staging-" + std::to_string(ended) + "-3", "out"};
  std::sort(kept.begin(), kept.end());
  EXPECT_EQ(listing(root), kept);
  EXPECT_EQ(listing(root / "out"), std::vector<std::string>{"a.json"});
}

// A folder inside another written by the same run goes with the outer folder's one swap; the working
// directory, a shared folder and the folder of a file named by its path are never swapped away: their files
// are moved in one by one.
TEST(OutputCommit, NestedFoldersAndTheWorkingDirectory) {
  const fs::path root = fresh_dir("commit_nested");
  write_file((root / "keep.txt").string(), "x");
  {
    OutputSession s;
    s.stage((root / "out" / "traj").string(), "v0.csv", "v0");  // staged first
    s.stage((root / "out").string(), "boundary.json", "b");
    s.commit();
  }
  EXPECT_EQ(files_below(root / "out"), (std::map<std::string, std::string>{{"boundary.json", "b"}, {"traj/v0.csv", "v0"}}));
  EXPECT_EQ(listing(root), (std::vector<std::string>{"keep.txt", "out"}));

  // A file the user named by its path, and a folder shared with others (sticky, as /tmp): the file is moved
  // in, the folder itself stays (same inode); an output folder of its own is replaced by the new one.
  auto inode = [](const fs::path& p) {
    struct stat st {};
    ::stat(p.c_str(), &st);
    return st.st_ino;
  };
  const auto out_before = inode(root / "out"), root_before = inode(root);
  fs::create_directories(root / "shared");
  fs::permissions(root / "shared", fs::perms::sticky_bit, fs::perm_options::add);
  const auto shared_before = inode(root / "shared");
  {
    OutputSession s;
    s.stage((root / "out").string(), "boundary.json", "b2");
    s.stage_file((root / "stance.csv").string(), "s");
    s.stage((root / "shared").string(), "x.json", "x");
    s.commit();
  }
  EXPECT_NE(inode(root / "out"), out_before);
  EXPECT_EQ(inode(root), root_before);
  EXPECT_EQ(inode(root / "shared"), shared_before);
  EXPECT_EQ(files_below(root / "out"), (std::map<std::string, std::string>{{"boundary.json", "b2"}, {"traj/v0.csv", "v0"}}));
  EXPECT_EQ(slurp((root / "stance.csv").string()), "s");
  EXPECT_EQ(listing(root / "shared"), std::vector<std::string>{"x.json"});
  fs::remove_all(root / "shared");
  fs::remove(root / "stance.csv");

  const fs::path cwd = fs::current_path();
  fs::current_path(root);
  {
    OutputSession s;
    s.stage(".", "trajectory.csv", "t");
    s.commit();
  }
  EXPECT_TRUE(fs::equivalent(fs::current_path(), root));  // still the same folder, not a new one
  fs::current_path(cwd);
  EXPECT_EQ(listing(root), (std::vector<std::string>{"keep.txt", "out", "trajectory.csv"}));
}

// The same through the command: a reach run killed at each step of its commit leaves the earlier 5x5
// outputs byte for byte, or the 7x7 ones whole; the next run cleans up.
TEST(OutputCommit, ReachKilledDuringItsCommit) {
  const fs::path root = fresh_dir("commit_reach");
  const std::string out = (root / "initial").string();
  const std::string args = "reach --preset initial --method sample --motion accel --threads 1 --out " + out;
  ASSERT_EQ(run_seahop(args + " --grid 5x5").code, 0);
  auto old_tree = files_below(out);
  ASSERT_EQ(old_tree.size(), 2u);
  for (const std::string step : {"before_fill", "before_swap", "before_cleanup"}) {
    const CliResult r = run_seahop(args + " --grid 7x7", "SEAHOP_TEST_COMMIT_ABORT_AT=" + step + " ");
    EXPECT_EQ(r.code, seahop::cli::folder_swap::kAbortExitCode) << step << r.err;
    const auto now = files_below(out);
    if (step == "before_cleanup") {
      ASSERT_EQ(now.size(), 2u);
      EXPECT_NE(now.at("region.json").find("\"n_t0\": 7"), std::string::npos);
      EXPECT_NE(now.at("region.svg"), old_tree.at("region.svg"));
    } else {
      EXPECT_EQ(now, old_tree) << step;
    }
    ASSERT_EQ(run_seahop(args + " --grid 5x5").code, 0);  // back to the old outputs, debris removed
    EXPECT_EQ(listing(root), std::vector<std::string>{"initial"}) << step;
    old_tree = files_below(out);
    EXPECT_NE(old_tree.at("region.json").find("\"n_t0\": 5"), std::string::npos);
  }
}

// A command's outputs appear all together or not at all (cli/output_session.h): a failed run leaves the
// earlier outputs whole, creates no folder and leaves no staging folder; the message names the path.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "cli_run.h"
#include "output_session.h"

namespace fs = std::filesystem;

namespace {

std::vector<std::string> names(const fs::path& d) {
  std::vector<std::string> n;
  for (const auto& e : fs::directory_iterator(d)) n.push_back(e.path().filename().string());
  std::sort(n.begin(), n.end());
  return n;
}

}  // namespace

TEST(CliOutput, FailedWriteKeepsEarlierOutputsWhole) {
  // Either file blocked: the other one keeps its earlier content (the command writes the picture first).
  for (const std::string blocked : {"region.svg", "region.json"}) {
    const fs::path root = fresh_dir("output_reach_" + blocked);
    const std::string out = (root / "initial").string();
    const std::string other = blocked == "region.svg" ? "region.json" : "region.svg";
    const std::string args = "reach --preset initial --method sample --motion accel --threads 1 --out " + out;
    ASSERT_EQ(run_seahop(args + " --grid 5x5").code, 0);
    const std::string other_before = slurp(out + "/" + other);
    ASSERT_FALSE(other_before.empty());
    fs::remove(out + "/" + blocked);
    fs::create_directories(out + "/" + blocked + "/keep");  // a folder is in the way
    const CliResult r = run_seahop(args + " --grid 7x7");
    EXPECT_EQ(r.code, 2) << r.err;
    EXPECT_NE(r.err.find(out + "/" + blocked), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find("wrote"), std::string::npos) << r.err;  // nothing said about files never written
    EXPECT_EQ(slurp(out + "/" + other), other_before) << blocked;  // not the 7x7 result
    EXPECT_EQ(names(root), std::vector<std::string>{"initial"});  // no staging folder left
    EXPECT_EQ(names(out), (std::vector<std::string>{"region.json", "region.svg"}));
    // Once the way is clear, the same command writes both.
    fs::remove_all(out + "/" + blocked);
    ASSERT_EQ(run_seahop(args + " --grid 7x7").code, 0);
    EXPECT_NE(slurp(out + "/region.json").find("\"n_t0\": 7"), std::string::npos);
    EXPECT_NE(slurp(out + "/" + other), other_before);
    EXPECT_EQ(names(root), std::vector<std::string>{"initial"});
  }
}

TEST(CliOutput, ReachOcpBelowAFileFailsBeforeAnyWorkAndCreatesNothing) {
  const fs::path root = fresh_dir("output_ocp");
  write_file(root / "file", "x");
  const std::string out = (root / "file" / "sub").string();
  const CliResult r = run_seahop("reach --method ocp --points 6 --intervals 8 --out " + out);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find(out), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("is a file"), std::string::npos) << r.err;
  EXPECT_EQ(names(root), std::vector<std::string>{"file"});
}

TEST(CliOutput, BadInputAfterTheOutputFolderWasNamedCreatesNoFolder) {
  const fs::path root = fresh_dir("output_bad");
  const CliResult r =
      run_seahop("reach --method ocp --limits nope --out " + (root / "new" / "deeper").string());
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--limits"), std::string::npos) << r.err;
  EXPECT_TRUE(names(root).empty());
}

TEST(OutputSession, CommitIsAllOrNothingAcrossFolders) {
  using seahop::cli::OutputSession;
  const fs::path root = fresh_dir("output_session");
  fs::create_directories(root / "old");
  write_file(root / "old" / "a.json", "old a");
  fs::create_directories(root / "old" / "b.svg");  // in the way
  {
    OutputSession s;
    s.stage((root / "new" / "deep").string(), "x.csv", "x");  // a folder that does not exist yet
    s.stage((root / "old").string(), "a.json", "new a");
    s.stage((root / "old").string(), "b.svg", "new b");
    try {
      s.commit();
      FAIL() << "commit succeeded";
    } catch (const seahop::cli::OutputError& e) {
      EXPECT_NE(std::string(e.what()).find((root / "old" / "b.svg").string()), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(slurp((root / "old" / "a.json").string()), "old a");  // restored
  EXPECT_EQ(names(root), std::vector<std::string>{"old"});       // "new" removed again, no staging left
  EXPECT_EQ(names(root / "old"), (std::vector<std::string>{"a.json", "b.svg"}));

  fs::remove_all(root / "old" / "b.svg");
  {
    OutputSession s;
    s.stage((root / "new" / "deep").string(), "x.csv", "x");
    s.stage((root / "old").string(), "a.json", "new a");
    s.stage((root / "old").string(), "a.json", "newer a");  // written twice: the last one counts
    s.commit();
  }
  EXPECT_EQ(slurp((root / "old" / "a.json").string()), "newer a");
  EXPECT_EQ(slurp((root / "new" / "deep" / "x.csv").string()), "x");
  EXPECT_EQ(names(root), (std::vector<std::string>{"new", "old"}));
  EXPECT_EQ(names(root / "new"), std::vector<std::string>{"deep"});
}

TEST(OutputSession, AnUncommittedSessionLeavesNothing) {
  const fs::path root = fresh_dir("output_discard");
  {
    seahop::cli::OutputSession s;
    s.stage((root / "a" / "b").string(), "x.json", "{}");
    EXPECT_FALSE(fs::exists(root / "a" / "b"));  // staged next to it, not in it
  }  // the command threw: the session is dropped
  EXPECT_TRUE(names(root).empty());
  {
    seahop::cli::OutputSession s(/*write_files=*/false);
    s.stage((root / "c").string(), "x.json", "{}");
    s.commit();
  }
  EXPECT_TRUE(names(root).empty());
}

// retire(): an earlier output that the new ones contradict (sysid fit's fitted.yaml after a fit that did not
// converge) goes with the commit, all or nothing.
TEST(OutputSession, RetiredFileGoesWithTheCommitAndComesBackOnFailure) {
  using seahop::cli::OutputSession;
  const fs::path root = fresh_dir("output_retire");
  write_file(root / "fitted.yaml", "old fit");
  write_file(root / "fit.json", "old json");
  fs::create_directories(root / "fit.svg");  // in the way: this commit fails
  {
    OutputSession s;
    s.stage(root.string(), "fit.json", "new json");
    s.retire(root.string(), "fitted.yaml");
    s.stage(root.string(), "fit.svg", "new svg");
    EXPECT_THROW(s.commit(), seahop::cli::OutputError);
  }
  EXPECT_EQ(slurp((root / "fitted.yaml").string()), "old fit");  // put back with the rest
  EXPECT_EQ(slurp((root / "fit.json").string()), "old json");
  EXPECT_EQ(names(root), (std::vector<std::string>{"fit.json", "fit.svg", "fitted.yaml"}));

  fs::remove_all(root / "fit.svg");
  {
    OutputSession s;
    s.stage(root.string(), "fit.json", "new json");
    s.retire(root.string(), "fitted.yaml");
    s.retire(root.string(), "never_written.yaml");  // nothing there: nothing to do
    s.commit();
  }
  EXPECT_EQ(slurp((root / "fit.json").string()), "new json");
  EXPECT_EQ(names(root), std::vector<std::string>{"fit.json"});

  {
    OutputSession s;  // retired, then written after all: the new file stands
    s.retire(root.string(), "fitted.yaml");
    s.stage(root.string(), "fitted.yaml", "new fit");
    s.commit();
  }
  EXPECT_EQ(slurp((root / "fitted.yaml").string()), "new fit");
}

// The same through the command: a fit that stops short of convergence removes the earlier fitted.yaml (a chain
// must not run on it beside a fit.json that says no_convergence), and says so.
TEST(CliOutput, UnconvergedFitRetiresTheEarlierFittedYaml) {
  const fs::path root = fresh_dir("output_fit");
  const std::string d = root.string();
  ASSERT_EQ(run_seahop("sysid simulate --drops 2 --added-masses 0,1.5 --duration 1.5 --seed 3 --out " + d + "/drops").code, 0);
  ASSERT_EQ(run_seahop("sysid fit " + d + "/drops/manifest.yaml --out " + d + "/fit").code, 0);
  ASSERT_EQ(names(root / "fit"), (std::vector<std::string>{"fit.json", "fit.svg", "fitted.yaml"}));
  const CliResult r = run_seahop("sysid fit " + d + "/drops/manifest.yaml --max-iterations 1 --out " + d + "/fit");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("fitted.yaml not written: fit status no_convergence"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("fitted.yaml and"), std::string::npos) << r.err;
  EXPECT_EQ(names(root / "fit"), (std::vector<std::string>{"fit.json", "fit.svg"}));
  EXPECT_NE(slurp(d + "/fit/fit.json").find("\"status\": \"no_convergence\""), std::string::npos);
}

// `--out ''` names no folder: refused before any work (exit 2, the option named), and nothing is written
// into the working directory, where the bare file names would otherwise land.
TEST(CliOutput, EmptyOutFolderIsRefusedAndWritesNothing) {
  const fs::path cwd = fresh_dir("output_empty");
  const std::string manifest = kData + "/sysid/manifest_malformed.yaml";  // never read: the option fails first
  for (const std::string& cmd : std::vector<std::string>{
           "hopper-b step --duration 0.05", "hopper-b bode --points 5", "hopper-b limits", "reach --grid 5x5",
        "reach --method ocp --points 6", "precompression --values 0 --grid 5x5", "run --preset new --steps 1",
        "symmetry --grid 3x3 --samples 3", "sysid simulate --drops 1", "sysid fit " + manifest,
        "deadbeat --target 1.0,0.7", "viability"}) {
    const CliResult r = run_seahop(cmd + " --out ''", "cd " + cwd.string() + " && ");
    EXPECT_EQ(r.code, 2) << cmd << "\n" << r.err;
    EXPECT_NE(r.err.find("--out: empty: expected a folder name"), std::string::npos) << cmd << "\n" << r.err;
    EXPECT_EQ(r.err.find("wrote"), std::string::npos) << cmd << "\n" << r.err;
    EXPECT_TRUE(r.out.empty()) << cmd << "\n" << r.out;
    EXPECT_TRUE(names(cwd).empty()) << cmd;
  }
}

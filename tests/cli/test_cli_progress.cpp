// Every long-running command shows one updating progress line on stderr with --progress on (stage,
// done/total ending at total, elapsed, ETA, rewritten in place), none with --progress off, and its stdout is
// the same either way: with --json exactly the JSON it writes.
#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_run.h"

namespace {


struct Case {
  std::string name, args, json_file, final_stage;  // final_stage: "STAGE N/N" the last redraw shows
};

void expect_progress(const Case& c) {
  SCOPED_TRACE(c.name);
  const std::string dir = out_dir("progress_" + c.name);
  const CliResult on = run_seahop(c.args + " --out " + dir + " --json --progress on");
  ASSERT_EQ(on.code, 0) << on.err;
  EXPECT_NE(on.err.find(c.final_stage), std::string::npos) << on.err;
  EXPECT_NE(on.err.find("ETA"), std::string::npos) << on.err;
  EXPECT_NE(on.err.find('\r'), std::string::npos);  // rewritten in place
  const auto written_on = nlohmann::json::parse(slurp(dir + "/" + c.json_file));
  EXPECT_EQ(nlohmann::json::parse(on.out), written_on);  // stdout: the JSON and nothing else

  const CliResult off = run_seahop(c.args + " --out " + dir + " --json --progress off");
  ASSERT_EQ(off.code, 0) << off.err;
  EXPECT_EQ(off.err.find("ETA"), std::string::npos) << off.err;
  EXPECT_EQ(nlohmann::json::parse(off.out), nlohmann::json::parse(slurp(dir + "/" + c.json_file)));
  // Not a terminal: auto is off.
  const CliResult autom = run_seahop(c.args + " --out " + dir + " --json");
  EXPECT_EQ(autom.err.find("ETA"), std::string::npos) << autom.err;
  EXPECT_EQ(run_seahop(c.args + " --out " + dir + " --progress sometimes").code, 2);
}

TEST(CliProgress, SampledReach) {
  expect_progress({"reach", "reach --grid 9x9 --motion all --threads 2", "region.json", "hulls 6/6"});
  // The sampling stage counts every class's nodes, from the calling thread only: it ends at 3 x 81.
  const CliResult r = run_seahop("reach --grid 9x9 --motion all --threads 2 --out " + out_dir("progress_reach2") + " --progress on");
  EXPECT_NE(r.err.find("sampling 243/243"), std::string::npos) << r.err;
}

TEST(CliProgress, Precompression) {
  expect_progress({"precompression", "precompression --values 0,0.04 --grid 5x5", "precompression.json", "families 6/6"});
}

TEST(CliProgress, Deadbeat) {
  expect_progress({"deadbeat", "deadbeat --dh-count 7", "deadbeat.json", "dh grid 7/7"});
  const CliResult r = run_seahop("deadbeat --dh-count 3 --progress on");
  ASSERT_EQ(r.code, 0) << r.err;
  for (const char* stage : {"dh_max search", "dh_min search"}) EXPECT_NE(r.err.find(stage), std::string::npos) << r.err;
  // Walking outward the search cannot know how many solves it takes (no total, no ETA); once bracketed, the
  // bisections left are exact, so every total it shows is the count it ends at.
  std::smatch m;
  long last_done = -1, last_total = -1;
  std::string line;
  for (std::istringstream lines(r.err); std::getline(lines, line, '\r');) {
    if (!std::regex_search(line, m, std::regex("^dh_max search ([0-9]+)(/([0-9]+))?"))) continue;
    if (!m[2].matched) {
      EXPECT_EQ(line.find("ETA"), std::string::npos) << line;
      EXPECT_EQ(last_total, -1) << "a total shown, then none: " << line;
      continue;
    }
    const long done = std::stol(m[1]), total = std::stol(m[3]);
    if (last_total >= 0) EXPECT_EQ(total, last_total) << line;
    last_done = done, last_total = total;
  }
  EXPECT_EQ(last_done, last_total) << r.err;  // it ends at its total
}

TEST(CliProgress, Run) {
  expect_progress({"run", "run --random-terrain 0.01 --steps 6 --seed 3", "run.json", "hops 6/6"});
}

TEST(CliProgress, Symmetry) {
  expect_progress({"symmetry", "symmetry", "symmetry.json", "starts 1015/1015"});
}

TEST(CliProgress, SysidFit) {
  const std::string d = out_dir("progress_sysid");
  ASSERT_EQ(run_seahop("sysid simulate --drops 2 --added-masses 0,1.5 --duration 1.5 --seed 4 --out " + d + "/drops").code, 0);
  const CliResult on = run_seahop("sysid fit " + d + "/drops/manifest.yaml --out " + d + "/fit --json --progress on");
  ASSERT_EQ(on.code, 0) << on.err;
  // How many iterations Ceres takes is not known until it converges: while it iterates, the count and no
  // total (not --max-iterations' 100) and no ETA; each stage ends with its iterations done, "fit N/N".
  EXPECT_EQ(on.err.find("/100"), std::string::npos) << on.err;
  std::smatch m;
  EXPECT_TRUE(std::regex_search(on.err, m, std::regex("fit(, quantised)? ([1-9][0-9]*)/\\2  "))) << on.err;
  std::string line;
  for (std::istringstream lines(on.err); std::getline(lines, line, '\r');) {
    if (line.rfind("fit", 0) != 0 || std::regex_search(line, std::regex("^fit(, quantised)? [0-9]+/"))) continue;
    EXPECT_TRUE(std::regex_search(line, std::regex("^fit(, quantised)? [0-9]+  elapsed [0-9.]+s *\n?$"))) << line;
  }
  EXPECT_EQ(nlohmann::json::parse(on.out), nlohmann::json::parse(slurp(d + "/fit/fit.json")));
  const CliResult off = run_seahop("sysid fit " + d + "/drops/manifest.yaml --out " + d + "/fit --progress off");
  EXPECT_EQ(off.err.find("ETA"), std::string::npos) << off.err;
}

TEST(CliProgress, Sweep) {
  const std::string d = out_dir("progress_sweep");
  const std::string spec = d + ".yaml";
  std::ofstream(spec) << "preset: initial\nvary:\n  k: [1800, 2200]\nmetrics: [neutral_alpha_td]\n";
  const CliResult on = run_seahop("sweep " + spec + " --out " + d + " --threads 1 --progress on");
  ASSERT_EQ(on.code, 0) << on.err;
  EXPECT_NE(on.err.find("designs 2/2"), std::string::npos) << on.err;
  EXPECT_EQ(run_seahop("sweep " + spec + " --out " + d + "_bad --progress sometimes").code, 2);
}

}  // namespace

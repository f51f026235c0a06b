// `seahop deadbeat --motion ocp --threads N`: the JSON does not depend on N (only wall times and the command
// line differ), progress with workers comes from the parent, and --threads is checked like the other
// --motion ocp options.
#include <gtest/gtest.h>
#include <unistd.h>

#include <nlohmann/json.hpp>
#include <string>

#include "cli_run.h"

namespace {

// The JSON without what may differ between two runs of the same computation: the "time_s" keys (wall
// times, anywhere) and the command line.
nlohmann::json without_times(nlohmann::json j) {
  if (j.is_object()) {
    j.erase("time_s");
    j.erase("command_line");
    for (auto& [key, v] : j.items()) v = without_times(v);
  } else if (j.is_array()) {
    for (auto& v : j) v = without_times(v);
  }
  return j;
}

const std::string kSmall =
    "deadbeat --motion ocp --limits unit --intervals 16 --dh-range -0.1,0.2 --dh-count 4 --search-limit 0.3 "
    "--bisect-tol 2e-3 --json";

TEST(CliDeadbeatOcp, JsonIdenticalOnOneAndTwoThreads) {
  const CliResult one = run_seahop(kSmall + " --threads 1 --progress on");
  ASSERT_EQ(one.code, 0) << one.err;
  const CliResult two = run_seahop(kSmall + " --threads 2 --progress on");
  ASSERT_EQ(two.code, 0) << two.err;
  const auto a = nlohmann::json::parse(one.out), b = nlohmann::json::parse(two.out);
  ASSERT_EQ(a["status"], "ok");
  ASSERT_EQ(a["grid"].size(), 4u);
  EXPECT_TRUE(a["grid"][0].contains("time_s"));  // what without_times drops is there
  EXPECT_NE(a["command_line"], b["command_line"]);
  EXPECT_EQ(without_times(a), without_times(b));  // every edge, bracket, status, residual, iteration count
  // One worker: the stages of the search as they run; with workers the parent reports the tasks (2 edge
  // searches + 4 grid nodes).
  for (const char* stage : {"dh_max search", "dh_min search", "dh grid 4/4"})
    EXPECT_NE(one.err.find(stage), std::string::npos) << one.err;
  EXPECT_EQ(one.err.find("dh solves"), std::string::npos) << one.err;
  EXPECT_NE(two.err.find("dh solves 6/6"), std::string::npos) << two.err;
}

TEST(CliDeadbeatOcp, ThreadsBelongsToMotionOcpAndIsChecked) {
  const CliResult step = run_seahop("deadbeat --motion accel --threads 2 --dh-count 3");
  EXPECT_EQ(step.code, 2);
  EXPECT_NE(step.err.find("--threads belongs to --motion ocp"), std::string::npos) << step.err;
  for (const char* bad : {"-1", "257"}) {  // 0 is every core, as for every --threads
    const CliResult r = run_seahop(std::string("deadbeat --motion ocp --dh-count 0 --threads ") + bad);
    EXPECT_EQ(r.code, 2) << bad;
    EXPECT_NE(r.err.find("--threads: '" + std::string(bad) + "': expected a whole number in [0, 256]"), std::string::npos)
        << r.err;
  }
}

}  // namespace

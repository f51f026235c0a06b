// `seahop viability`, `run --policy` and `apex --dh` through the command line: the files and their shapes, one
// result for 1 and 2 threads, bad options named with exit code 2.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_run.h"

namespace {

const std::string kSmallViability = "viability --grid 7x9 --alpha 90:118:5 --family-grid 3x3 --terrain 0.1 --terrain-grid 3 ";

nlohmann::json viability_json_without_provenance(nlohmann::json j) {
  for (const char* k : {"seahop_version", "git_commit", "command_line", "time_s"}) j.erase(k);
  return j;
}

}  // namespace

TEST(CliViability, FilesAndShapes) {
  const std::string d = fresh_dir("viability_files");
  const CliResult r = run_seahop(kSmallViability + "--out " + d + " --progress off");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(slurp(d + "/viability.json"));
  ASSERT_EQ(j["axes"].size(), 2u);
  EXPECT_EQ(j["axes"][0]["name"], "xdot");
  EXPECT_EQ(j["axes"][0]["values"].size(), 7u);
  EXPECT_EQ(j["axes"][1]["values"].size(), 9u);
  for (const char* k : {"conservative", "optimistic"}) {
    ASSERT_EQ(j["kernel"][k].size(), 7u) << k;
    EXPECT_EQ(j["kernel"][k][0].size(), 9u) << k;
  }
  EXPECT_EQ(j["measure"].size(), 7u);
  EXPECT_EQ(j["capture_steps"].size(), 7u);
  EXPECT_EQ(j["policy"].size(), j["counts"]["conservative"].get<size_t>());
  EXPECT_LE(j["area"]["conservative"].get<double>(), j["area"]["optimistic"].get<double>());
  EXPECT_EQ(j["terrain"]["dh_m"], nlohmann::json::array({-0.1, 0.0, 0.1}));
  const std::string csv = slurp(d + "/viability.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')), "xdot,y,conservative,optimistic,measure,alpha_td_deg,capture_steps");
  EXPECT_NE(slurp(d + "/viability.svg").find("<svg"), std::string::npos);
}

TEST(CliViability, OneAndTwoThreadsWriteTheSameResult) {
  const std::string a = fresh_dir("viability_t1"), b = fresh_dir("viability_t2");
  ASSERT_EQ(run_seahop(kSmallViability + "--threads 1 --out " + a).code, 0);
  ASSERT_EQ(run_seahop(kSmallViability + "--threads 2 --out " + b).code, 0);
  EXPECT_EQ(viability_json_without_provenance(nlohmann::json::parse(slurp(a + "/viability.json"))).dump(),
            viability_json_without_provenance(nlohmann::json::parse(slurp(b + "/viability.json"))).dump());
  EXPECT_EQ(slurp(a + "/viability.csv"), slurp(b + "/viability.csv"));
}

TEST(CliViability, BadOptionsNameTheOption) {
  const std::string d = fresh_dir("viability_bad");
  struct Case {
    std::string args, names;
  };
  const Case cases[] = {
      {"--range xdot=1:1,y=0.5:1", "--range"},
      {"--range xdot=0.2:2", "--range"},
      {"--terrain -0.1", "--terrain"},
      {"--target 5,0.7", "--target"},
      {"--energy 500", "--energy"},
      {"--motion none --family-grid 3x3", "--family-grid"},
      {"--motion ocp", "ocp"},
      {"--coords polar", "--coords"},
      {"--alpha 120:90:5", "--alpha"},
      {"--grid 0x5", "--grid"},
      {"--edges wrap", "--edges"},
      {"--max-terrain-hi 0.3", "--max-terrain-hi"},
  };
  for (const Case& c : cases) {
    const CliResult r = run_seahop("viability " + c.args + " --out " + d);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.names), std::string::npos) << c.args << ": " << r.err;
  }
}

TEST(CliViability, PolicyRunAndOneUnsensedStep) {
  const std::string d = fresh_dir("viability_policy");
  ASSERT_EQ(run_seahop("viability --grid 9x9 --alpha 90:118:8 --family-grid 5x5 --terrain 0.1 --terrain-grid 5 --out " + d).code, 0);
  const CliResult r = run_seahop("run --policy " + d + "/viability.json --apex 1.0,0.7 --steps 200 --seed 4 --out " + d + "/run");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(slurp(d + "/run/policy_run.json"));
  EXPECT_TRUE(j["start_in_kernel"].get<bool>());
  EXPECT_EQ(j["hops_completed"], 200);
  EXPECT_NE(j["status"], "step_failed");
  // The policy fixes the parameters: a preset with it is an error, as is a file that is not a policy.
  EXPECT_EQ(run_seahop("run --policy " + d + "/viability.json --preset initial --out " + d + "/x").code, 2);
  const CliResult bad = run_seahop("run --policy " + d + "/viability.csv --out " + d + "/x");
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("viability.csv"), std::string::npos) << bad.err;
  // apex --dh: the step onto ground dh higher is the step from y - dh.
  const nlohmann::json a = nlohmann::json::parse(
      run_seahop("apex --preset new --apex 1.0,0.75 --alpha-td 100 --dh 0.125 --json").out);
  const nlohmann::json b = nlohmann::json::parse(run_seahop("apex --preset new --apex 1.0,0.625 --alpha-td 100 --json").out);
  EXPECT_EQ(a["apex_out"], b["apex_out"]);
  EXPECT_EQ(a["dh_m"], 0.125);
  EXPECT_EQ(a["apex_in"]["y"], 0.75);
}

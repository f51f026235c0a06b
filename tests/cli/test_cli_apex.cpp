// `seahop apex` / `seahop neutral`: the JSON contract, the trajectory file and bad-input exit codes.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_run.h"

TEST(CliApex, JsonContract) {
  const CliResult r =
      run_seahop("apex --preset initial --apex 1.0,0.7 --alpha-td neutral --motion accel --t0 0.05 --amp 0.08 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"status", "alpha_td_deg", "apex_in", "apex_out", "stance_time", "min_spring_length",
                          "bottomed_out", "energy"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["status"], "ok");
  for (const char* key : {"x", "xdot", "y"}) EXPECT_TRUE(j["apex_out"][key].is_number()) << key;
  for (const char* key : {"lost_touchdown", "lost_takeoff", "actuator_work"})
    EXPECT_TRUE(j["energy"][key].is_number()) << key;
  EXPECT_EQ(j["apex_in"]["xdot"], 1.0);
}

TEST(CliApex, FailureIsAStatusWithNullApex) {
  const CliResult r = run_seahop("apex --apex 1.0,0.2 --alpha-td 100 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "no_touchdown");
  EXPECT_TRUE(j["apex_out"]["y"].is_null());
}

TEST(CliApex, NeutralJson) {
  const CliResult r = run_seahop("neutral --preset initial --apex 1.0,0.7 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_GT(j["alpha_td_deg"].get<double>(), 90.0);
  EXPECT_LT(j["alpha_td_deg"].get<double>(), 110.0);
}

TEST(CliApex, TrajectoryCsv) {
  const std::string path = ::testing::TempDir() + "stance_" + std::to_string(::getpid()) + ".csv";
  const CliResult r = run_seahop("apex --motion ramp --t0 0.02 --amp 0.05 --trajectory " + path);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string csv = slurp(path);
  EXPECT_EQ(csv.rfind("t_s,L_m,Ldot_mps,alpha_deg,alphadot_degps,La_m,Lk_m\n", 0), 0u);
  EXPECT_GT(std::count(csv.begin(), csv.end(), '\n'), 20);
}

TEST(CliApex, BadInputExitsWithCode2AndNamesTheProblem) {
  const std::pair<std::string, std::string> cases[] = {
      {"apex --apex 1.0", "--apex"},
      {"apex --apex 1.0,abc", "--apex"},
      {"apex --alpha-td sideways", "--alpha-td"},
      {"apex --alpha-td 200", "--alpha-td"},
      {"apex --motion sinus", "sinus"},
      {"apex --set k=-5", "'k'"},
      {"apex --set k=nan", "k"},
      {"apex --set stiffness=3", "stiffness"},
      {"apex --set La_min=0.3", "La_min"},
      {"apex --set L_f=0.6", "L_f"},
      {"apex --preset fast", "fast"},
      {"apex --config /nonexistent.yaml", "/nonexistent.yaml"},
      {"apex --motion unit --amp 0.5", "--amp"},
      {"apex --t0 -1", "--t0"},
      {"apex --no-such-option", "no-such-option"},
      {"neutral --apex 1,0.2", "neutral"},
  };
  for (const auto& [args, needle] : cases) {
    const CliResult r = run_seahop(args);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_NE(r.err.find(needle), std::string::npos) << args << " -> " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << " -> " << r.err;
  }
}

TEST(CliApex, HelpListsCommands) {
  const CliResult r = run_seahop("--help");
  EXPECT_EQ(r.code, 0);
  EXPECT_NE(r.out.find("apex"), std::string::npos);
  EXPECT_NE(r.out.find("neutral"), std::string::npos);
}

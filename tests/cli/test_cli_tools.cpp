// The remaining commands through the real binary: JSON keys, files written, and bad input
// answered with one message and exit code 2 without touching earlier results.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "cli_run.h"

TEST(CliTools, DesignSpringEquation8) {
  const CliResult r = run_seahop("design spring --sprung-mass 6 --hop 0.25 --deflection 0.25");
  ASSERT_EQ(r.code, 0) << r.err;
  // k = 2 M_s g (hop + deflection) / deflection^2, by hand.
  EXPECT_NEAR(nlohmann::json::parse(r.out)["spring_rate_N_per_m"].get<double>(), 2 * 6 * 9.81 * 0.5 / 0.0625, 1e-9);
  EXPECT_EQ(run_seahop("design spring --sprung-mass -6 --hop 0.25 --deflection 0.25").code, 2);
}

TEST(CliTools, SymmetryJson) {
  const std::string dir = out_dir("sym");
  const CliResult r = run_seahop("symmetry --preset symmetry --grid 6x5 --vmax 2 --out " + dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(dir + "/symmetry.json"));
  for (const char* key : {"feasible_count", "total", "La_min", "La_max", "Lk_min", "Lk_max"}) EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["total"], 30);
  EXPECT_LE(j["feasible_count"].get<int>(), 30);
  EXPECT_EQ(run_seahop("symmetry --grid 6 --out " + dir).code, 2);
}

TEST(CliTools, DeadbeatJson) {
  const CliResult r = run_seahop("deadbeat --preset new --target 1.0,0.7 --motion accel --spring-limit on --dh-count 5 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  ASSERT_TRUE(j["dh_min"].is_number());
  ASSERT_TRUE(j["dh_max"].is_number());
  EXPECT_LT(j["dh_min"].get<double>(), 0.0);
  EXPECT_GT(j["dh_max"].get<double>(), 0.0);
  EXPECT_EQ(run_seahop("deadbeat --motion sinus").code, 2);
  EXPECT_EQ(run_seahop("deadbeat --target 1.0").code, 2);
}

TEST(CliTools, RunOverTerrainAndBadTerrain) {
  const std::string dir = out_dir("run");
  ASSERT_EQ(run_seahop("run --preset new --terrain " + kData + "/terrain/flat30.csv --steps 30 --out " + dir).code, 0);
  const std::string csv = slurp(dir + "/run.csv");
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 31);  // header + 30 hops
  EXPECT_TRUE(std::filesystem::exists(dir + "/run.svg"));
  const CliResult bad = run_seahop("run --preset new --terrain " + kData + "/terrain/bad_line.csv --out " + dir);
  EXPECT_EQ(bad.code, 2);
  EXPECT_NE(bad.err.find("bad_line.csv:"), std::string::npos) << bad.err;
  EXPECT_EQ(slurp(dir + "/run.csv"), csv);  // the earlier result is untouched
}

TEST(CliTools, SysidSimulateFitAndBadManifest) {
  const std::string dir = out_dir("sysid");
  ASSERT_EQ(run_seahop("sysid simulate --drops 2 --added-masses 0,1.5 --duration 1.5 --seed 3 --out " + dir).code, 0);
  const CliResult r = run_seahop("sysid fit " + dir + "/manifest.yaml --json --out " + dir + "/fit");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  for (const char* key : {"k", "precompression", "M", "c_k", "F_k", "omega_n", "zeta"}) {
    ASSERT_TRUE(j[key]["value"].is_number()) << key;
    EXPECT_TRUE(j[key].contains("sigma")) << key;
  }
  for (const char* key : {"correlation", "logs", "solver"}) EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_NEAR(j["k"]["value"].get<double>(), 985.0, 5.0);
  // A manifest naming a missing log: one message naming the file, exit 2.
  const std::string bad = dir + "/bad_manifest.yaml";
  std::ofstream(bad) << "logs:\n  - {file: missing.csv, added_mass: 0.0}\n";
  const CliResult e = run_seahop("sysid fit " + bad);
  EXPECT_EQ(e.code, 2);
  EXPECT_NE(e.err.find("missing.csv"), std::string::npos) << e.err;
}

TEST(CliTools, HopperBLimitsAndRegionCompare) {
  const CliResult l = run_seahop("hopper-b limits");
  ASSERT_EQ(l.code, 0) << l.err;
  const auto j = nlohmann::json::parse(l.out);
  EXPECT_GT(j["v_max"].get<double>(), 0.0);
  EXPECT_GT(j["a_max"].get<double>(), 0.0);
  EXPECT_EQ(run_seahop("hopper-b limits --pitch 3").code, 2);

  const std::string dir = out_dir("cmp");
  ASSERT_EQ(run_seahop("reach --preset new --motion all --grid 7x7 --out " + dir).code, 0);
  const CliResult c = run_seahop("region compare " + dir + "/region.json " + dir + "/region.json --family accel");
  ASSERT_EQ(c.code, 0) << c.err;
  const auto cj = nlohmann::json::parse(c.out);
  EXPECT_NEAR(cj["intersection_area"].get<double>(), cj["area_a"].get<double>(), 1e-12);
  EXPECT_EQ(cj["hausdorff_distance"].get<double>(), 0.0);
  EXPECT_EQ(run_seahop("region compare " + dir + "/region.json /nonexistent.json").code, 2);
}

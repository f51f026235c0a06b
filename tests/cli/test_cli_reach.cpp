// `seahop reach --method sample` and `seahop precompression`: the region.json / precompression.json layout,
// the picture, stdout with --json, and bad input.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli_run.h"

TEST(CliReach, RegionJsonLayoutAndPicture) {
  const std::string dir = out_dir("reach");
  const CliResult r = run_seahop("reach --preset new --method sample --motion all --grid 9x9 --out " + dir + " --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(dir + "/region.json"));
  EXPECT_EQ(nlohmann::json::parse(r.out), j);
  EXPECT_EQ(j["preset"], "new");
  EXPECT_TRUE(j["alpha_td_deg"].is_number());
  EXPECT_EQ(j["apex_in"]["xdot"], 1.0);
  for (const char* fam : {"unit", "ramp", "accel"})
    for (const char* lim : {"no_limit", "limit"}) {
      const auto& s = j["families"][fam][lim];
      ASSERT_EQ(s["points"].size(), 81u) << fam << lim;
      for (const char* key : {"t0", "A", "x", "xdot", "y", "min_spring_length", "status"})
        EXPECT_TRUE(s["points"][0].contains(key)) << key;
      EXPECT_TRUE(s["convex_hull"]["area"].is_number());
      EXPECT_TRUE(s["concave_hull"]["vertices"].is_array());
      EXPECT_TRUE(s["concave_hull"]["alpha"].is_number()) << fam << lim;
      EXPECT_LE(s["concave_hull"]["area"].get<double>(), s["convex_hull"]["area"].get<double>() + 1e-12);
    }
  const std::string svg = slurp(dir + "/region.svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("accel"), std::string::npos);
}

TEST(CliReach, SpringLimitOnWritesOnlyTheLimitedSets) {
  const std::string dir = out_dir("reach_on");
  const CliResult r = run_seahop("reach --preset new --motion ramp --grid 5x5 --spring-limit on --out " + dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(dir + "/region.json"));
  EXPECT_TRUE(j["families"]["ramp"].contains("limit"));
  EXPECT_FALSE(j["families"]["ramp"].contains("no_limit"));
  EXPECT_FALSE(j["families"].contains("unit"));
}

TEST(CliReach, PrecompressionJson) {
  const std::string dir = out_dir("precomp");
  const CliResult r = run_seahop("precompression --preset initial --values 0,0.06 --grid 7x7 --out " + dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(dir + "/precompression.json"));
  ASSERT_EQ(j["values"].size(), 2u);
  EXPECT_EQ(j["values"][1]["precompression"], 0.06);
  EXPECT_TRUE(j["values"][0]["alpha_td_deg"].is_number());
  EXPECT_TRUE(j["values"][1]["areas"]["accel"]["limit"].is_number());
  EXPECT_EQ(j["values"][0]["areas"]["accel"]["limit"], 0.0);  // no precompression: every jump bottoms out
  EXPECT_NEAR(j["min_precompression_passive"].get<double>(), 0.05, 0.01);
  EXPECT_TRUE(std::filesystem::exists(dir + "/precompression.svg"));
}

TEST(CliReach, BadInputExitsWithCode2AndKeepsEarlierResults) {
  const std::string dir = out_dir("reach_keep");
  ASSERT_EQ(run_seahop("reach --motion unit --grid 3x3 --out " + dir).code, 0);
  const std::string before = slurp(dir + "/region.json");
  const std::pair<std::string, std::string> cases[] = {
      {"reach --grid 41 --out " + dir, "--grid"},
      {"reach --grid 0x5 --out " + dir, "--grid"},
      {"reach --motion none --out " + dir, "--motion"},
      {"reach --amp-range 0.2,-0.2 --out " + dir, "--amp-range"},
      {"reach --amp-range -0.5,0.5 --out " + dir, "--amp-range"},
      {"reach --t0-range 0.2,0.1 --out " + dir, "--t0-range"},
      {"reach --spring-limit maybe --out " + dir, "--spring-limit"},
      {"reach --method magic --out " + dir, "--method"},
      {"reach --set M=-1 --out " + dir, "'M'"},
      {"precompression --values 0,abc --out " + dir, "--values"},
      {"reach --method ocp --vertices exact --out " + dir, "--vertices"},
      {"reach --method ocp --vertices structure --limits unit --out " + dir, "--vertices structure: has no effect"},
  };
  for (const auto& [args, needle] : cases) {
    const CliResult r = run_seahop(args);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_NE(r.err.find(needle), std::string::npos) << args << " -> " << r.err;
  }
  EXPECT_EQ(slurp(dir + "/region.json"), before);
}

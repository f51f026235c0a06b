// Multi-hop deadbeat runs and the terrain CSV boundary.
#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "seahop/base/errors.h"
#include "seahop/models/simulator.h"
#include "seahop/deadbeat/terrain.h"

namespace seahop {
namespace {

const std::string kData = SEAHOP_TEST_DATA "/terrain/";

TEST(Terrain, ThirtyFlatHopsHoldTheTargetApex) {
  const std::vector<double> h = read_terrain_csv(kData + "flat30.csv");
  ASSERT_EQ(h.size(), 30u);
  const Params p = preset("new");
  RunOptions o;  // the default controller
  const RunResult run = run_terrain(p, h, 1.0, 0.7, o);
  EXPECT_EQ(run.status, RunStatus::completed);
  ASSERT_EQ(run.hops_completed, 30);
  double xdot = 1.0, y = 0.7;
  for (const HopRecord& hop : run.hops) {
    // Re-simulate each hop from the previous hop's simulated apex: the chain holds the target every hop.
    const StepResult r = apex_step(p, xdot, y - hop.dh, run.alpha_td,
                                   ActuatorProfile::step(o.controller.motion, hop.cmd.t0, hop.cmd.A, p.v_max, p.a_max));
    ASSERT_EQ(r.status, StepStatus::ok) << hop.hop;
    EXPECT_NEAR(r.xdot, 1.0, 1e-6) << hop.hop;
    EXPECT_NEAR(r.y, 0.7, 1e-6) << hop.hop;
    EXPECT_FALSE(r.bottomed_out);
    xdot = r.xdot;
    y = r.y;
  }
  EXPECT_LT(run.max_apex_error, 1e-6);
}

TEST(Terrain, StepsWithinTheToleranceAreAbsorbed) {
  const std::vector<double> h = read_terrain_csv(kData + "steps.csv");
  const Params p = preset("new");
  const RunResult run = run_terrain(p, h, 1.0, 0.7);
  EXPECT_EQ(run.status, RunStatus::completed) << run.message;
  EXPECT_EQ(run.hops_completed, static_cast<int>(h.size()));
  double prev = 0;
  for (const HopRecord& hop : run.hops) {
    EXPECT_NEAR(hop.dh, hop.ground - prev, 1e-15);
    EXPECT_NEAR(hop.y_in, 0.7 - hop.dh, 1e-6);  // each apex is on target above its foothold
    prev = hop.ground;
  }
  // Footholds advance: the COM path is drawn left to right.
  for (size_t i = 1; i < run.hops.size(); ++i) EXPECT_GT(run.hops[i].foot_x, run.hops[i - 1].foot_x);
  const std::string csv = run_csv(run);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), static_cast<long>(h.size()) + 1);
  EXPECT_NE(run_svg(run).find("COM path"), std::string::npos);
}

TEST(Terrain, RunStopsWithAStatusBeyondTheReachableSet) {
  const Params p = preset("new");
  const RunResult run = run_terrain(p, read_terrain_csv(kData + "cliff.csv"), 1.0, 0.7);
  EXPECT_EQ(run.status, RunStatus::beyond_reachable_set);
  EXPECT_EQ(run.hops_completed, 2);
  ASSERT_EQ(run.hops.size(), 3u);
  EXPECT_EQ(run.hops.back().cmd.status, DeadbeatStatus::no_touchdown);
  EXPECT_NE(run.message.find("hop 3"), std::string::npos);
  EXPECT_EQ(run_csv(run).find("nan"), std::string::npos);
}

TEST(Terrain, BadCsvNamesFileAndLine) {
  try {
    read_terrain_csv(kData + "bad_line.csv");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad_line.csv:7"), std::string::npos) << e.what();
  }
  EXPECT_THROW(read_terrain_csv(kData + "does_not_exist.csv"), InputError);
  const std::string tmp = ::testing::TempDir() + "seahop_terrain_bad.csv";
  for (const char* text : {"height_m\n", "0.1,0.2\n", "0.1\nnan\n", "0.1\n1e999\n"}) {
    std::ofstream(tmp) << text;
    EXPECT_THROW(read_terrain_csv(tmp), InputError) << text;
  }
  std::ofstream(tmp) << "# comment\n\nheight_m\n 0.25 \n-0.5\n";
  EXPECT_EQ(read_terrain_csv(tmp), (std::vector<double>{0.25, -0.5}));
}

TEST(Terrain, RandomTerrainIsADeterministicRandomWalk) {
  const auto a = random_terrain(200, 0.05, 1), b = random_terrain(200, 0.05, 1), c = random_terrain(200, 0.05, 2);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  double s2 = 0, m = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    const double d = a[i] - (i ? a[i - 1] : 0.0);
    m += d / a.size();
    s2 += d * d / a.size();
  }
  EXPECT_NEAR(std::sqrt(s2), 0.05, 0.01);  // step std. dev. (200 samples: about 5% sampling error)
  EXPECT_NEAR(m, 0.0, 0.015);
  for (double v : random_terrain(10, 0.0, 3)) EXPECT_EQ(v, 0.0);
}

}  // namespace
}  // namespace seahop

// The true-limits deadbeat tolerance on worker processes: the same result bit for bit on 1 and 2 workers
// (the batch underneath it: tests/parallel).
#include <array>
#include <cmath>
#include <cstring>
#include <vector>

#include <gtest/gtest.h>

#include "seahop/models/params.h"
#include "seahop/deadbeat/deadbeat_ocp.h"
#include "../support/sanitizer_pass.h"

namespace seahop {
namespace {

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

template <size_t N>
bool same_bits(const std::vector<std::array<double, N>>& a, const std::vector<std::array<double, N>>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), sizeof(a[0]) * a.size()) == 0);
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && (a.empty() || std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0);
}

// The two edge searches and the grid as one batch on 2 workers give what 1 worker (this process) gives: the
// edges, the solve count, every node's status, iterations, residual and motion, bit for bit.
TEST(DeadbeatOcpThreads, OneAndTwoWorkersGiveIdenticalTolerance) {
  SEAHOP_SKIP_IN_SANITIZER_PASS("worker processes and their task order run in RunInProcesses.* (tests/parallel), "
                                "deadbeat OCP solves on one worker in DeadbeatOcp.TrueLimitsCommandReplaysOntoTheTarget");
  const Params p = preset("new");
  DeadbeatOcpOptions opt;
  opt.ocp.limits = ocp::ActuatorLimits::unit;
  opt.ocp.intervals = 16;
  ToleranceOptions topt;
  topt.search_step = 0.02;
  topt.search_limit = 0.3;  // the rise edge (~0.25 m) is bisected; the drop walks to the limit
  topt.bisect_tol = 2e-3;
  topt.grid_lo = -0.1;
  topt.grid_hi = 0.2;
  topt.grid_count = 4;
  std::vector<OcpTolerance> r;
  for (int threads : {1, 2}) {
    opt.workers = threads;
    r.push_back(terrain_tolerance_ocp(p, 1.0, 0.7, {topt, opt}));
  }
  const OcpTolerance &a = r[0], &b = r[1];
  ASSERT_EQ(a.status, DeadbeatStatus::ok);
  EXPECT_FALSE(a.dh_max_at_search_limit);  // the bisection ran in its task
  EXPECT_GT(a.dh_max, 0.1);
  EXPECT_LE(a.dh_max_bracket, topt.bisect_tol);
  EXPECT_EQ(b.status, a.status);
  EXPECT_TRUE(same_bits(a.dh_max, b.dh_max));
  EXPECT_TRUE(same_bits(a.dh_min, b.dh_min));
  EXPECT_TRUE(same_bits(a.dh_max_bracket, b.dh_max_bracket));
  EXPECT_TRUE(same_bits(a.dh_min_bracket, b.dh_min_bracket));
  EXPECT_EQ(a.beyond_max, b.beyond_max);
  EXPECT_EQ(a.beyond_min, b.beyond_min);
  EXPECT_EQ(a.dh_min_at_search_limit, b.dh_min_at_search_limit);
  EXPECT_EQ(a.solves, b.solves);
  ASSERT_EQ(a.grid.size(), 4u);
  ASSERT_EQ(b.grid.size(), 4u);
  int ok = 0;
  for (size_t i = 0; i < a.grid.size(); ++i) {
    const DeadbeatOcpResult &x = a.grid[i].result, &y = b.grid[i].result;
    EXPECT_TRUE(same_bits(a.grid[i].dh, b.grid[i].dh));
    EXPECT_EQ(x.status, y.status) << i;
    EXPECT_EQ(x.solver_status, y.solver_status) << i;
    EXPECT_EQ(x.attempts, y.attempts) << i;
    EXPECT_EQ(x.iterations, y.iterations) << i;
    EXPECT_TRUE(same_bits(x.residual, y.residual)) << i;
    EXPECT_TRUE(same_bits(x.duration, y.duration)) << i;
    EXPECT_TRUE(same_bits(x.trajectory.z, y.trajectory.z)) << i;
    EXPECT_TRUE(same_bits(x.trajectory.u, y.trajectory.u)) << i;
    EXPECT_TRUE(same_bits(x.trajectory.tau, y.trajectory.tau)) << i;
    EXPECT_TRUE(same_bits(x.trajectory.duals.lambda, y.trajectory.duals.lambda)) << i;
    EXPECT_TRUE(same_bits(x.trajectory.takeoff_jump_to, y.trajectory.takeoff_jump_to)) << i;
    ok += x.status == DeadbeatStatus::ok;
  }
  EXPECT_GE(ok, 3);  // -0.1 .. 0.2 m lie inside the tolerance of the new set under unit limits
}

}  // namespace
}  // namespace seahop

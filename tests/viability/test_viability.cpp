// The hopper's viability kernels: the relations that hold between kernels whatever the grid (monotone in the
// terrain, sensed around unsensed, conservative inside optimistic, a gap that shrinks with the grid), the
// policy checked by simulation at finer terrain, the policy in closed loop, and one result for any number of
// workers. Small grids: each kernel takes a fraction of a second.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "../support/sanitizer_pass.h"
#include "seahop/models/simulator.h"
#include "seahop/viability/policy.h"
#include "seahop/viability/viability.h"

using namespace seahop;
using namespace seahop::viability;

namespace {

// The new set, apex speeds 0.2..2 m/s at heights 0.5..1 m, 8 angles 90..118 deg, accelerated steps on a 5x5
// family: a kernel with a boundary inside the box at D = 0.15 m.
ViabilityOptions small(double D, int dh_values, int n = 9) {
  ViabilityOptions o;
  o.axis0 = linspace(0.2, 2.0, n);
  o.axis1 = linspace(0.5, 1.0, n);
  for (double a : linspace(90, 118, 8)) o.alpha_td.push_back(a * M_PI / 180);
  o.n_t0 = o.n_A = 5;
  o.terrain = D;
  o.terrain_grid = dh_values;
  o.target = std::array<double, 4>{1.0, 1.0, 0.7, 0.7};
  o.step.rtol = 1e-8;
  return o;
}

bool subset(const std::vector<uint8_t>& a, const std::vector<uint8_t>& b) {
  for (size_t i = 0; i < a.size(); ++i)
    if (a[i] && !b[i]) return false;
  return true;
}

const Params& hopper() {
  static const Params p = preset("new");
  return p;
}

}  // namespace

TEST(Viability, KernelShrinksAsTheTerrainGrows) {
  // dh grids nested: {-0.075, 0, 0.075} inside {-0.15, -0.075, 0, 0.075, 0.15}, so the larger D faces
  // every disturbance of the smaller one and more: its kernel is a subset.
  const ViabilityResult a = viability::viability(hopper(), small(0.075, 3)), b = viability::viability(hopper(), small(0.15, 5));
  EXPECT_TRUE(subset(b.conservative.viable, a.conservative.viable));
  EXPECT_TRUE(subset(b.optimistic.viable, a.optimistic.viable));
  EXPECT_LT(b.conservative.size(), a.conservative.size()) << "the larger terrain should cost states here";
  EXPECT_GT(b.conservative.size(), 0);
}

TEST(Viability, SensedTerrainKeepsAtLeastTheUnsensedKernel) {
  ViabilityOptions o = small(0.15, 5);
  const ViabilityResult u = viability::viability(hopper(), o);
  o.sensed = true;
  const ViabilityResult s = viability::viability(hopper(), o);
  EXPECT_TRUE(subset(u.conservative.viable, s.conservative.viable));
  EXPECT_GE(s.conservative.size(), u.conservative.size());
}

TEST(Viability, ConservativeInsideOptimisticAndTheGapShrinksWithTheGrid) {
  // 9 x 9 and 17 x 17 nodes over the same box (the finer grid holds the coarser one's nodes).
  const ViabilityResult coarse = viability::viability(hopper(), small(0.15, 5, 9));
  const ViabilityResult fine = viability::viability(hopper(), small(0.15, 5, 17));
  for (const ViabilityResult* r : {&coarse, &fine}) {
    EXPECT_TRUE(subset(r->conservative.viable, r->optimistic.viable));
    EXPECT_LE(r->area_conservative, r->area_optimistic);
  }
  const double gap_coarse = coarse.area_optimistic - coarse.area_conservative;
  const double gap_fine = fine.area_optimistic - fine.area_conservative;
  EXPECT_GT(gap_coarse, 0);
  EXPECT_LT(gap_fine, gap_coarse);
}

TEST(Viability, PolicyHoldsAtFourTimesFinerTerrainBySimulation) {
  const ViabilityOptions o = small(0.15, 5);
  const ViabilityResult r = viability::viability(hopper(), o);
  ASSERT_GT(r.conservative.size(), 0);
  const Params& p = hopper();
  const std::vector<double> dh = linspace(-0.15, 0.15, 17);
  // Every kernel state, its policy angle, every dh of the finer grid: some motion of the family lands in a
  // cell whose nodes are all in the kernel (the apex map called here, not the kernel's code).
  for (const PolicyEntry& e : r.policy) {
    const auto apex = apex_of(p, Coords::apex, r.grid.value(e.node, 0), r.grid.value(e.node, 1));
    for (double h : dh) {
      bool held = false;
      for (const auto& c : r.controls) {
        const StepResult s = apex_step(p, apex[0], apex[1] - h, e.alpha_td,
                                       ActuatorProfile::step(o.motion, c[0], c[1], p.v_max, p.a_max), o.step);
        if (s.status != StepStatus::ok || s.bottomed_out || !(s.xdot > 0)) continue;
        held = inside(r.grid, r.grid.cell(s.xdot, s.y), r.conservative.viable, Rule::conservative);
        if (held) break;
      }
      EXPECT_TRUE(held) << "state (" << apex[0] << ", " << apex[1] << "), dh " << h;
    }
  }
}

TEST(Viability, PolicyFromInsideTheKernelNeverFailsOnBoundedTerrain) {
  SEAHOP_SKIP_IN_SANITIZER_PASS("20 x 1000 hops of 25 apex maps each; PolicyHoldsAtFourTimesFinerTerrainBySimulation "
                                "and the CLI's policy run cover the same code");
  const ViabilityResult r = viability::viability(hopper(), small(0.15, 5));
  const KernelPolicy k = policy_of(hopper(), r);
  ASSERT_TRUE(contains_target(r));
  int left = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    PolicyRunOptions o;
    o.xdot = 1.0;
    o.y = 0.7;
    o.terrain = 0.15;
    o.steps = 1000;
    o.seed = seed;
    const PolicyRun run = run_policy(k, o);
    ASSERT_TRUE(run.start_in_kernel);
    // Never a failed step. Between nodes the kernel is a grid's guess, so a hop may land just outside it
    // (counted); the policy brings the hopper back.
    EXPECT_NE(run.status, PolicyRunStatus::step_failed) << "seed " << seed << ": failed after " << run.hops_completed;
    EXPECT_EQ(run.hops_completed, 1000);
    left += run.left_kernel;
  }
  std::cout << "20 x 1000 hops: " << left << " hops landed outside the kernel, none failed\n";
}

TEST(Viability, OneResultForAnyNumberOfWorkers) {
  ViabilityOptions o = small(0.15, 5);
  o.workers = 1;
  nlohmann::json a = to_json(viability::viability(hopper(), o));
  o.workers = 2;
  nlohmann::json b = to_json(viability::viability(hopper(), o));
  a.erase("time_s");
  b.erase("time_s");
  EXPECT_EQ(a.dump(), b.dump());
}

TEST(Viability, NodesNextToTheKernelFailForSomeTerrainWhateverTheAngle) {
  // The kernel is the largest viable set: a node outside it has, for every angle, some dh for which no
  // motion lands in the kernel (checked by simulation, for the nodes bordering the kernel), on the 4x finer
  // terrain grid the kernel's policy was verified on.
  const ViabilityOptions o = small(0.15, 5);
  const ViabilityResult r = viability::viability(hopper(), o);
  const Params& p = hopper();
  const StateGrid& g = r.grid;
  int checked = 0;
  for (int i = 0; i < g.nodes(); ++i) {
    if (r.conservative.viable[i]) continue;
    const int i0 = g.index0(i), i1 = g.index1(i);
    bool borders = false;
    for (int d0 = -1; d0 <= 1; ++d0)
      for (int d1 = -1; d1 <= 1; ++d1) {
        const int j0 = i0 + d0, j1 = i1 + d1;
        if (j0 >= 0 && j1 >= 0 && j0 < g.size0() && j1 < g.size1()) borders = borders || r.conservative.viable[g.node(j0, j1)];
      }
    if (!borders) continue;
    ++checked;
    const auto apex = apex_of(p, Coords::apex, g.value(i, 0), g.value(i, 1));
    for (double alpha : o.alpha_td) {
      bool every_dh = true;
      for (double h : linspace(-0.15, 0.15, 17)) {
        bool some = false;
        for (const auto& c : r.controls) {
          const StepResult s = apex_step(p, apex[0], apex[1] - h, alpha,
                                         ActuatorProfile::step(o.motion, c[0], c[1], p.v_max, p.a_max), o.step);
          if (s.status != StepStatus::ok || s.bottomed_out || !(s.xdot > 0)) continue;
          some = inside(g, g.cell(s.xdot, s.y), r.conservative.viable, Rule::conservative);
          if (some) break;
        }
        every_dh = every_dh && some;
      }
      EXPECT_FALSE(every_dh) << "node (" << apex[0] << ", " << apex[1] << ") survives every dh at " << alpha * 180 / M_PI;
    }
  }
  EXPECT_GT(checked, 0);
}

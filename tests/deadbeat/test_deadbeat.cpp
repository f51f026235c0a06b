// Deadbeat terrain tolerance: commands checked by direct simulation, and the dh brackets checked by direct
// simulation on both sides: just inside, the solver's command hits the target and a direct search of the
// command box (scan + Nelder-Mead, independent of the Newton solver) gets close; just outside it does not.
#include <cmath>
#include <algorithm>
#include <array>
#include <limits>

#include <gtest/gtest.h>

#include "seahop/models/simulator.h"
#include "seahop/deadbeat/deadbeat.h"
#include "seahop/deadbeat/deadbeat_ocp.h"

namespace seahop {
namespace {

const double kXt = 1.0, kYt = 0.7;

double neutral(const Params& p) {
  const NeutralResult n = neutral_touchdown_angle(p, kXt, kYt);
  EXPECT_TRUE(n.ok);
  return n.alpha_td;
}

// Simulates the command from scratch and checks it: target hit, inside the box, spring limit kept.
void expect_command_hits_target(const Params& p, const DeadbeatOptions& opt, double alpha, double dh,
                                const DeadbeatCommand& c) {
  ASSERT_EQ(c.status, DeadbeatStatus::ok) << "dh = " << dh;
  const StepResult r =
      apex_step(p, kXt, kYt - dh, alpha, ActuatorProfile::step(opt.motion, c.t0, c.A, p.v_max, p.a_max));
  ASSERT_EQ(r.status, StepStatus::ok);
  EXPECT_NEAR(r.xdot, kXt, 1e-9) << "dh = " << dh;
  EXPECT_NEAR(r.y, kYt, 1e-9) << "dh = " << dh;
  EXPECT_GE(c.t0, 0.0);
  EXPECT_LE(c.t0, c.t0_max);
  EXPECT_GE(c.A, p.La_min);
  EXPECT_LE(c.A, p.La_max);
  if (opt.spring_limit) {
    EXPECT_FALSE(r.bottomed_out);
  }
}

// The smallest residual max(|xdot - xdot*|, |y - y*|) any command of the box achieves, found by direct
// simulation only: a 100 x 100 scan of (t0, A), then Nelder-Mead polishing of |F|^2 from the 12 best scan
// points (a different algorithm from the controller's Newton solve). Failed steps and, with the limit,
// bottomed-out steps do not count.
double min_residual_by_direct_search(const Params& p, const DeadbeatOptions& opt, double alpha, double dh) {
  const double y = kYt - dh;
  const double T = apex_step(p, kXt, y, alpha, ActuatorProfile::none()).stance_time;
  auto res = [&](double t0, double A) {
    if (t0 < 0 || t0 > T || A < p.La_min || A > p.La_max) return std::numeric_limits<double>::infinity();
    const StepResult r = apex_step(p, kXt, y, alpha, ActuatorProfile::step(opt.motion, t0, A, p.v_max, p.a_max));
    if (r.status != StepStatus::ok || (opt.spring_limit && r.bottomed_out)) return std::numeric_limits<double>::infinity();
    return std::max(std::fabs(r.xdot - kXt), std::fabs(r.y - kYt));
  };
  const int n = 100;
  std::vector<std::array<double, 3>> scan;
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      const double t0 = T * i / (n - 1), A = p.La_min + (p.La_max - p.La_min) * j / (n - 1);
      scan.push_back({res(t0, A), t0, A});
    }
  std::sort(scan.begin(), scan.end());
  double best = scan.front()[0];
  for (int s = 0; s < 12; ++s) {
    // Nelder-Mead on the squared residual, simplex of one scan cell.
    std::array<std::array<double, 3>, 3> v;  // {f, t0, A}
    const double dt = T / (n - 1), dA = (p.La_max - p.La_min) / (n - 1);
    const double t0 = scan[s][1], A = scan[s][2];
    v[0] = {0, t0, A};
    v[1] = {0, t0 + dt, A};
    v[2] = {0, t0, A + dA};
    for (auto& q : v) q[0] = res(q[1], q[2]);
    for (int it = 0; it < 300; ++it) {
      std::sort(v.begin(), v.end());
      const double ct = 0.5 * (v[0][1] + v[1][1]), cA = 0.5 * (v[0][2] + v[1][2]);
      auto at = [&](double c) {
        const double tt = ct + c * (v[2][1] - ct), aa = cA + c * (v[2][2] - cA);
        return std::array<double, 3>{res(tt, aa), tt, aa};
      };
      const auto r = at(-1);
      if (r[0] < v[0][0]) {
        const auto e = at(-2);
        v[2] = e[0] < r[0] ? e : r;
      } else if (r[0] < v[1][0]) {
        v[2] = r;
      } else {
        const auto c = at(0.5);
        if (c[0] < v[2][0]) {
          v[2] = c;
        } else {
          for (int k = 1; k < 3; ++k) {
            v[k][1] = 0.5 * (v[0][1] + v[k][1]);
            v[k][2] = 0.5 * (v[0][2] + v[k][2]);
            v[k][0] = res(v[k][1], v[k][2]);
          }
        }
      }
    }
    for (const auto& q : v) best = std::min(best, q[0]);
  }
  return best;
}

TEST(Deadbeat, FlatGroundCommandHitsTheTarget) {
  const Params p = preset("new");
  for (MotionClass mc : {MotionClass::unit, MotionClass::ramp, MotionClass::accel}) {
    DeadbeatOptions opt;
    opt.motion = mc;
    const double alpha = neutral(p);
    expect_command_hits_target(p, opt, alpha, 0.0, deadbeat_for_dh(p, alpha, kXt, kYt, 0.0, opt));
  }
}

TEST(Deadbeat, BisectionBracketsAgreeWithDirectSimulation) {
  const Params p = preset("new");
  DeadbeatOptions opt;
  opt.motion = MotionClass::accel;
  opt.spring_limit = true;
  ToleranceOptions topt;
  topt.grid_count = 0;
  const TerrainTolerance t = terrain_tolerance(p, kXt, kYt, {topt, opt});
  ASSERT_EQ(t.status, DeadbeatStatus::ok);
  ASSERT_FALSE(t.dh_max_at_search_limit);
  ASSERT_FALSE(t.dh_min_at_search_limit);
  EXPECT_LE(t.dh_max_bracket, 1e-4);
  EXPECT_LE(t.dh_min_bracket, 1e-4);
  EXPECT_GT(t.dh_max, 0.0);
  EXPECT_LT(t.dh_min, 0.0);
  const double alpha = t.alpha_td;
  for (double edge : {t.dh_max, t.dh_min}) {
    const double inward = edge > 0 ? -1e-3 : 1e-3;
    expect_command_hits_target(p, opt, alpha, edge + inward, deadbeat_for_dh(p, alpha, kXt, kYt, edge + inward, opt));
    // Direct search: 1e-3 inside it polishes down to rounding (1e-16 measured); 1e-3 outside it stalls far
    // above that (measured: 2.4e-3 beyond the rise edge, 5.7e-4 beyond the drop edge).
    const double inside = min_residual_by_direct_search(p, opt, alpha, edge + inward);
    const double outside = min_residual_by_direct_search(p, opt, alpha, edge - inward);
    EXPECT_LT(inside, 1e-8) << "edge " << edge;
    EXPECT_GT(outside, 1e-4) << "edge " << edge;
  }
}

TEST(Deadbeat, GridCommandsHitTheTargetBySimulation) {
  const Params p = preset("new");
  DeadbeatOptions opt;
  opt.motion = MotionClass::ramp;
  ToleranceOptions topt;
  topt.grid_lo = -0.06;
  topt.grid_hi = 0.2;
  topt.grid_count = 6;
  topt.search_limit = 0.01;  // the edges are not under test here
  const TerrainTolerance t = terrain_tolerance(p, kXt, kYt, {topt, opt});
  ASSERT_EQ(t.grid.size(), 6u);
  for (const auto& e : t.grid) expect_command_hits_target(p, opt, t.alpha_td, e.dh, e.cmd);
}

TEST(Deadbeat, InitialSetBottomsOutOnFlatGround) {
  // Paper Fig. 5: without precompression the initial set cannot hop without bottoming out the spring.
  const Params p = preset("initial");
  DeadbeatOptions opt;
  opt.motion = MotionClass::accel;
  opt.spring_limit = true;
  const double alpha = neutral(p);
  const DeadbeatCommand c = deadbeat_for_dh(p, alpha, kXt, kYt, 0.0, opt);
  EXPECT_EQ(c.status, DeadbeatStatus::only_bottomed_out);
  // The command it found hits the target but bottoms out, by direct simulation.
  const StepResult r = apex_step(p, kXt, kYt, alpha, ActuatorProfile::step(opt.motion, c.t0, c.A, p.v_max, p.a_max));
  ASSERT_EQ(r.status, StepStatus::ok);
  EXPECT_NEAR(r.xdot, kXt, 1e-9);
  EXPECT_NEAR(r.y, kYt, 1e-9);
  EXPECT_TRUE(r.bottomed_out);
  opt.spring_limit = false;
  expect_command_hits_target(p, opt, alpha, 0.0, deadbeat_for_dh(p, alpha, kXt, kYt, 0.0, opt));
}

TEST(Deadbeat, RiseAboveTheTouchdownHeightIsNoTouchdown) {
  const Params p = preset("new");
  const double alpha = neutral(p);
  // The apex 0.7 - 0.3 m above the new ground is below the TD height (about 0.436 m).
  EXPECT_EQ(deadbeat_for_dh(p, alpha, kXt, kYt, 0.3).status, DeadbeatStatus::no_touchdown);
}

TEST(Deadbeat, UnreachableTargetIsNoSolution) {
  const Params p = preset("new");
  const double alpha = neutral(p);
  // From the target apex, doubling the speed is far outside every reachable region (Figs. 4-6).
  const DeadbeatCommand c = deadbeat_command(p, kXt, kYt, alpha, 2.0, kYt);
  EXPECT_EQ(c.status, DeadbeatStatus::no_solution);
  EXPECT_GT(c.residual, 0.1);
}

// True accelerated limits (OCP with the target as end constraint): the motion it returns, replayed by the
// simulator from the TD after the height change, lands on the target; inside the accelerated step class's
// gap near dh = -0.093 (no step command exists) an arbitrary motion within the same limits still works.
TEST(DeadbeatOcp, TrueLimitsCommandReplaysOntoTheTarget) {
  const Params p = preset("new");
  const double alpha = neutral(p);
  DeadbeatOcpOptions opt;
  opt.ocp.limits = ocp::ActuatorLimits::accel;
  opt.ocp.spring_limit = true;
  DeadbeatOptions step;
  step.motion = MotionClass::accel;
  for (double dh : {0.1, -0.093}) {
    const DeadbeatOcpResult r = deadbeat_ocp_for_dh(p, alpha, kXt, kYt, dh, opt);
    ASSERT_EQ(r.status, DeadbeatStatus::ok) << dh << " " << r.solver_status;
    const ActuatorProfile La = ocp::actuator_profile(r.trajectory);
    EXPECT_EQ(La.position(0), 0.0);
    const StepResult s = apex_step(p, kXt, kYt - dh, alpha, La);
    ASSERT_EQ(s.status, StepStatus::ok);
    EXPECT_NEAR(s.xdot, kXt, 1e-4);
    EXPECT_NEAR(s.y, kYt, 1e-4);
    EXPECT_FALSE(s.bottomed_out);
    EXPECT_LE(ocp::profile_violation(La, s.stance_time, p, ocp::ActuatorLimits::accel).max(), 1e-6);
  }
  EXPECT_NE(deadbeat_for_dh(p, alpha, kXt, kYt, -0.093, step).status, DeadbeatStatus::ok);
  EXPECT_EQ(deadbeat_ocp_for_dh(p, alpha, kXt, kYt, 0.3, opt).status, DeadbeatStatus::no_touchdown);
}

}  // namespace
}  // namespace seahop

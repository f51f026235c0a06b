// Mesh refinement to a stated accuracy: the error estimate against the distance to much finer uniform
// meshes, for every limit set on both parameter presets.
#include <cmath>

#include <gtest/gtest.h>

#include "seahop/models/params.h"
#include "seahop/models/simulator.h"
#include "seahop/ocp/mesh_refinement.h"
#include "../support/sanitizer_pass.h"

namespace seahop::ocp {
namespace {

TEST(MeshRefinement, SplittingAndBisectionKeepTheOldKnots) {
  const std::vector<double> tau{0, 0.25, 1};
  EXPECT_EQ(bisect_all(tau), (std::vector<double>{0, 0.125, 0.25, 0.625, 1}));
  EXPECT_EQ(split_intervals(tau, {false, true}, 4), (std::vector<double>{0, 0.25, 0.4375, 0.625, 0.8125, 1}));
}

TEST(MeshRefinement, TransitionIntervalsAreWhereTheAccelerationSwitches) {
  const Params p = preset("initial");
  StanceTrajectory t;
  t.limits = ActuatorLimits::accel;
  t.z.assign(5, {});
  // bang, switch inside interval 1 (a ramp from +a to -a), bang, cruise
  t.u = {{p.a_max, p.a_max}, {p.a_max, -p.a_max}, {-p.a_max, -p.a_max}, {0, 0}};
  EXPECT_EQ(transition_intervals(t, p), (std::vector<bool>{false, true, false, false}));
}

TEST(MeshRefinement, SwitchIntervalsIncludeAJumpPinnedToAKnot) {
  const Params p = preset("initial");
  StanceTrajectory t;
  t.limits = ActuatorLimits::accel;
  t.z.assign(6, {});
  // bang, jump to cruise at knot 2 (both intervals around it), switch inside interval 3, bang
  t.u = {{p.a_max, p.a_max}, {p.a_max, p.a_max}, {0, 0}, {0, -p.a_max}, {-p.a_max, -p.a_max}};
  EXPECT_EQ(transition_intervals(t, p), (std::vector<bool>{false, false, false, true, false}));
  EXPECT_EQ(switch_intervals(t, p), (std::vector<bool>{false, true, true, true, false}));
  t.limits = ActuatorLimits::ramp;  // L_a' is a state: no jumps at knots
  t.u = {{0, 0}, {0, 0}, {0, 0}, {0, 0}, {0, 0}};
  EXPECT_EQ(switch_intervals(t, p), transition_intervals(t, p));
}

// An extreme optimum (objective 1: apex speed, 2: apex height; sign -1: max, +1: min) refined to tol = 1e-5 from 32
// intervals, against the same problem solved on two uniform meshes, N and 2N intervals (warm from the refined
// motion). The references have an error of their own, bounded by Richardson's difference of the two; the
// refined optimum's true error is at least |refined - ref2N| - |refN - ref2N|, and that must not exceed the
// estimate. Where the refinement converges (`converges`), that error is below tol too; where it stops at
// max_intervals, it must say so.
// N = 1024 for the accelerated limits: with 512 the references' own difference (1.2e-6 on the initial set's
// max speed) hid an estimate of 3.8e-7 for an optimum 8e-7 off (the former 4x first split); 1024/2048 shows
// it. N = 512 for ramp and unit limits: beyond 1024 their references stop converging (the new set's ramp
// max height falls from 1.2088517 on 512 to 1.2088240 on 1024 and 1.2086696 on 2048 intervals, below the
// refined, re-simulated optimum 1.2088530, by growing steps: no discretisation error that shrinks).
// Under the sanitizers only the unit-limit cases run: what the others add is the cost of the reference
// solves; accelerated-limit refinement runs there in BoundaryAccuracy.* and the
// MeshRefinement tests above.
void expect_honest_estimate(const char* set, ActuatorLimits lim, int objective, bool converges = true,
                            double sign = -1) {
  if (lim != ActuatorLimits::unit) {
    SEAHOP_SKIP_IN_SANITIZER_PASS("reference solves; refinement runs in the unit cases, BoundaryAccuracy.*");
  }
  const Params p = preset(set);
  const double xdot = 1.0, y = 0.7;
  const double alpha = neutral_touchdown_angle(p, xdot, y).alpha_td;
  StanceOcpOptions o;
  o.limits = lim;
  const StanceOcp ocp(p, xdot, y, alpha, o);
  AccuracyOptions acc;
  acc.tol = 1e-5;
  acc.max_intervals = 512;
  {
    ApexGoal goal;
    goal.minimise[objective] = sign;
    const StanceSolution coarse = ocp.solve(goal, ocp.passive_guess());
    ASSERT_TRUE(coarse.ok()) << set << " " << objective << ": " << coarse.summary.ipopt_status;
    const RefinedSolution r = refine_to_tolerance(ocp, goal, coarse, acc, ErrorMeasure::objective);
    EXPECT_EQ(r.converged, converges) << set << " " << objective << ": " << r.message;
    EXPECT_EQ(r.converged, r.message.empty());
    ASSERT_TRUE(r.solution.ok());
    ASSERT_TRUE(std::isfinite(r.error_estimate));
    EXPECT_LT(r.solution.verification.apex_error, 1e-6);  // re-simulation of the converged motion
    EXPECT_GT(r.mesh.size(), 33u);
    double ref[2];
    for (int q = 0; q < 2; ++q) {
      StanceOcpOptions fo = o;
      const int n = lim == ActuatorLimits::accel ? 1024 : 512;
      fo.intervals = q == 0 ? n : 2 * n;
      const StanceSolution f = StanceOcp(p, xdot, y, alpha, fo).solve(goal, r.solution.trajectory, true);
      ASSERT_TRUE(f.ok()) << set << " " << objective << " on " << fo.intervals << ": " << f.summary.ipopt_status;
      ref[q] = f.apex[objective];
    }
    const double actual = std::abs(r.solution.apex[objective] - ref[1]), ref_error = std::abs(ref[0] - ref[1]);
    EXPECT_LE(actual - ref_error, r.error_estimate)
        << set << " " << objective << ": actual " << actual << ", reference error " << ref_error;
    if (converges) {
      EXPECT_LE(actual - ref_error, acc.tol);
      EXPECT_LE(r.error_estimate, acc.tol);
    }
    // Where switches dominate (accel, ramp), the refined mesh is far more accurate than the 32-interval one.
    if (lim != ActuatorLimits::unit) {
      EXPECT_GT(std::abs(coarse.apex[objective] - ref[1]), 2 * actual) << set << " " << objective;
    }
  }
}

TEST(MeshRefinement, EstimateBoundsTheErrorInitialAccelSpeed) { expect_honest_estimate("initial", ActuatorLimits::accel, 1); }
TEST(MeshRefinement, EstimateBoundsTheErrorInitialAccelHeight) { expect_honest_estimate("initial", ActuatorLimits::accel, 2); }
TEST(MeshRefinement, EstimateBoundsTheErrorInitialRamp) { expect_honest_estimate("initial", ActuatorLimits::ramp, 1); }
TEST(MeshRefinement, EstimateBoundsTheErrorInitialUnit) {
  expect_honest_estimate("initial", ActuatorLimits::unit, 1, true, +1);  // min speed
}
TEST(MeshRefinement, EstimateBoundsTheErrorNewAccel) { expect_honest_estimate("new", ActuatorLimits::accel, 2); }
TEST(MeshRefinement, EstimateBoundsTheErrorNewRamp) { expect_honest_estimate("new", ActuatorLimits::ramp, 2); }
// The new set's max-speed optimum under unit limits converges at second order over the whole stance (no
// switch to resolve): 512 intervals leave an estimate of 5e-5, and the refinement reports that it stopped.
TEST(MeshRefinement, EstimateBoundsTheErrorNewUnitStopsAndSaysSo) {
  expect_honest_estimate("new", ActuatorLimits::unit, 1, false);
}

}  // namespace
}  // namespace seahop::ocp

// The OCP boundary against independent truth: the simulator (every vertex re-simulated) and the sampled
// accelerated family, whose motions all satisfy the accelerated limits and so must lie inside.
#include <gtest/gtest.h>

#include "seahop/models/params.h"
#include "seahop/reach/boundary.h"
#include "seahop/reach/boundary_compare.h"

namespace seahop {
namespace {

BoundaryOptions coarse(ocp::ActuatorLimits lim, bool spring_limit) {
  BoundaryOptions o;
  o.points = 24;
  o.ocp.intervals = 24;
  o.ocp.limits = lim;
  o.ocp.spring_limit = spring_limit;
  o.probe = false;
  return o;
}

TEST(Boundary, AcceleratedFamilyLiesInsideTheAcceleratedLimitsBoundary) {
  const Params p = preset("initial");
  const BoundaryOptions o = coarse(ocp::ActuatorLimits::accel, false);
  const BoundaryResult b = trace_boundary(p, o);
  ASSERT_EQ(b.status, "ok");
  ASSERT_EQ(b.region.status(), RegionStatus::ok);
  EXPECT_EQ(b.failed_rays, 0);
  EXPECT_GE(b.vertices.size(), 24u);
  // Every accepted vertex was re-simulated by the event-located simulator.
  EXPECT_LT(b.max_apex_error, 1e-4);
  EXPECT_LT(b.max_limit_violation, 1e-6);
  for (const auto& s : b.solves) EXPECT_TRUE(s.ok) << s.role << " " << s.index << ": " << s.status;

  FamilyGrid g;
  g.n_t0 = 11;
  g.n_A = 11;
  const FamilyComparison c = compare_with_family(p, o, b, MotionClass::accel, g);
  ASSERT_GT(c.admitted, 100);
  // A family motion is an admissible motion, so its apex is in the true set; the traced polygon is inscribed
  // in the true boundary, so family points on the true boundary (the t0 = 0 column at large |A|) may fall
  // outside by the chord's sag only: at most a few, and all within 1e-3.
  EXPECT_GE(c.inclusion, 0.95);
  EXPECT_LE(c.admitted - c.inside, 6);
  EXPECT_EQ(c.outside_beyond_tol, 0);
  EXPECT_LT(c.max_outside_distance, 1e-3);
  EXPECT_GT(c.area_ratio, 1.0);
}

TEST(Boundary, RefinementRaysCoverTheReachableFamilyPoints) {
  // Family points that the base polygon leaves outside get rays of their own; the new vertices are verified
  // optima like the others, so afterwards no family point is outside and the verification still holds.
  const Params p = preset("initial");
  BoundaryOptions o = coarse(ocp::ActuatorLimits::accel, false);
  o.points = 16;
  o.ocp.intervals = 16;
  ApexStart start;
  start.xdot = o.xdot;
  start.y = o.y;
  start.alpha_td = neutral_touchdown_angle(p, o.xdot, o.y).alpha_td;
  o.alpha_td = start.alpha_td;
  FamilyGrid g;
  g.n_t0 = 9;
  g.n_A = 9;
  const std::vector<FamilyPoint> pts = sample_family(p, start, MotionClass::accel, g);
  o.refine_targets = admitted_apexes(pts, false);
  const BoundaryResult b = trace_boundary(p, o);
  ASSERT_EQ(b.status, "ok");
  ASSERT_EQ(b.region.status(), RegionStatus::ok);
  const BoundaryRefinement& f = b.refinement;
  EXPECT_EQ(f.targets, static_cast<int>(o.refine_targets.size()));
  EXPECT_GT(f.outside_before, 0);  // 16 rays on 16 intervals miss some
  EXPECT_GT(f.rays, 0);
  EXPECT_GE(f.extra_solves, f.rays);
  EXPECT_LE(f.rays, o.refine_budget);
  // What is left outside is a family point on the true boundary that even the 4x mesh stops short of (the
  // transcription's set is slightly smaller than the true one): reported as a short ray, and within 1e-5.
  EXPECT_LT(f.outside_after, f.outside_before);
  EXPECT_LE(f.outside_after, f.short_rays + f.failed_rays);
  EXPECT_LT(f.max_outside_after, 1e-5);
  EXPECT_LT(b.max_apex_error, 1e-4);
  EXPECT_LT(b.max_limit_violation, 1e-6);
  int refine = 0;
  for (const auto& s : b.solves) refine += s.role == "refine" ? 1 : 0;
  EXPECT_GE(refine, f.rays);
  const FamilyComparison c =
      compare_with_family(b, pts, false, Region::concave_hull(o.refine_targets), "accel");
  EXPECT_GE(c.inside, c.admitted - f.outside_after);
  EXPECT_EQ(c.outside_beyond_tol, 0);
  EXPECT_LT(c.max_outside_distance, 1e-5);
}

TEST(Boundary, StepLengthRangeIsVerifiedAndOrdered) {
  const Params p = preset("new");
  BoundaryOptions o = coarse(ocp::ActuatorLimits::accel, true);
  o.points = 8;
  const BoundaryResult b = trace_boundary(p, o);
  ASSERT_EQ(b.status, "ok");
  const auto r = step_length_ranges(p, o, b, {b.center});
  ASSERT_EQ(r.size(), 1u);
  ASSERT_TRUE(r[0].ok) << r[0].status_min << " " << r[0].status_max;
  EXPECT_LE(r[0].x_min, r[0].x_max);
  EXPECT_LT(r[0].apex_error, 1e-4);
}

TEST(Boundary, EmptySetIsAStatusWithReasons) {
  // The initial set bottoms the spring out whatever the accelerated-limits actuator does (the paper needs
  // 6 cm of precompression for a jump without bottoming out): no crash, an empty region and the reasons.
  const Params p = preset("initial");
  BoundaryOptions o = coarse(ocp::ActuatorLimits::accel, true);
  o.ocp.intervals = 12;
  o.max_attempts = 1;
  const BoundaryResult b = trace_boundary(p, o);
  EXPECT_EQ(b.status, "infeasible");
  EXPECT_TRUE(b.vertices.empty());
  EXPECT_EQ(b.area, 0.0);
  ASSERT_EQ(b.solves.size(), 4u);
  for (const auto& s : b.solves) {
    EXPECT_FALSE(s.ok);
    EXPECT_EQ(s.attempts, 1);
    EXPECT_EQ(s.failed_attempts.size(), 1u);
  }
  EXPECT_FALSE(b.warnings.empty());
}

}  // namespace
}  // namespace seahop

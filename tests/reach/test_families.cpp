// Sampled families against physics and against each other: the classes nest as their limits say, the
// spring-limit filter agrees with the simulated spring length, motions after take-off change nothing.
#include <gtest/gtest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "seahop/reach/families.h"
#include "seahop/region/region_io.h"

using namespace seahop;

namespace {

ApexStart neutral_start(const Params& p) {
  const NeutralResult n = neutral_touchdown_angle(p, 1.0, 0.7);
  EXPECT_TRUE(n.ok);
  return {1.0, 0.7, n.alpha_td};
}

FamilyGrid coarse() {
  FamilyGrid g;
  g.n_t0 = 13;
  g.n_A = 13;
  return g;
}

// Largest distance between corresponding grid nodes of two families (both ok), and the region Hausdorff
// distance of their concave hulls.
std::pair<double, double> family_gap(const FamilyRegions& a, const FamilyRegions& b) {
  double node = 0;
  for (size_t i = 0; i < a.points.size(); ++i)
    if (a.points[i].status == StepStatus::ok && b.points[i].status == StepStatus::ok)
      node = std::max(node, std::hypot(a.points[i].xdot - b.points[i].xdot, a.points[i].y - b.points[i].y));
  return {node, hausdorff_distance(a.concave[0], b.concave[0])};
}

}  // namespace

TEST(Families, RampConvergesToUnitAsVmaxGrows) {
  Params p = preset("initial");
  const ApexStart s = neutral_start(p);
  FamilyGrid g = coarse();
  g.t0_max = passive_stance_time(p, s);
  const FamilyRegions unit = family_regions(p, s, MotionClass::unit, g);
  double prev_node = 1e9, prev_h = 1e9;
  for (double v : {0.5, 5.0, 50.0, 500.0}) {
    p.v_max = v;
    const FamilyRegions ramp = family_regions(p, s, MotionClass::ramp, g);
    const auto [node, h] = family_gap(ramp, unit);
    EXPECT_LT(node, prev_node) << v;
    EXPECT_LT(h, prev_h * 1.0001) << v;
    prev_node = node;
    prev_h = h;
    if (v == 500.0) {
      // A 0.1 m ramp at 500 m/s takes 0.2 ms: nearly a jump.
      EXPECT_LT(node, 2e-3);
      const RegionComparison c = compare_regions(ramp.concave[0], unit.concave[0]);
      EXPECT_GT(c.intersection_area, 0.97 * unit.concave[0].area());
    }
  }
}

TEST(Families, AcceleratedConvergesToRampAsAmaxGrows) {
  Params p = preset("new");
  const ApexStart s = neutral_start(p);
  FamilyGrid g = coarse();
  g.t0_max = passive_stance_time(p, s);
  const FamilyRegions ramp = family_regions(p, s, MotionClass::ramp, g);
  double prev = 1e9;
  for (double a : {60.0, 600.0, 6000.0, 60000.0}) {
    p.a_max = a;
    const FamilyRegions accel = family_regions(p, s, MotionClass::accel, g);
    const auto [node, h] = family_gap(accel, ramp);
    EXPECT_LT(node, prev) << a;
    prev = node;
    if (a == 60000.0) {
      EXPECT_LT(node, 1e-3);
      EXPECT_LT(h, 5e-3);
    }
  }
}

TEST(Families, SlowerActuatorsReachLess) {
  // Each accelerated step is also a feasible ramp-limited motion, so (up to sampling) its apexes lie in
  // the ramp family's hull; likewise ramp inside unit.
  const Params p = preset("initial");
  const ApexStart s = neutral_start(p);
  const FamilyGrid g = coarse();
  const FamilyRegions unit = family_regions(p, s, MotionClass::unit, g);
  const FamilyRegions ramp = family_regions(p, s, MotionClass::ramp, g);
  const FamilyRegions accel = family_regions(p, s, MotionClass::accel, g);
  EXPECT_LT(accel.concave[0].area(), ramp.concave[0].area());
  EXPECT_LT(ramp.concave[0].area(), unit.concave[0].area());
  EXPECT_GT(compare_regions(accel.concave[0], ramp.concave[0]).intersection_area, 0.9 * accel.concave[0].area());
}

TEST(Families, SpringLimitFilterAgreesWithSimulatedSpringLength) {
  const Params p = preset("new");
  const ApexStart s = neutral_start(p);
  const FamilyGrid g = coarse();
  const FamilyRegions f = family_regions(p, s, MotionClass::accel, g);
  const nlohmann::json j = to_json(f, p);
  const auto& pts = j["limit"]["points"];
  ASSERT_EQ(pts.size(), f.points.size());
  int excluded = 0, admitted = 0;
  for (size_t i = 0; i < f.points.size(); ++i) {
    const auto& q = f.points[i];
    if (q.status != StepStatus::ok) continue;
    // Re-simulate with the trajectory recorded: the reported minimum bounds every sample from below.
    StepOptions opt;
    opt.record_trajectory = true;
    const StepResult r = apex_step(p, s.xdot, s.y, s.alpha_td,
                                   ActuatorProfile::accelerated_step(q.t0, q.A, p.v_max, p.a_max), opt);
    double lo = 1e9;
    for (const auto& smp : r.trajectory) lo = std::min(lo, smp.Lk);
    EXPECT_LE(q.min_spring_length, lo + 1e-12);
    const bool below = q.min_spring_length < p.Lk_min;
    EXPECT_EQ(pts[i]["status"] == "bottomed_out", below) << i;
    EXPECT_DOUBLE_EQ(pts[i]["min_spring_length"].get<double>(), q.min_spring_length);
    (below ? excluded : admitted)++;
  }
  EXPECT_GT(excluded, 0);
  EXPECT_GT(admitted, 0);
  EXPECT_EQ(admitted_apexes(f.points, true).size(), static_cast<size_t>(admitted));
  EXPECT_LT(f.concave[1].area(), f.concave[0].area());
}

TEST(Families, MotionStartingAfterTakeOffEqualsThePassiveMap) {
  const Params p = preset("initial");
  const ApexStart s = neutral_start(p);
  const double T = passive_stance_time(p, s);
  const StepResult passive = apex_step(p, s.xdot, s.y, s.alpha_td, ActuatorProfile::none());
  FamilyGrid g = coarse();
  g.t0_max = 1.5 * T;
  // The integration stops at the motion's start, which shapes the last steps before it (they are sized to land
  // on it): the late map and the passive one are two step sequences of the same equations, each accurate to
  // ~1e-10 at the default tolerance. They agree to that, ten times below the 1e-9 every apex is held to.
  for (MotionClass m : {MotionClass::unit, MotionClass::ramp, MotionClass::accel}) {
    int late = 0;
    for (const auto& q : sample_family(p, s, m, g))
      if (q.t0 > T) {
        ++late;
        EXPECT_EQ(q.status, StepStatus::ok);
        EXPECT_NEAR(q.xdot, passive.xdot, 1e-10);
        EXPECT_NEAR(q.y, passive.y, 1e-10);
        EXPECT_NEAR(q.x, passive.x, 1e-10);
      }
    EXPECT_GT(late, 0);
  }
}

TEST(Families, HullsContainEveryAdmittedPointAndThreadsDoNotChangeResults) {
  const Params p = preset("new");
  const ApexStart s = neutral_start(p);
  FamilyGrid g = coarse();
  const FamilyRegions one = family_regions(p, s, MotionClass::ramp, g);
  g.workers = 3;
  const auto three = sample_family(p, s, MotionClass::ramp, g);
  for (size_t i = 0; i < three.size(); ++i) EXPECT_EQ(three[i].y, one.points[i].y);
  for (int lim = 0; lim < 2; ++lim)
    for (const auto& [x, y] : admitted_apexes(one.points, lim == 1)) {
      EXPECT_TRUE(one.convex[lim].contains(x, y));
      EXPECT_TRUE(one.concave[lim].contains(x, y) || one.concave[lim].distance_to_boundary(x, y) < 1e-12);
    }
}

TEST(Families, MinimumPassivePrecompressionIsTheBottomingThreshold) {
  const Params base = preset("initial");
  const double pc = min_precompression_passive(base, 1.0, 0.7);
  ASSERT_TRUE(std::isfinite(pc));
  // The paper's sweep (0, 2, ..., 8 cm) first succeeds at 6 cm: the threshold lies in (4, 6] cm.
  EXPECT_GT(pc, 0.04);
  EXPECT_LE(pc, 0.06);
  for (double d : {-2e-4, 2e-4}) {
    Params p = base;
    set_param(p, "precompression", pc + d);
    const NeutralResult n = neutral_touchdown_angle(p, 1.0, 0.7);
    const StepResult r = apex_step(p, 1.0, 0.7, n.alpha_td, ActuatorProfile::none());
    EXPECT_EQ(r.bottomed_out, d < 0) << d;
  }
}

// The initial set without precompression bottoms out its spring on every jump (paper Fig. 5): the regions
// under the spring limit are empty for that reason, named so, while the same steps without the limit make a
// region. With every step failing instead (an apex too low to land from) the region says all_failed.
TEST(Families, EmptyForTheSpringLimitIsNamedApartFromFailedSteps) {
  const Params p = preset("initial");
  FamilyGrid g;
  g.n_t0 = 5;
  g.n_A = 5;
  const FamilyRegions f = family_regions(p, neutral_start(p), MotionClass::accel, g);
  int completed = 0;
  for (const auto& q : f.points)
    if (q.status == StepStatus::ok) {
      ++completed;
      EXPECT_LT(q.min_spring_length, p.Lk_min);  // the simulated spring, independently of the filter
    }
  ASSERT_GT(completed, 0);
  EXPECT_EQ(f.concave[1].status(), RegionStatus::empty_spring_travel_exceeded);
  EXPECT_EQ(f.convex[1].status(), RegionStatus::empty_spring_travel_exceeded);
  EXPECT_EQ(f.concave[0].status(), RegionStatus::ok);
  EXPECT_GT(f.concave[0].area(), 0);
  RegionStatus back = RegionStatus::ok;
  ASSERT_TRUE(region_status_from_string("empty_spring_travel_exceeded", &back));  // region.json reads back
  EXPECT_EQ(back, RegionStatus::empty_spring_travel_exceeded);

  g.t0_min = 0;  // the passive step fails too: no default start-time range
  g.t0_max = 0.1;
  const FamilyRegions low = family_regions(p, {1.0, 0.3, 100 * M_PI / 180}, MotionClass::accel, g);  // foot below ground
  for (const auto& q : low.points) EXPECT_NE(q.status, StepStatus::ok);
  EXPECT_EQ(low.concave[0].status(), RegionStatus::all_failed);
  EXPECT_EQ(low.concave[1].status(), RegionStatus::all_failed);
}

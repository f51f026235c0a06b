// The OCP boundary against independent truth: the simulator (every vertex re-simulated) and the sampled
// accelerated family, whose motions all satisfy the accelerated limits and so must lie inside.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include <gtest/gtest.h>

#include "seahop/models/params.h"
#include "seahop/reach/boundary.h"
#include "seahop/reach/boundary_compare.h"
#include "../support/sanitizer_pass.h"

namespace seahop {
namespace {

BoundaryOptions coarse(ocp::ActuatorLimits lim, bool spring_limit) {
  BoundaryOptions o;
  o.points = 24;
  o.ocp.intervals = 24;
  o.ocp.limits = lim;
  o.ocp.spring_limit = spring_limit;
  o.probe = false;
  // These tests check the tracers' logic on a coarse fixed mesh; the accuracy tests below check the mesh
  // refinement and its error estimate.
  o.accuracy.mode = ocp::MeshMode::uniform;
  o.accuracy.estimate = false;
  return o;
}

// The boundary's apex at the neutral touchdown angle (set in `o` too) and the accelerated family sampled from
// there on an n x n grid.
ApexStart neutral_start(const Params& p, BoundaryOptions& o) {
  ApexStart start;
  start.xdot = o.xdot;
  start.y = o.y;
  start.alpha_td = neutral_touchdown_angle(p, o.xdot, o.y).alpha_td;
  o.alpha_td = start.alpha_td;
  return start;
}
std::vector<FamilyPoint> accel_family(const Params& p, const ApexStart& start, int n) {
  FamilyGrid g;
  g.n_t0 = n;
  g.n_A = n;
  return sample_family(p, start, MotionClass::accel, g);
}

TEST(Boundary, AcceleratedFamilyLiesInsideTheAcceleratedLimitsBoundary) {
  const Params p = preset("initial");
  const BoundaryOptions o = coarse(ocp::ActuatorLimits::accel, false);
  const BoundaryResult b = trace_boundary(p, o);
  ASSERT_EQ(b.status, BoundaryStatus::ok);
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

// The polygon's chord-sag estimate against a finer trace of the same discrete set (the same fixed mesh, so
// the vertices of both lie on one boundary and differ by the polygon alone): every vertex of the 4x finer
// polygon lies inside the coarse one or within the coarse polygon's max_chord_sag of it, and the finer
// polygon's own estimate is smaller. The polygon's estimate is the larger of its vertex and sag estimates.
TEST(BoundaryAccuracy, ChordSagCoversTheCurveBetweenVerticesAndShrinksWithMorePoints) {
  SEAHOP_SKIP_IN_SANITIZER_PASS("a 96-ray reference trace; every boundary test here computes the chord sag");
  const Params p = preset("initial");
  BoundaryOptions o = coarse(ocp::ActuatorLimits::accel, false);
  o.points = 24;
  const BoundaryResult b = trace_boundary(p, o);
  o.points = 96;
  const BoundaryResult fine = trace_boundary(p, o);
  ASSERT_EQ(b.status, BoundaryStatus::ok);
  ASSERT_EQ(fine.status, BoundaryStatus::ok);
  ASSERT_TRUE(std::isfinite(b.accuracy.max_chord_sag));
  EXPECT_GT(b.accuracy.max_chord_sag, 0.0);
  double beyond = 0;
  for (const auto& [x, y] : fine.vertices)
    if (!b.region.contains(x, y)) beyond = std::max(beyond, b.region.distance_to_boundary(x, y));
  EXPECT_GT(beyond, 0.0);  // the coarse polygon does cut the curve
  EXPECT_LE(beyond, b.accuracy.max_chord_sag) << "coarse sag " << b.accuracy.max_chord_sag;
  EXPECT_LT(fine.accuracy.max_chord_sag, 0.5 * b.accuracy.max_chord_sag);
  std::printf("chord sag: 24 points %.3g (finer vertices beyond it by %.3g), 96 points %.3g\n",
              b.accuracy.max_chord_sag, beyond, fine.accuracy.max_chord_sag);
  // Without a vertex estimate (estimate off) the polygon has none either; with one, it is the larger.
  EXPECT_TRUE(std::isnan(b.accuracy.max_vertex_error));
  EXPECT_TRUE(std::isnan(b.accuracy.max_error_estimate));
}

// Vertices by their switching structure against the collocation refined to tol on the same rays: where the
// structure is certified, the two vertices differ by no more than their two error estimates (the
// collocation's, checked against finer meshes in tests/ocp; the structure's, the event-located
// re-simulation's distance, below 1e-7), and the rest fall back to the mesh refinement. The structure
// vertex against the collocation refined to 1e-7 is tests/ocp/test_switching.cpp's.
TEST(BoundaryStructure, CertifiedVerticesAgreeWithTheRefinedCollocation) {
  SEAHOP_SKIP_IN_SANITIZER_PASS("two refined traces; the structure solve and its certificate run in Switching.*");
  const Params p = preset("initial");
  BoundaryOptions o;
  o.points = 4;
  o.probe = false;
  const BoundaryResult ref = trace_boundary(p, o);
  o.structure_vertices = true;
  const BoundaryResult st = trace_boundary(p, o);
  ASSERT_EQ(ref.status, BoundaryStatus::ok);
  ASSERT_EQ(st.status, BoundaryStatus::ok);
  ASSERT_EQ(st.solves.size(), ref.solves.size());
  int structured = 0;
  for (size_t i = 0; i < st.solves.size(); ++i) {
    const BoundarySolve &a = st.solves[i], &b = ref.solves[i];
    ASSERT_EQ(a.role, b.role);
    ASSERT_EQ(a.ok, b.ok);
    EXPECT_TRUE(b.structure.empty());
    if (a.structure.empty() || !a.ok) continue;
    ++structured;
    EXPECT_LT(a.error_estimate, 1e-7) << a.structure;
    EXPECT_LT(a.limit_violation, 1e-9) << a.structure;
    const double d = std::hypot(a.apex[1] - b.apex[1], a.apex[2] - b.apex[2]);
    EXPECT_LE(d, a.error_estimate + b.error_estimate) << a.role << " " << a.index << ": " << a.structure;
  }
  EXPECT_GE(structured, 4);  // the rays' vertices
}

// A boundary refined to tol: every vertex carries an estimate below tol, its mesh is finer than the start,
// and the converged motions re-simulate to within 1e-6 of their apexes (the 32-interval start: 1e-4). The
// estimate itself is checked against much finer uniform meshes in tests/ocp/test_mesh_refinement.cpp.
TEST(BoundaryAccuracy, EveryVertexIsRefinedBelowTolAndResimulatesTo1e6) {
  const Params p = preset("initial");
  BoundaryOptions o;
  o.points = 3;
  o.probe = false;
  o.accuracy.tol = 1e-5;
  const BoundaryResult b = trace_boundary(p, o);
  ASSERT_EQ(b.status, BoundaryStatus::ok);
  ASSERT_EQ(b.vertex_error.size(), b.vertices.size());
  EXPECT_GE(b.vertices.size(), 5u);
  for (double e : b.vertex_error) EXPECT_LE(e, o.accuracy.tol);  // false for NaN too
  EXPECT_LE(b.accuracy.max_vertex_error, o.accuracy.tol);
  EXPECT_EQ(b.accuracy.max_error_estimate, std::max(b.accuracy.max_vertex_error, b.accuracy.max_chord_sag));
  EXPECT_GT(b.accuracy.intervals_min, o.ocp.intervals);
  EXPECT_EQ(b.accuracy.method, "adaptive");
  int vertices = 0;
  for (const BoundarySolve& s : b.solves) {
    if (s.role != "ray" && s.role != "extreme") continue;
    ASSERT_TRUE(s.ok);
    EXPECT_LT(s.apex_error, 1e-6) << s.role << " " << s.index;
    EXPECT_LT(s.limit_violation, 1e-6);
    ++vertices;
  }
  EXPECT_GE(vertices, 7);
}

// The same boundary from 1 and 2 workers: every vertex, its error estimate, every solve record and warning, bit
// for bit.
void expect_identical(const BoundaryResult& a, const BoundaryResult& b) {
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  for (size_t i = 0; i < a.vertices.size(); ++i) {
    EXPECT_EQ(a.vertices[i], b.vertices[i]) << a.trace << " vertex " << i;
    EXPECT_EQ(a.ray_apex[i][0], b.ray_apex[i][0]);
  }
  ASSERT_EQ(a.vertex_error.size(), b.vertex_error.size());
  for (size_t i = 0; i < a.vertex_error.size(); ++i)  // NaN (no estimate) on both sides counts as equal
    if (!std::isnan(a.vertex_error[i]) || !std::isnan(b.vertex_error[i])) {
      EXPECT_EQ(a.vertex_error[i], b.vertex_error[i]) << a.trace << " vertex " << i;
    }
  ASSERT_EQ(a.solves.size(), b.solves.size());
  for (size_t i = 0; i < a.solves.size(); ++i) {
    EXPECT_EQ(a.solves[i].role, b.solves[i].role);
    EXPECT_EQ(a.solves[i].iterations, b.solves[i].iterations);
    EXPECT_EQ(a.solves[i].failed_attempts, b.solves[i].failed_attempts);
    EXPECT_EQ(a.solves[i].apex, b.solves[i].apex);
  }
  EXPECT_EQ(a.warnings, b.warnings);
}

// Worker processes: the ray chains, the sag-ray batch, the probes and the sweep's chains run in 2 processes,
// their results come back through pipes; the vertices are the same bit for bit as on 1 (in this process).
TEST(BoundaryThreads, OneAndTwoWorkersGiveIdenticalVertices) {
  SEAHOP_SKIP_IN_SANITIZER_PASS("worker processes and their task order run in RunInProcesses.* (tests/parallel), "
                                "the boundary's solves on one worker in Boundary.*");
  const Params p = preset("initial");
  BoundaryOptions o = coarse(ocp::ActuatorLimits::accel, false);
  o.points = 12;  // 8 rays in two chains, then a batch of 4 sag rays
  o.ocp.intervals = 16;
  o.probe = true;
  std::vector<BoundaryResult> rays, sweeps;
  for (int threads : {1, 2}) {
    o.workers = threads;
    rays.push_back(trace_boundary(p, o));
    sweeps.push_back(slice_boundary(p, o, 4));
  }
  for (const auto* pair : {&rays, &sweeps}) {
    const BoundaryResult &a = (*pair)[0], &b = (*pair)[1];
    ASSERT_EQ(a.status, BoundaryStatus::ok);
    ASSERT_EQ(a.vertices.size(), b.vertices.size());
    EXPECT_GE(a.vertices.size(), 8u);
    expect_identical(a, b);
  }
}

// The adaptive mesh's batches (coarse chains, then every vertex refined in one batch; refinement rays one
// per gap and round, their probes and first propagation steps) on 1 and 2 workers: the same vertices, error
// estimates and solve records, bit for bit.
TEST(BoundaryThreads, AdaptiveMeshAndRefinementRoundsGiveIdenticalVertices) {
  SEAHOP_SKIP_IN_SANITIZER_PASS("worker processes and their task order run in RunInProcesses.* (tests/parallel), "
                                "the adaptive mesh in BoundaryAccuracy.*, refinement rounds in Boundary.Refinement*");
  const Params p = preset("initial");
  BoundaryOptions o;
  o.points = 8;
  o.probe = true;
  o.accuracy.tol = 1e-5;
  const ApexStart start = neutral_start(p, o);
  o.refine_targets = admitted_apexes(accel_family(p, start, 5), false);
  o.refine_budget = 6;
  std::vector<BoundaryResult> rays, sweeps;
  for (int threads : {1, 2}) {
    o.workers = threads;
    rays.push_back(trace_boundary(p, o));
    sweeps.push_back(slice_boundary(p, o, 3));
  }
  EXPECT_GT(rays[0].refinement.rays, 0);
  for (const auto* pair : {&rays, &sweeps}) {
    const BoundaryResult &a = (*pair)[0], &b = (*pair)[1];
    ASSERT_EQ(a.status, BoundaryStatus::ok);
    ASSERT_EQ(a.vertices.size(), b.vertices.size());
    expect_identical(a, b);
    for (size_t i = 0; i < a.vertices.size(); ++i) {
      EXPECT_LE(a.vertex_error[i], o.accuracy.tol);
      EXPECT_EQ(a.ray_motions[i].intervals(), b.ray_motions[i].intervals());
    }
  }
}

// Vertical extent [lo, hi] of a polygon on the line xdot = c (edge crossings).
std::pair<double, double> extent_at(const std::vector<Point2>& ring, double c) {
  double lo = INFINITY, hi = -INFINITY;
  for (size_t i = 0; i < ring.size(); ++i) {
    const Point2 &a = ring[i], &b = ring[(i + 1) % ring.size()];
    if ((a.first < c) == (b.first < c)) continue;
    const double y = a.second + (b.second - a.second) * (c - a.first) / (b.first - a.first);
    lo = std::min(lo, y);
    hi = std::max(hi, y);
  }
  return {lo, hi};
}

// The two tracers are independent methods on the same problem: the sweep maximises and minimises the apex
// height at fixed speeds, the rays maximise the distance along directions. Each sweep optimum bounds the ray
// polygon at its speed (the polygon is inscribed in the true set, so it cannot rise above the highest
// reachable apex), and the ray polygon reaches it to within its chord sag.
TEST(Boundary, SweepAndRaysAgree) {
  const Params p = preset("initial");
  BoundaryOptions o = coarse(ocp::ActuatorLimits::accel, false);
  o.points = 32;
  const BoundaryResult rays = trace_boundary(p, o);
  const BoundaryResult sweep = slice_boundary(p, o, 12);
  ASSERT_EQ(rays.status, BoundaryStatus::ok);
  ASSERT_EQ(sweep.status, BoundaryStatus::ok);
  EXPECT_EQ(sweep.trace, "sweep");
  ASSERT_EQ(sweep.region.status(), RegionStatus::ok);
  EXPECT_EQ(sweep.failed_rays, 0);
  EXPECT_LT(sweep.max_apex_error, 1e-4);
  EXPECT_LT(sweep.max_limit_violation, 1e-6);
  ASSERT_EQ(sweep.slices.size(), 12u);
  double worst_above = -INFINITY, worst_below = -INFINITY;
  const std::vector<Point2>& v = rays.vertices;
  const size_t n = v.size();
  auto turn = [&](size_t i) {  // exterior angle of the ray polygon at vertex i
    const Point2 &a = v[(i + n - 1) % n], &b = v[i], &c = v[(i + 1) % n];
    const double ux = b.first - a.first, uy = b.second - a.second, wx = c.first - b.first, wy = c.second - b.second;
    return std::abs(std::atan2(ux * wy - uy * wx, ux * wx + uy * wy));
  };
  // The sag of a chord of length len over an arc turning by theta is len * theta / 8 for a circle; the
  // bound uses the exterior angles at both ends of the nearest edge (theta each for a regular polygon on a
  // circle), twice the circular sag.
  auto sag_bound = [&](double x, double y) {
    double best = INFINITY, bound = 0;
    for (size_t i = 0; i < n; ++i) {
      const Point2 &a = v[i], &b = v[(i + 1) % n];
      const double ex = b.first - a.first, ey = b.second - a.second, len = std::hypot(ex, ey);
      const double t = std::clamp(((x - a.first) * ex + (y - a.second) * ey) / (len * len), 0.0, 1.0);
      const double d = std::hypot(x - a.first - t * ex, y - a.second - t * ey);
      if (d < best) best = d, bound = len * (turn(i) + turn((i + 1) % n)) / 8;
    }
    return bound;
  };
  for (const SpeedSlice& l : sweep.slices) {
    ASSERT_TRUE(l.ok_min && l.ok_max) << l.xdot;
    EXPECT_LT(l.y_min, l.y_max);
    const auto [lo, hi] = extent_at(rays.vertices, l.xdot);
    worst_above = std::max({worst_above, hi - l.y_max, l.y_min - lo});  // polygon beyond an optimum
    // An optimum outside the polygon is so by the sag of the polygon's chord there (a distance, not a
    // vertical gap: near the steep min-speed end a small sag is a large vertical one).
    for (double y : {l.y_min, l.y_max})
      if (!rays.region.contains(l.xdot, y))
        worst_below = std::max(worst_below, rays.region.distance_to_boundary(l.xdot, y) / sag_bound(l.xdot, y));
  }
  EXPECT_LT(worst_above, 1e-6);
  EXPECT_LT(worst_below, 1.0);  // as a fraction of the chord-sag bound
  const RegionComparison c = compare_regions(rays.region, sweep.region);
  EXPECT_NEAR(c.area_a / c.area_b, 1.0, 0.02);
  EXPECT_GT(c.intersection_area, 0.98 * std::max(c.area_a, c.area_b));
  // Both polygons are monotone in speed: no sweep line cuts either twice.
  EXPECT_TRUE(rays.cut_twice_at.empty());
  EXPECT_TRUE(sweep.cut_twice_at.empty());
}

// New set, unit limits: the landscape has several branches of local optima, and the sweep finds a lower one
// than the rays. Refinement rays through the sweep's vertices (warm from the sweep's motions) reach them, and
// branch propagation moves their neighbours out too: the refined polygon covers every sweep vertex and is
// larger than the unrefined rays' polygon, with every vertex still verified by re-simulation.
TEST(Boundary, SweepVerticesAndBranchPropagationExtendTheRays) {
  const Params p = preset("new");
  BoundaryOptions o = coarse(ocp::ActuatorLimits::unit, false);
  o.points = 16;
  o.ocp.intervals = 16;
  const BoundaryResult sweep = slice_boundary(p, o, 8);
  const BoundaryResult rays = trace_boundary(p, o);
  ASSERT_EQ(sweep.status, BoundaryStatus::ok);
  ASSERT_EQ(rays.status, BoundaryStatus::ok);
  o.refine_targets = sweep.vertices;
  o.refine_motions = sweep.ray_motions;
  const BoundaryResult refined = trace_boundary(p, o);
  ASSERT_EQ(refined.status, BoundaryStatus::ok);
  EXPECT_GT(refined.refinement.outside_before, 0);
  EXPECT_EQ(refined.refinement.outside_after, 0);
  EXPECT_GT(refined.refinement.propagated, 0);
  EXPECT_GT(refined.area, rays.area);
  EXPECT_LT(refined.max_apex_error, 1e-4);
  EXPECT_LT(refined.max_limit_violation, 1e-6);
  for (const Point2& v : sweep.vertices)  // inside, or on the boundary to refine_tol (a vertex reached by a ray)
    EXPECT_TRUE(refined.region.contains(v.first, v.second) ||
                refined.region.distance_to_boundary(v.first, v.second) <= o.refine_tol)
        << v.first << ", " << v.second << ": " << refined.region.distance_to_boundary(v.first, v.second);
}

TEST(Boundary, SweepLinesCuttingTwiceAreFoundOnAnAnalyticPolygon) {
  // A square: every vertical line cuts it once.
  EXPECT_TRUE(vertical_lines_cutting_twice({{0, 0}, {1, 0}, {1, 1}, {0, 1}}).empty());
  // A C open to the right: lines with 1 < x < 3 cross the two arms (four edges), lines with x < 1 the back.
  const std::vector<double> c =
      vertical_lines_cutting_twice({{0, 0}, {3, 0}, {3, 1}, {1, 1}, {1, 2}, {3, 2}, {3, 3}, {0, 3}});
  ASSERT_EQ(c.size(), 1u);
  EXPECT_DOUBLE_EQ(c[0], 2.0);
  // A U open upwards is monotone in x (each vertical line meets it in one interval).
  EXPECT_TRUE(vertical_lines_cutting_twice({{0, 0}, {3, 0}, {3, 3}, {2, 3}, {2, 1}, {1, 1}, {1, 3}, {0, 3}}).empty());
}

TEST(Boundary, RefinementRaysCoverTheReachableFamilyPoints) {
  // Family points that the base polygon leaves outside get rays of their own; the new vertices are verified
  // optima like the others, so afterwards no family point is outside and the verification still holds.
  const Params p = preset("initial");
  BoundaryOptions o = coarse(ocp::ActuatorLimits::accel, false);
  o.points = 16;
  o.ocp.intervals = 16;
  const ApexStart start = neutral_start(p, o);
  const std::vector<FamilyPoint> pts = accel_family(p, start, 9);
  o.refine_targets = admitted_apexes(pts, false);
  const BoundaryResult b = trace_boundary(p, o);
  ASSERT_EQ(b.status, BoundaryStatus::ok);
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
  ASSERT_EQ(b.status, BoundaryStatus::ok);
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
  EXPECT_EQ(b.status, BoundaryStatus::infeasible);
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
// Two tracers' polygons that agree except where one bulges out: one arc, of the bulging tracer, beyond the
// other polygon, with the bulge's height as its gap; the other tracer's vertices near the bulge lie inside
// the bulging polygon but farther than tol from its boundary, so they form an arc too (not beyond).
TEST(UncertainArcs, ABulgeIsOneArcOfEachTracer) {
  BoundaryResult rays, sweep;
  // A unit square traced with 4 vertices per side.
  std::vector<Point2> square;
  for (int i = 0; i < 4; ++i) square.push_back({i / 4.0, 0.0});
  for (int i = 0; i < 4; ++i) square.push_back({1.0, i / 4.0});
  for (int i = 0; i < 4; ++i) square.push_back({1.0 - i / 4.0, 1.0});
  for (int i = 0; i < 4; ++i) square.push_back({0.0, 1.0 - i / 4.0});
  sweep.vertices = square;
  sweep.vertices.erase(sweep.vertices.begin() + 10);  // the sweep has no vertex at (0.5, 1): same square
  sweep.region = Region::from_polygon(square);
  rays.vertices = square;
  rays.vertices[10].second = 1.2;  // (0.5, 1.0) raised: the rays reach 0.2 higher there
  rays.region = Region::from_polygon(rays.vertices);
  const auto arcs = uncertain_arcs(rays, sweep, 1e-3);
  ASSERT_EQ(arcs.size(), 1u);  // the sweep's (0.25, 1) and (0.75, 1) are the bulge's ends: on the rays' boundary
  EXPECT_EQ(arcs[0].tracer, "rays");
  EXPECT_EQ(arcs[0].vertices, 1);
  EXPECT_TRUE(arcs[0].beyond);
  EXPECT_NEAR(arcs[0].gap, 0.2, 1e-12);
  EXPECT_DOUBLE_EQ(arcs[0].xdot_min, 0.5);
  EXPECT_DOUBLE_EQ(arcs[0].y_max, 1.2);
  // The sweep's vertex (0.5, 1) is inside the rays' polygon, 0.2 * 0.25 / hypot(0.25, 0.2) from the bulge's sides.
  sweep.vertices.insert(sweep.vertices.begin() + 10, {0.5, 1.0});
  const auto both = uncertain_arcs(rays, sweep, 1e-3);
  ASSERT_EQ(both.size(), 2u);
  EXPECT_EQ(both[1].tracer, "sweep");
  EXPECT_FALSE(both[1].beyond);
  EXPECT_NEAR(both[1].gap, 0.05 / std::hypot(0.25, 0.2), 1e-12);
  // Agreement within tol: no arcs, whichever way round; a run through the first vertex stays one run.
  EXPECT_TRUE(uncertain_arcs(sweep, sweep, 1e-3).empty());
  BoundaryResult shifted = sweep;
  const int last = static_cast<int>(shifted.vertices.size()) - 1;  // (0, 0.25), (0, 0), (0.25, 0) moved out
  shifted.vertices[last].first -= 0.1;
  shifted.vertices[0] = {-0.1, -0.1};
  shifted.vertices[1].second -= 0.1;
  shifted.region = Region::from_polygon(shifted.vertices);
  const auto seam = uncertain_arcs(shifted, sweep, 1e-3);
  ASSERT_GE(seam.size(), 1u);
  EXPECT_EQ(seam[0].tracer, "rays");
  EXPECT_EQ(seam[0].vertices, 3);
  EXPECT_TRUE(seam[0].beyond);
}

}  // namespace seahop

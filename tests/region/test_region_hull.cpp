// Hulls and polygons against analytic areas; every degenerate input gives its status.
#include <cmath>
#include <limits>
#include <random>

#include <gtest/gtest.h>

#include "seahop/region/region.h"
#include "../support/angles.h"

namespace seahop {
namespace {

using seahop_test::kPi;
const double kNaN = std::numeric_limits<double>::quiet_NaN();

std::vector<Point2> circle_points(int n, double r, double phase = 0.0) {
  std::vector<Point2> pts;
  for (int i = 0; i < n; ++i) {
    const double t = phase + 2 * kPi * i / n;
    pts.emplace_back(r * std::cos(t), r * std::sin(t));
  }
  return pts;
}

// Grid points of spacing h filling the L = [0,2]x[0,1] u [0,1]x[0,2] (area 3), edges included.
std::vector<Point2> l_shape_points(double h) {
  std::vector<Point2> pts;
  const int n = static_cast<int>(std::lround(2.0 / h));
  for (int i = 0; i <= n; ++i)
    for (int j = 0; j <= n; ++j) {
      const double x = i * h, y = j * h;
      if (x <= 1.0 + 1e-12 || y <= 1.0 + 1e-12) pts.emplace_back(x, y);
    }
  return pts;
}

bool is_simple(const Ring& ring) { return Region::from_polygon(ring).status() == RegionStatus::ok; }

TEST(RegionHull, ConvexHullOfCirclePointsIsTheInscribedPolygonAndConvergesAtRateOneOverNSquared) {
  const double r = 0.7;
  for (int n : {16, 64, 256, 1024}) {
    const Region hull = Region::convex_hull(circle_points(n, r, 0.3));
    ASSERT_EQ(hull.status(), RegionStatus::ok);
    EXPECT_EQ(hull.boundary().size(), static_cast<size_t>(n));
    const double inscribed = 0.5 * n * r * r * std::sin(2 * kPi / n);  // regular n-gon
    EXPECT_NEAR(hull.area(), inscribed, 1e-13);
    // pi r^2 - area = (2 pi^3 / 3) r^2 / n^2 (1 - (2 pi / n)^2 / 20 + ...): second order in 1/n.
    const double rate = 2 * std::pow(kPi, 3) / 3 * r * r;
    const double scaled_error = (kPi * r * r - hull.area()) * n * n;
    EXPECT_NEAR(scaled_error, rate, rate * 2.5 / (n * n));
  }
}

TEST(RegionHull, UnitSquareHullIgnoresInteriorAndEdgePoints) {
  std::vector<Point2> pts{{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0}, {1, 0.25}, {0, 0.75}};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.01, 0.99);
  for (int i = 0; i < 200; ++i) pts.emplace_back(u(rng), u(rng));
  const Region hull = Region::convex_hull(pts);
  ASSERT_EQ(hull.status(), RegionStatus::ok);
  EXPECT_DOUBLE_EQ(hull.area(), 1.0);
  EXPECT_EQ(hull.boundary().size(), 4u);
  EXPECT_FALSE(hull.alpha().has_value());
}

TEST(RegionHull, ConcaveHullOfConvexPointSetIsItsConvexHull) {
  const auto pts = circle_points(100, 1.0);
  const Region concave = Region::concave_hull(pts);
  ASSERT_EQ(concave.status(), RegionStatus::ok);
  EXPECT_NEAR(concave.area(), Region::convex_hull(pts).area(), 1e-12);
  ASSERT_TRUE(concave.alpha().has_value());
  EXPECT_GT(*concave.alpha(), 0.0);
}

TEST(RegionHull, ConcaveHullOfLShapeFollowsTheNotch) {
  const double h = 0.05;
  const auto pts = l_shape_points(h);
  const Region convex = Region::convex_hull(pts);
  const Region concave = Region::concave_hull(pts);
  ASSERT_EQ(concave.status(), RegionStatus::ok);
  EXPECT_NEAR(convex.area(), 3.5, 1e-12);  // the L plus the triangle (1,1), (2,1), (1,2)
  // The L plus the half grid cell (1, 1), (1 + h, 1), (1, 1 + h) across the reflex corner: its circumdisc
  // (squared radius h^2 / 2) fits under alpha = h^2, the next notch triangles' (5 h^2 / 2) does not.
  EXPECT_NEAR(concave.area(), 3.0 + h * h / 2, 1e-12);
  EXPECT_TRUE(is_simple(concave.boundary()));
  for (const auto& [x, y] : pts) EXPECT_TRUE(concave.contains(x, y)) << x << ", " << y;
  EXPECT_FALSE(concave.contains(1.5, 1.5));
  EXPECT_TRUE(convex.contains(1.4, 1.4));
  // The automatic alpha is the safety factor times the smallest alpha that connects the grid: the squared
  // circumradius h^2 / 2 of a grid triangle.
  ASSERT_TRUE(concave.alpha().has_value());
  EXPECT_NEAR(*concave.alpha(), Region::kAlphaSafetyFactor * h * h / 2, 1e-9);
}

TEST(RegionHull, ConcaveHullOfJitteredDiskApproachesTheDisk) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<Point2> pts = circle_points(400, 1.0);
  while (pts.size() < 4000) {
    const double x = u(rng), y = u(rng);
    if (x * x + y * y < 1.0) pts.emplace_back(x, y);
  }
  const Region concave = Region::concave_hull(pts);
  ASSERT_EQ(concave.status(), RegionStatus::ok);
  EXPECT_TRUE(is_simple(concave.boundary()));
  EXPECT_LE(concave.area(), Region::convex_hull(pts).area() + 1e-12);
  EXPECT_NEAR(concave.area(), kPi, 0.01 * kPi);
  for (const auto& [x, y] : pts) EXPECT_TRUE(concave.contains(x, y));
}

TEST(RegionHull, ConcaveHullFillsHolesInsteadOfReturningThem) {
  // Grid of the unit square with the points strictly inside [0.3, 0.7]^2 removed: at the connecting alpha the
  // shape has a hole; the rule raises alpha until the boundary is one ring, which here is the whole square.
  std::vector<Point2> pts;
  for (int i = 0; i <= 20; ++i)
    for (int j = 0; j <= 20; ++j) {
      const double x = 0.05 * i, y = 0.05 * j;
      const bool in_hole = x > 0.3 + 1e-9 && x < 0.7 - 1e-9 && y > 0.3 + 1e-9 && y < 0.7 - 1e-9;
      if (!in_hole) pts.emplace_back(x, y);
    }
  const Region r = Region::concave_hull(pts);
  ASSERT_EQ(r.status(), RegionStatus::ok);
  EXPECT_NEAR(r.area(), 1.0, 1e-12);
  EXPECT_TRUE(r.contains(0.5, 0.5));
  ASSERT_TRUE(r.alpha().has_value());
  EXPECT_GT(*r.alpha(), Region::kAlphaSafetyFactor * 0.05 * 0.05 / 2);  // raised above the start value
  EXPECT_LE(*r.alpha(), 0.2 * 0.2 * 2 + 1e-12);  // a hole-spanning disc of radius <= 0.2 sqrt 2 suffices
}

TEST(RegionHull, ConcaveHullBridgesSeparateClusters) {
  // Two grid blocks 0.3 apart (spacing 0.05): the automatic alpha must join them into one simple polygon.
  std::vector<Point2> pts;
  for (int i = 0; i <= 10; ++i)
    for (int j = 0; j <= 10; ++j) {
      pts.emplace_back(0.05 * i, 0.05 * j);
      pts.emplace_back(0.8 + 0.05 * i, 0.05 * j);
    }
  const Region r = Region::concave_hull(pts);
  ASSERT_EQ(r.status(), RegionStatus::ok);
  EXPECT_EQ(r.pieces().size(), 1u);
  EXPECT_TRUE(is_simple(r.boundary()));
  for (const auto& [x, y] : pts) EXPECT_TRUE(r.contains(x, y));
  EXPECT_GE(r.area(), 2 * 0.25 - 1e-12);
  EXPECT_LE(r.area(), Region::convex_hull(pts).area() + 1e-12);
}

TEST(RegionHull, ExplicitAlphaIsUsedAsGiven) {
  const auto pts = l_shape_points(0.05);
  // Large alpha: the notch disc does not fit, the hull is convex.
  const Region big = Region::concave_hull(pts, 100.0);
  ASSERT_EQ(big.status(), RegionStatus::ok);
  EXPECT_NEAR(big.area(), 3.5, 1e-12);
  EXPECT_DOUBLE_EQ(*big.alpha(), 100.0);
  // Below the grid triangles' alpha nothing is interior.
  EXPECT_EQ(Region::concave_hull(pts, 0.05 * 0.05 / 4).status(), RegionStatus::not_simple);
  EXPECT_EQ(Region::concave_hull(pts, -1.0).status(), RegionStatus::not_simple);
}

TEST(RegionHull, DegenerateInputGivesEmptyRegionWithStatus) {
  struct Case {
    std::vector<Point2> pts;
    RegionStatus expected;
  };
  const std::vector<Case> cases{
      {{}, RegionStatus::empty_input},
      {{{0.3, 0.4}}, RegionStatus::too_few_points},
      {{{0, 0}, {1, 1}}, RegionStatus::too_few_points},
      {{{0, 0}, {1, 1}, {0, 0}, {1, 1}, {1, 1}}, RegionStatus::too_few_points},  // duplicates do not count
      {{{0, 0}, {1, 1}, {2, 2}, {0.5, 0.5}, {3, 3}}, RegionStatus::collinear},
      {{{kNaN, 0}, {0, kNaN}, {kNaN, kNaN}}, RegionStatus::all_failed},
      {{{kNaN, 0}, {0, 0}, {1, 0}, {2, 0}}, RegionStatus::collinear},  // failed samples skipped
  };
  for (const auto& c : cases)
    for (const Region& r : {Region::convex_hull(c.pts), Region::concave_hull(c.pts)}) {
      EXPECT_EQ(r.status(), c.expected) << to_string(c.expected);
      EXPECT_TRUE(r.empty());
      EXPECT_EQ(r.area(), 0.0);
      EXPECT_TRUE(r.boundary().empty());
      EXPECT_FALSE(r.contains(0, 0));
      EXPECT_EQ(r.distance_to_boundary(0, 0), std::numeric_limits<double>::infinity());
    }
}

TEST(RegionPolygon, FromPolygonValidatesAndOrients) {
  const Region cw = Region::from_polygon({{0, 0}, {0, 2}, {3, 2}, {3, 0}, {0, 0}});  // clockwise, closed
  ASSERT_EQ(cw.status(), RegionStatus::ok);
  EXPECT_DOUBLE_EQ(cw.area(), 6.0);
  EXPECT_EQ(cw.boundary().size(), 4u);
  const Ring expected_ccw{{3, 0}, {3, 2}, {0, 2}, {0, 0}};  // the input, reversed
  EXPECT_EQ(cw.boundary(), expected_ccw);

  EXPECT_EQ(Region::from_polygon({{0, 0}, {1, 1}, {1, 0}, {0, 1}}).status(), RegionStatus::not_simple);  // bow tie
  EXPECT_EQ(Region::from_polygon({{0, 0}, {1, 0}, {2, 0}}).status(), RegionStatus::collinear);
  EXPECT_EQ(Region::from_polygon({{0, 0}, {1, 0}}).status(), RegionStatus::too_few_points);
  EXPECT_EQ(Region::from_polygon({}).status(), RegionStatus::empty_input);
  EXPECT_EQ(Region::from_polygon({{0, 0}, {1, kNaN}, {0, 1}}).status(), RegionStatus::not_simple);
}

TEST(RegionPolygon, ContainsCountsVerticesAndEdgesAsInside) {
  const Region sq = Region::from_polygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  EXPECT_TRUE(sq.contains(0, 0));
  EXPECT_TRUE(sq.contains(1, 1));
  EXPECT_TRUE(sq.contains(0.5, 0));
  EXPECT_TRUE(sq.contains(1, 0.3));
  EXPECT_TRUE(sq.contains(0.5, 0.5));
  EXPECT_FALSE(sq.contains(1.0 + 1e-15, 0.5));
  EXPECT_FALSE(sq.contains(-0.1, 0.5));
  EXPECT_FALSE(sq.contains(2, 2));
  // A slanted edge, exactly: (0.25, 0.75) lies on the edge from (1, 0) to (0, 1) of this triangle.
  const Region tri = Region::from_polygon({{0, 0}, {1, 0}, {0, 1}});
  EXPECT_TRUE(tri.contains(0.25, 0.75));
  EXPECT_FALSE(tri.contains(0.25, std::nextafter(0.75, 1.0)));
}

TEST(RegionPolygon, DistanceToBoundary) {
  const Region sq = Region::from_polygon({{0, 0}, {2, 0}, {2, 2}, {0, 2}});
  EXPECT_DOUBLE_EQ(sq.distance_to_boundary(1, 1), 1.0);
  EXPECT_DOUBLE_EQ(sq.distance_to_boundary(0.5, 1), 0.5);
  EXPECT_DOUBLE_EQ(sq.distance_to_boundary(5, 6), 5.0);  // to the corner (2, 2)
  EXPECT_DOUBLE_EQ(sq.distance_to_boundary(2, 1), 0.0);
}

}  // namespace
}  // namespace seahop

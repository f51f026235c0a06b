// Boolean operations and Hausdorff distances against exact, hand-computed answers.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "seahop/region/region.h"
#include "../support/angles.h"

namespace seahop {
namespace {

using seahop_test::kPi;

Region box(double x0, double y0, double x1, double y1) {
  return Region::from_polygon({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
}

Region regular_polygon(int n, double r, double phase = 0.0) {
  Ring ring;
  for (int i = 0; i < n; ++i) ring.emplace_back(r * std::cos(phase + 2 * kPi * i / n), r * std::sin(phase + 2 * kPi * i / n));
  return Region::from_polygon(ring);
}

TEST(RegionBoolean, OffsetSquares) {
  // Binary fractions, so every vertex and every area is exactly representable.
  const Region a = box(0, 0, 1, 1);
  const Region b = box(0.25, 0.5, 1.25, 1.5);
  const Region i = intersection(a, b);
  const Region d = difference(a, b);
  const Region u = union_of(a, b);
  EXPECT_EQ(i.area(), 0.75 * 0.5);
  EXPECT_EQ(d.area(), 1.0 - 0.375);
  EXPECT_EQ(difference(b, a).area(), 1.0 - 0.375);
  EXPECT_EQ(u.area(), 2.0 - 0.375);
  EXPECT_EQ(u.area(), a.area() + b.area() - i.area());  // inclusion-exclusion
  EXPECT_EQ(i.area() + d.area(), a.area());
  for (const Region* r : {&i, &d, &u}) {
    EXPECT_EQ(r->status(), RegionStatus::ok);
    EXPECT_EQ(r->pieces().size(), 1u);
  }
  EXPECT_EQ(i.boundary().size(), 4u);
  EXPECT_EQ(d.boundary().size(), 6u);  // an L
  EXPECT_EQ(u.boundary().size(), 8u);
  EXPECT_TRUE(i.contains(0.25, 0.5));
  EXPECT_TRUE(d.contains(0.1, 0.9));
  EXPECT_FALSE(d.contains(0.5, 0.75));
  EXPECT_TRUE(u.contains(1.2, 1.4));
}

TEST(RegionBoolean, DecimalOffsetsAreExactUpToOneRounding) {
  // Vertices 0.3 and 0.6 are not binary fractions; the exact kernel still gives the area of the rounded
  // inputs, which differs from 0.7 * 0.4 by rounding only.
  const Region i = intersection(box(0, 0, 1, 1), box(0.3, 0.6, 1.3, 1.6));
  EXPECT_NEAR(i.area(), 0.28, 4 * std::numeric_limits<double>::epsilon());
}

TEST(RegionBoolean, DisjointSquares) {
  const Region a = box(0, 0, 1, 1);
  const Region b = box(2, 0, 3, 2);
  const Region i = intersection(a, b);
  EXPECT_TRUE(i.empty());
  EXPECT_EQ(i.status(), RegionStatus::ok);
  EXPECT_EQ(i.area(), 0.0);
  EXPECT_EQ(difference(a, b).area(), 1.0);
  const Region u = union_of(a, b);
  EXPECT_EQ(u.area(), 3.0);
  ASSERT_EQ(u.pieces().size(), 2u);
  EXPECT_EQ(Region::from_polygon(u.boundary()).area(), 2.0);  // boundary() is the largest piece
  EXPECT_TRUE(u.contains(0.5, 0.5));
  EXPECT_TRUE(u.contains(2.5, 1.5));
  EXPECT_FALSE(u.contains(1.5, 0.5));
}

TEST(RegionBoolean, NestedSquaresMakeAHole) {
  const Region outer = box(0, 0, 4, 4);
  const Region inner = box(1, 1, 2, 3);
  EXPECT_EQ(intersection(outer, inner).area(), 2.0);
  EXPECT_EQ(union_of(outer, inner).area(), 16.0);
  EXPECT_TRUE(difference(inner, outer).empty());
  const Region ring = difference(outer, inner);
  EXPECT_EQ(ring.area(), 14.0);
  ASSERT_EQ(ring.pieces().size(), 1u);
  ASSERT_EQ(ring.pieces()[0].holes.size(), 1u);
  EXPECT_FALSE(ring.contains(1.5, 2));  // in the hole
  EXPECT_TRUE(ring.contains(1, 2));     // on the hole's edge: boundary counts as inside
  EXPECT_TRUE(ring.contains(3, 3));
  EXPECT_DOUBLE_EQ(ring.distance_to_boundary(1.5, 2), 0.5);
  // The hole survives a second operation.
  EXPECT_EQ(intersection(ring, box(0, 0, 2, 4)).area(), 8.0 - 2.0);
}

TEST(RegionBoolean, EmptyOperandsAreTheEmptySet) {
  const Region a = box(0, 0, 1, 1);
  const Region none = Region::empty(RegionStatus::collinear);
  EXPECT_TRUE(intersection(a, none).empty());
  EXPECT_EQ(difference(a, none).area(), 1.0);
  EXPECT_EQ(union_of(none, a).area(), 1.0);
  EXPECT_EQ(union_of(none, none).area(), 0.0);
}

TEST(RegionBoolean, FromPiecesJoinsOverlapsAndCutsHoles) {
  const Region r = Region::from_pieces({{{{0, 0}, {2, 0}, {2, 2}, {0, 2}}, {{{0.5, 0.5}, {0.5, 1}, {1, 1}, {1, 0.5}}}},
                                        {{{1, 1}, {3, 1}, {3, 3}, {1, 3}}, {}}});
  ASSERT_EQ(r.status(), RegionStatus::ok);
  EXPECT_EQ(r.area(), 4.0 + 4.0 - 1.0 - 0.25);
  EXPECT_EQ(Region::from_pieces({{{{0, 0}, {1, 1}, {1, 0}, {0, 1}}, {}}}).status(), RegionStatus::not_simple);
}

TEST(RegionHausdorff, SquareAndItselfIsZero) {
  const Region a = box(0, 0, 1, 1);
  EXPECT_EQ(hausdorff_distance(a, a), 0.0);
  // Same set, other vertex order and an extra vertex on an edge.
  EXPECT_EQ(hausdorff_distance(a, Region::from_polygon({{1, 1}, {0, 1}, {0, 0}, {0.5, 0}, {1, 0}})), 0.0);
}

TEST(RegionHausdorff, ConcentricCirclesGiveTheRadiusDifference) {
  // Aligned regular polygons: the outer vertices are r2 - r1 from the inner polygon (their nearest point
  // is an inner vertex), every inner point is only (r2 - r1) cos(pi/n) from the outer one.
  for (int n : {8, 64, 512}) {
    const double r1 = 0.5, r2 = 0.8;
    const Region in = regular_polygon(n, r1), out = regular_polygon(n, r2);
    EXPECT_NEAR(hausdorff_distance(in, out), r2 - r1, 1e-9);
    EXPECT_NEAR(directed_hausdorff_distance(in, out), (r2 - r1) * std::cos(kPi / n), 1e-9);
  }
  // Different vertex counts still converge to the circles' distance.
  EXPECT_NEAR(hausdorff_distance(regular_polygon(500, 1.0), regular_polygon(700, 1.25, 0.1)), 0.25, 1e-4);
}

TEST(RegionHausdorff, MaximumInsideAnEdgeIsFound) {
  // A thin bar inside a square: the bar's top edge is 0.9 from the square at x = 0, but its vertices are
  // only 0.1 away; a vertex-only estimate would report 0.1.
  const Region bar = box(-0.9, -0.1, 0.9, 0.1), square = box(-1, -1, 1, 1);
  EXPECT_NEAR(directed_hausdorff_distance(bar, square), 0.9, 1e-9);
  // The other way the square's corners decide: (1, 1) to the bar's corner (0.9, 0.1).
  EXPECT_NEAR(directed_hausdorff_distance(square, bar), std::hypot(0.1, 0.9), 1e-9);
  EXPECT_NEAR(hausdorff_distance(bar, square), std::hypot(0.1, 0.9), 1e-9);
}

TEST(RegionHausdorff, EmptyRegions) {
  const Region a = box(0, 0, 1, 1);
  EXPECT_EQ(hausdorff_distance(Region(), Region()), 0.0);
  EXPECT_EQ(hausdorff_distance(a, Region()), std::numeric_limits<double>::infinity());
  EXPECT_EQ(hausdorff_distance(Region(), a), std::numeric_limits<double>::infinity());
}

TEST(RegionCompare, ShiftedSquares) {
  const RegionComparison c = compare_regions(box(0, 0, 1, 1), box(0.5, 0, 1.5, 1));
  EXPECT_EQ(c.area_a, 1.0);
  EXPECT_EQ(c.area_b, 1.0);
  EXPECT_EQ(c.intersection_area, 0.5);
  EXPECT_EQ(c.a_not_in_b_area, 0.5);
  EXPECT_EQ(c.b_not_in_a_area, 0.5);
  EXPECT_NEAR(c.hausdorff_distance, 0.5, 1e-9);
}

}  // namespace
}  // namespace seahop

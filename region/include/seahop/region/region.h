#pragma once
// Planar regions of apex states (apex speed on x, apex height on y): hulls of sampled points, validated
// polygons, exact Boolean operations and boundary distances. docs/regions.md explains the choices.
//
// This header is CGAL-free on purpose: CGAL lives in region/src/hull.cpp (predicates: hulls,
// validation, point location) and region/src/boolean.cpp (exact constructions: Booleans), so code that
// only uses regions compiles fast.
#include <optional>
#include <vector>

#include "seahop/base/geometry.h"

namespace seahop {

// Why a region is what it is. Everything but `ok` comes with an empty region (area 0, no vertices).
enum class RegionStatus {
  ok,              // built as asked (a Boolean result may still be legitimately empty)
  empty_input,     // no points / no vertices
  too_few_points,  // fewer than 3 distinct finite points
  collinear,       // 3 or more distinct points, all on one line: no area
  all_failed,      // points were given, but none has finite coordinates (every sample failed)
  empty_spring_travel_exceeded,  // samples were taken, but every completed step bottomed out the spring (its
                                 // travel limit excluded them all): a physical outcome, not a failure
  not_simple,      // the polygon (or the alpha-shape boundary) is not one simple closed curve
};
const char* to_string(RegionStatus s);
// Inverse of to_string; false (and *out untouched) for an unknown name.
bool region_status_from_string(const char* name, RegionStatus* out);

using Ring = std::vector<Point2>;  // closed implicitly: the last vertex is not a copy of the first

// One connected piece: an outer ring (counter-clockwise) with holes (clockwise).
struct RegionPiece {
  Ring outer;
  std::vector<Ring> holes;
};

class Region {
 public:
  // The empty region with status `ok` (e.g. the intersection of two disjoint regions).
  Region() = default;
  // An empty region that says why it is empty.
  static Region empty(RegionStatus why);

  // A simple polygon. Orientation is normalised to counter-clockwise, a closing copy of the first vertex and
  // repeated consecutive vertices are dropped. Self-intersecting or non-finite input -> not_simple.
  static Region from_polygon(const Ring& vertices);
  // The union of the given pieces (they may overlap); every ring must be simple, else not_simple.
  static Region from_pieces(const std::vector<RegionPiece>& pieces);

  // Points with a non-finite coordinate are failed samples and are skipped (all skipped -> all_failed).
  static Region convex_hull(const std::vector<Point2>& points);

  // Concave hull: the boundary of the regularised 2-D alpha shape, as one simple polygon. `alpha` is CGAL's
  // alpha, the SQUARED radius of the empty disc. kAutoAlpha picks it as in docs/regions.md: the smallest alpha
  // giving one solid component containing every point, times kAlphaSafetyFactor, then raised along the alpha
  // spectrum until the boundary is one simple ring (at worst the convex hull). An explicit alpha is used as
  // given (points outside the shape are dropped; several components or holes -> not_simple).
  static constexpr double kAutoAlpha = 0.0;
  static constexpr double kAlphaSafetyFactor = 2.0;
  static Region concave_hull(const std::vector<Point2>& points, double alpha = kAutoAlpha);

  RegionStatus status() const { return status_; }
  bool empty() const { return pieces_.empty(); }
  // Total area (pieces minus holes). Exact for Boolean results (computed exactly, then rounded).
  double area() const { return area_; }
  // The alpha a concave hull was built with; nullopt for every other region.
  std::optional<double> alpha() const { return alpha_; }

  const std::vector<RegionPiece>& pieces() const { return pieces_; }
  // Outer ring (counter-clockwise) of the largest piece; empty for an empty region. Use pieces() when a
  // region may have several pieces or holes.
  const Ring& boundary() const;

  // Closed set: points on an edge or vertex are inside; points inside a hole are not. Exact predicates.
  bool contains(double x, double y) const;
  // Euclidean distance to the nearest boundary edge (outer rings and holes); +infinity for an empty region.
  double distance_to_boundary(double x, double y) const;

 private:
  friend struct RegionBuilder;  // region/src/region_internal.h: the implementation files build regions
  std::vector<RegionPiece> pieces_;
  double area_ = 0.0;
  RegionStatus status_ = RegionStatus::ok;
  std::optional<double> alpha_;
};

// Boolean operations on the exact-constructions kernel; the results have status ok (possibly empty).
// An operand that is empty counts as the empty set, whatever its status.
Region intersection(const Region& a, const Region& b);
Region difference(const Region& a, const Region& b);  // a \ b
Region union_of(const Region& a, const Region& b);

// Directed Hausdorff distance from the boundary of a to the boundary of b (all rings, as closed polylines):
// max over points p of a's boundary of the distance from p to b's boundary. Computed by interval bisection
// with certified bounds, to within rel_tol times the diagonal of the two regions' bounding box.
// 0 if a is empty; +infinity if only b is empty.
double directed_hausdorff_distance(const Region& a, const Region& b, double rel_tol = 1e-9);
// Symmetric: max of both directions.
double hausdorff_distance(const Region& a, const Region& b, double rel_tol = 1e-9);

// What `seahop region compare` prints. Areas in the units of the coordinates squared (m^2/s for apex speed
// times apex height).
struct RegionComparison {
  double area_a = 0, area_b = 0;
  double intersection_area = 0;
  double a_not_in_b_area = 0;
  double b_not_in_a_area = 0;
  double hausdorff_distance = 0;  // +infinity if exactly one region is empty
};
RegionComparison compare_regions(const Region& a, const Region& b);

}  // namespace seahop

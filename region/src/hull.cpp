// Hulls, polygon validation and point location: CGAL with exact predicates on the double inputs (Epick).
// The exact-constructions kernel is only needed for Booleans (boolean.cpp).
#include <algorithm>
#include <cmath>
#include <iterator>
#include <map>

#include <CGAL/Alpha_shape_2.h>
#include <CGAL/Alpha_shape_face_base_2.h>
#include <CGAL/Alpha_shape_vertex_base_2.h>
#include <CGAL/Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_2_algorithms.h>
#include <CGAL/convex_hull_2.h>

#include "region_internal.h"

namespace seahop {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using P = K::Point_2;
using AlphaShape = CGAL::Alpha_shape_2<CGAL::Delaunay_triangulation_2<
    K, CGAL::Triangulation_data_structure_2<CGAL::Alpha_shape_vertex_base_2<K>, CGAL::Alpha_shape_face_base_2<K>>>>;

std::vector<P> to_cgal(const Ring& ring) {
  std::vector<P> out;
  out.reserve(ring.size());
  for (const auto& [x, y] : ring) out.emplace_back(x, y);
  return out;
}

bool finite(const Point2& p) { return std::isfinite(p.first) && std::isfinite(p.second); }

// The finite points, or the status that says why there are not enough of them for an area.
RegionStatus usable_points(const std::vector<Point2>& points, std::vector<P>* out) {
  if (points.empty()) return RegionStatus::empty_input;
  std::vector<Point2> pts;
  for (const auto& p : points)
    if (finite(p)) pts.push_back(p);
  if (pts.empty()) return RegionStatus::all_failed;
  std::sort(pts.begin(), pts.end());
  pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
  if (pts.size() < 3) return RegionStatus::too_few_points;
  *out = to_cgal(pts);
  const P& a = (*out)[0];
  const P& b = (*out)[1];  // distinct from a
  for (const auto& c : *out)
    if (!CGAL::collinear(a, b, c)) return RegionStatus::ok;
  return RegionStatus::collinear;
}

Ring ring_of(const std::vector<P>& pts) {
  Ring r;
  r.reserve(pts.size());
  for (const auto& p : pts) r.emplace_back(p.x(), p.y());
  return r;
}

// The regular edges of the (regularised) alpha shape chained into one ring with the interior on the left.
// False when they do not form exactly one cycle through distinct vertices: several components, a hole, or
// two parts touching at a vertex.
bool chain_boundary(const AlphaShape& as, std::vector<P>* ring) {
  std::map<AlphaShape::Vertex_handle, AlphaShape::Vertex_handle> next;
  size_t n_edges = 0;
  for (auto it = as.alpha_shape_edges_begin(); it != as.alpha_shape_edges_end(); ++it, ++n_edges) {
    auto f = it->first;
    int i = it->second;
    if (as.classify(f) != AlphaShape::INTERIOR) {  // look at the edge from its interior face
      auto g = f->neighbor(i);
      i = g->index(f);
      f = g;
    }
    // In a face, the edge opposite vertex i runs ccw(i) -> cw(i) with the face on its left.
    if (!next.emplace(f->vertex(AlphaShape::ccw(i)), f->vertex(AlphaShape::cw(i))).second) return false;
  }
  if (n_edges < 3) return false;
  ring->clear();
  auto start = next.begin()->first;
  auto v = start;
  do {
    ring->push_back(v->point());
    auto it = next.find(v);
    if (it == next.end() || ring->size() > n_edges) return false;
    v = it->second;
  } while (v != start);
  if (ring->size() != n_edges) return false;
  // `next` is ordered by vertex-handle addresses, which depend on the allocator (and so on which thread
  // built the shape): start the ring at its lexicographically smallest vertex so the vertex list, and the
  // area summed along it, are the same bytes for any thread count.
  std::rotate(ring->begin(), std::min_element(ring->begin(), ring->end(), [](const P& a, const P& b) {
                return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
              }), ring->end());
  return true;
}

// The smallest alpha of the spectrum at which every point is on the boundary or inside the regularised shape
// and the shape is one solid component. CGAL's find_optimal_alpha(1) returns the spectrum value one step
// above it (on the L-shaped grid of the tests 5 h^2 / 2 instead of h^2 / 2), so step back one value.
// Precondition: the points are not all collinear, so the spectrum is not empty.
double smallest_connecting_alpha(AlphaShape& as) {
  auto it = as.find_optimal_alpha(1);
  if (it != as.alpha_begin() && *(it - 1) >= as.find_alpha_solid() && as.number_of_solid_components(*(it - 1)) == 1)
    --it;
  return *it;
}

Region single_piece(const std::vector<P>& ring, std::optional<double> alpha = std::nullopt) {
  RegionPiece piece{ring_of(ring), {}};
  const double area = region_detail::signed_area(piece.outer);
  return RegionBuilder::make({std::move(piece)}, area, alpha);
}

}  // namespace

namespace region_detail {

RegionStatus normalise_ring(Ring& ring, bool ccw) {
  if (ring.empty()) return RegionStatus::empty_input;
  for (const auto& p : ring)
    if (!finite(p)) return RegionStatus::not_simple;
  ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
  while (ring.size() > 1 && ring.front() == ring.back()) ring.pop_back();
  if (ring.size() < 3) return RegionStatus::too_few_points;
  const auto pts = to_cgal(ring);
  if (!CGAL::is_simple_2(pts.begin(), pts.end(), K())) {
    // Distinct points all on one line make a degenerate ring; report that rather than "not simple".
    bool collinear = true;
    for (const auto& c : pts) collinear = collinear && CGAL::collinear(pts[0], pts[1], c);
    return collinear ? RegionStatus::collinear : RegionStatus::not_simple;
  }
  const auto o = CGAL::orientation_2(pts.begin(), pts.end(), K());  // precondition: simple
  if (o == CGAL::COLLINEAR) return RegionStatus::collinear;
  if ((o == CGAL::COUNTERCLOCKWISE) != ccw) std::reverse(ring.begin(), ring.end());
  return RegionStatus::ok;
}

}  // namespace region_detail

Region Region::from_polygon(const Ring& vertices) {
  Ring ring = vertices;
  const RegionStatus s = region_detail::normalise_ring(ring, true);
  if (s != RegionStatus::ok) return empty(s);
  const double a = region_detail::signed_area(ring);
  return RegionBuilder::make({RegionPiece{std::move(ring), {}}}, a);
}

Region Region::convex_hull(const std::vector<Point2>& points) {
  std::vector<P> pts;
  const RegionStatus s = usable_points(points, &pts);
  if (s != RegionStatus::ok) return empty(s);
  std::vector<P> hull;
  CGAL::convex_hull_2(pts.begin(), pts.end(), std::back_inserter(hull), K());  // extreme points, CCW
  return single_piece(hull);
}

Region Region::concave_hull(const std::vector<Point2>& points, double alpha) {
  std::vector<P> pts;
  const RegionStatus s = usable_points(points, &pts);
  if (s != RegionStatus::ok) return empty(s);
  if (!(alpha >= 0.0) || !std::isfinite(alpha)) return empty(RegionStatus::not_simple);  // no such alpha shape

  AlphaShape as(pts.begin(), pts.end(), K::FT(0), AlphaShape::REGULARIZED);
  std::vector<P> ring;
  const auto simple = [&] { return CGAL::is_simple_2(ring.begin(), ring.end(), K()); };
  if (alpha != kAutoAlpha) {
    as.set_alpha(alpha);
    if (!chain_boundary(as, &ring) || !simple()) return empty(RegionStatus::not_simple);
    return single_piece(ring, alpha);
  }

  // Automatic (docs/regions.md): a0 = the smallest alpha giving one solid component that holds every point,
  // times the safety factor. If the boundary at a0 is not one simple ring (a hole, or two parts touching at
  // a vertex), search the alpha spectrum above a0: gallop (indices i0, i0+1, i0+3, i0+7, ...) to the first
  // value that works, then bisect back between it and the last value that failed. O(log n) shapes instead
  // of a linear walk. The last spectrum value makes every Delaunay face interior (the convex hull), so a
  // value that works always exists.
  const auto works = [&](double a) {
    as.set_alpha(a);
    return chain_boundary(as, &ring) && simple();
  };
  const double a0 = smallest_connecting_alpha(as) * kAlphaSafetyFactor;
  if (works(a0)) return single_piece(ring, a0);
  const auto first = as.alpha_upper_bound(a0), end = as.alpha_end();  // spectrum values above a0
  if (first == end) return empty(RegionStatus::not_simple);
  const std::ptrdiff_t n = end - first;
  std::ptrdiff_t lo = -1, hi = 0;  // index -1 stands for a0 (failed)
  for (std::ptrdiff_t step = 1; !works(first[hi]); step *= 2) {
    if (hi == n - 1) return empty(RegionStatus::not_simple);  // not even the convex hull: cannot happen
    lo = hi;
    hi = std::min(hi + step, n - 1);
  }
  while (hi - lo > 1) {
    const std::ptrdiff_t mid = lo + (hi - lo) / 2;
    (works(first[mid]) ? hi : lo) = mid;
  }
  works(first[hi]);  // leave `ring` at the chosen alpha
  return single_piece(ring, first[hi]);
}

bool Region::contains(double x, double y) const {
  const P q(x, y);
  for (const auto& piece : pieces_) {
    const auto outer = to_cgal(piece.outer);
    if (CGAL::bounded_side_2(outer.begin(), outer.end(), q, K()) == CGAL::ON_UNBOUNDED_SIDE) continue;
    bool in_hole = false;
    for (const auto& h : piece.holes) {
      const auto hole = to_cgal(h);
      in_hole = in_hole || CGAL::bounded_side_2(hole.begin(), hole.end(), q, K()) == CGAL::ON_BOUNDED_SIDE;
    }
    if (!in_hole) return true;
  }
  return false;
}

}  // namespace seahop

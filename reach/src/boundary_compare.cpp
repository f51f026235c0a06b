#include "seahop/reach/boundary_compare.h"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "seahop/base/io.h"

namespace seahop {

FamilyComparison compare_with_family(const BoundaryResult& b, const std::vector<FamilyPoint>& pts,
                                     bool spring_limit, const Region& family_hull, const std::string& family,
                                     double tol) {
  FamilyComparison c;
  c.family = family;
  c.tol = tol;
  const std::vector<Point2> admitted = admitted_apexes(pts, spring_limit);
  c.admitted = static_cast<int>(admitted.size());
  for (const auto& [x, y] : admitted) {
    if (b.region.contains(x, y)) {
      ++c.inside;
      continue;
    }
    const double d = b.region.distance_to_boundary(x, y);
    c.max_outside_distance = std::max(c.max_outside_distance, d);
    if (!(d <= tol)) ++c.outside_beyond_tol;
  }
  c.inclusion = c.admitted > 0 ? double(c.inside) / c.admitted : 1.0;
  c.family_area = family_hull.area();
  c.area_ratio = c.family_area > 0 ? b.area / c.family_area : NAN;
  return c;
}

FamilyComparison compare_with_family(const Params& p, const BoundaryOptions& o, const BoundaryResult& b,
                                     MotionClass motion, const FamilyGrid& grid, double tol) {
  ApexStart start;
  start.xdot = o.xdot;
  start.y = o.y;
  start.alpha_td = b.alpha_td;
  const std::vector<FamilyPoint> pts = sample_family(p, start, motion, grid);
  const Region hull = Region::concave_hull(admitted_apexes(pts, o.ocp.spring_limit));
  return compare_with_family(b, pts, o.ocp.spring_limit, hull, to_string(motion), tol);
}

nlohmann::json to_json(const FamilyComparison& c) {
  return {{"family", c.family},
          {"admitted", c.admitted},
          {"inside", c.inside},
          {"inclusion", finite_or_null(c.inclusion)},
          {"max_outside_distance", finite_or_null(c.max_outside_distance)},
          {"inside_or_within_tol",
           finite_or_null(c.admitted > 0 ? double(c.admitted - c.outside_beyond_tol) / c.admitted : 1.0)},
          {"outside_beyond_tol", c.outside_beyond_tol},
          {"tol", c.tol},
          {"family_area", finite_or_null(c.family_area)},
          {"area_ratio", finite_or_null(c.area_ratio)}};
}

namespace {

// How far the polygon through `ring` may lie from the curve it samples near p, from its own shape: the
// nearest edge, of length L, joins vertices where the polygon turns by t1 and t2; a circular arc through them
// with the turning angle (t1 + t2) / 2 over this chord lies L (t1 + t2) / 16 beyond the chord (sag = L t / 8).
// Twice that is allowed, so that a coarse polygon's corner cuts are not taken for disagreements.
double sag_allowance(const std::vector<Point2>& ring, const Point2& p) {
  const int n = static_cast<int>(ring.size());
  if (n < 3) return 0;
  auto at = [&](int i) { return ring[((i % n) + n) % n]; };
  auto turn = [&](int i) {
    const Point2 a = at(i - 1), b = at(i), c = at(i + 1);
    const double ux = b.first - a.first, uy = b.second - a.second, vx = c.first - b.first, vy = c.second - b.second;
    return std::atan2(std::fabs(ux * vy - uy * vx), ux * vx + uy * vy);
  };
  int best = 0;
  double best_d = INFINITY;
  for (int i = 0; i < n; ++i) {
    const Point2 a = at(i), b = at(i + 1);
    const double ex = b.first - a.first, ey = b.second - a.second, len2 = ex * ex + ey * ey;
    const double t = len2 > 0 ? std::clamp(((p.first - a.first) * ex + (p.second - a.second) * ey) / len2, 0.0, 1.0) : 0.0;
    const double d = std::hypot(a.first + t * ex - p.first, a.second + t * ey - p.second);
    if (d < best_d) best_d = d, best = i;
  }
  const Point2 a = at(best), b = at(best + 1);
  return 2 * std::hypot(b.first - a.first, b.second - a.second) * (turn(best) + turn(best + 1)) / 16;
}

// The runs of `own`'s vertices farther than tol (plus the other polygon's chord-sag allowance there) from
// `other`'s boundary, cyclic (a run through the first vertex is one run).
void arcs_of(const std::string& tracer, const BoundaryResult& own, const BoundaryResult& other, double tol,
             std::vector<UncertainArc>* out) {
  const auto& v = own.vertices;
  const int n = static_cast<int>(v.size());
  if (n == 0 || other.region.empty()) return;
  std::vector<double> d(n);
  std::vector<bool> off(n);
  for (int i = 0; i < n; ++i) {
    d[i] = other.region.distance_to_boundary(v[i].first, v[i].second);
    off[i] = d[i] > tol + sag_allowance(other.vertices, v[i]);
  }
  int start = 0;  // begin scanning just after a vertex that agrees, so that no run is split at the seam
  while (start < n && off[start]) ++start;
  if (start == n) start = 0;  // every vertex is off: one run of all
  for (int k = 1; k <= n; ++k) {
    const int i = (start + k) % n;
    if (!off[i]) continue;
    UncertainArc a;
    a.tracer = tracer;
    a.xdot_min = a.xdot_max = v[i].first;
    a.y_min = a.y_max = v[i].second;
    int outside = 0;
    for (; k <= n && off[(start + k) % n]; ++k) {
      const int j = (start + k) % n;
      a.xdot_min = std::min(a.xdot_min, v[j].first);
      a.xdot_max = std::max(a.xdot_max, v[j].first);
      a.y_min = std::min(a.y_min, v[j].second);
      a.y_max = std::max(a.y_max, v[j].second);
      a.gap = std::max(a.gap, d[j]);
      outside += !other.region.contains(v[j].first, v[j].second);
      ++a.vertices;
    }
    a.beyond = 2 * outside > a.vertices;
    out->push_back(a);
  }
}

}  // namespace

std::vector<UncertainArc> uncertain_arcs(const BoundaryResult& rays, const BoundaryResult& sweep, double tol) {
  std::vector<UncertainArc> arcs;
  arcs_of("rays", rays, sweep, tol, &arcs);
  arcs_of("sweep", sweep, rays, tol, &arcs);
  return arcs;
}

nlohmann::json to_json(const UncertainArc& a) {
  return {{"tracer", a.tracer},
          {"xdot_range", {a.xdot_min, a.xdot_max}},
          {"y_range", {a.y_min, a.y_max}},
          {"gap", finite_or_null(a.gap)},
          {"vertices", a.vertices},
          {"beyond_other", a.beyond}};
}

}  // namespace seahop

// The CGAL-free part of Region: status names, accessors, boundary distances and the comparison.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "region_internal.h"

namespace seahop {

namespace {

constexpr RegionStatus kAllStatuses[] = {RegionStatus::ok,        RegionStatus::empty_input,
                                         RegionStatus::too_few_points, RegionStatus::collinear,
                                         RegionStatus::all_failed, RegionStatus::empty_spring_travel_exceeded,
                                         RegionStatus::not_simple};
constexpr double kInf = std::numeric_limits<double>::infinity();

struct Segment {
  Point2 a, b;
};

double point_segment_distance(const Point2& p, const Segment& s) {
  const double dx = s.b.first - s.a.first, dy = s.b.second - s.a.second;
  const double px = p.first - s.a.first, py = p.second - s.a.second;
  const double len2 = dx * dx + dy * dy;
  const double t = len2 > 0 ? std::clamp((px * dx + py * dy) / len2, 0.0, 1.0) : 0.0;
  return std::hypot(px - t * dx, py - t * dy);
}

// Every edge of every ring (outer rings and holes), each ring closed.
std::vector<Segment> boundary_segments(const Region& r) {
  std::vector<Segment> segs;
  const auto add_ring = [&](const Ring& ring) {
    for (size_t i = 0; i < ring.size(); ++i) segs.push_back({ring[i], ring[(i + 1) % ring.size()]});
  };
  for (const auto& piece : r.pieces()) {
    add_ring(piece.outer);
    for (const auto& h : piece.holes) add_ring(h);
  }
  return segs;
}

double distance_to(const Point2& p, const std::vector<Segment>& segs) {
  double d = kInf;
  for (const auto& s : segs) d = std::min(d, point_segment_distance(p, s));
  return d;
}

double bbox_diagonal(const std::vector<Segment>& a, const std::vector<Segment>& b) {
  double x0 = kInf, y0 = kInf, x1 = -kInf, y1 = -kInf;
  for (const auto* segs : {&a, &b})
    for (const auto& s : *segs)
      for (const auto& p : {s.a, s.b}) {
        x0 = std::min(x0, p.first), x1 = std::max(x1, p.first);
        y0 = std::min(y0, p.second), y1 = std::max(y1, p.second);
      }
  return std::hypot(x1 - x0, y1 - y0);
}

}  // namespace

const char* to_string(RegionStatus s) {
  switch (s) {
    case RegionStatus::ok: return "ok";
    case RegionStatus::empty_input: return "empty_input";
    case RegionStatus::too_few_points: return "too_few_points";
    case RegionStatus::collinear: return "collinear";
    case RegionStatus::all_failed: return "all_failed";
    case RegionStatus::empty_spring_travel_exceeded: return "empty_spring_travel_exceeded";
    case RegionStatus::not_simple: return "not_simple";
  }
  return "unknown";
}

bool region_status_from_string(const char* name, RegionStatus* out) {
  for (auto s : kAllStatuses)
    if (std::strcmp(name, to_string(s)) == 0) {
      *out = s;
      return true;
    }
  return false;
}

namespace region_detail {
double signed_area(const Ring& ring) {
  if (ring.size() < 3) return 0.0;
  const double x0 = ring[0].first, y0 = ring[0].second;
  double twice = 0.0;
  for (size_t i = 1; i + 1 < ring.size(); ++i)
    twice += (ring[i].first - x0) * (ring[i + 1].second - y0) - (ring[i + 1].first - x0) * (ring[i].second - y0);
  return 0.5 * twice;
}
}  // namespace region_detail

Region Region::empty(RegionStatus why) {
  Region r;
  r.status_ = why;
  return r;
}

const Ring& Region::boundary() const {
  static const Ring kNone;
  if (pieces_.empty()) return kNone;
  const auto largest = std::max_element(pieces_.begin(), pieces_.end(), [](const auto& p, const auto& q) {
    return region_detail::signed_area(p.outer) < region_detail::signed_area(q.outer);
  });
  return largest->outer;
}

double Region::distance_to_boundary(double x, double y) const {
  return distance_to({x, y}, boundary_segments(*this));
}

// Branch and bound over a's edges. On a sub-interval [p, q] of an edge, f(s) = d(s, B) is bounded below by
// max(f(p), f(q)) and above by (i) min over b's segments t of max(d(p, t), d(q, t)) (each d(., t) is convex
// along the interval, so it peaks at an end) and (ii) (f(p) + f(q) + |pq|) / 2 (f is 1-Lipschitz). Intervals
// whose upper bound cannot beat the best value found by more than tol are dropped, the rest are halved.
// Bound (i) makes the common flat case (parallel edges) need no refinement at all; bound (ii) guarantees
// termination, since the gap is at most |pq| / 2.
double directed_hausdorff_distance(const Region& a, const Region& b, double rel_tol) {
  const auto sa = boundary_segments(a), sb = boundary_segments(b);
  if (sa.empty()) return 0.0;
  if (sb.empty()) return kInf;
  const double tol = std::max(rel_tol, 1e-15) * std::max(bbox_diagonal(sa, sb), 1e-300);

  struct Interval {
    Point2 p, q;
    double fp, fq;
  };
  std::vector<Interval> stack;
  double best = 0.0;
  for (const auto& s : sa) {
    const double fp = distance_to(s.a, sb), fq = distance_to(s.b, sb);
    best = std::max({best, fp, fq});
    stack.push_back({s.a, s.b, fp, fq});
  }
  while (!stack.empty()) {
    const Interval iv = stack.back();
    stack.pop_back();
    const double len = std::hypot(iv.q.first - iv.p.first, iv.q.second - iv.p.second);
    double upper = 0.5 * (iv.fp + iv.fq + len);
    for (const auto& t : sb)
      upper = std::min(upper, std::max(point_segment_distance(iv.p, t), point_segment_distance(iv.q, t)));
    if (upper <= best + tol) continue;
    const Point2 m{0.5 * (iv.p.first + iv.q.first), 0.5 * (iv.p.second + iv.q.second)};
    const double fm = distance_to(m, sb);
    best = std::max(best, fm);
    stack.push_back({iv.p, m, iv.fp, fm});
    stack.push_back({m, iv.q, fm, iv.fq});
  }
  return best;
}

double hausdorff_distance(const Region& a, const Region& b, double rel_tol) {
  if (a.empty() && b.empty()) return 0.0;
  if (a.empty() || b.empty()) return kInf;
  return std::max(directed_hausdorff_distance(a, b, rel_tol), directed_hausdorff_distance(b, a, rel_tol));
}

RegionComparison compare_regions(const Region& a, const Region& b) {
  RegionComparison c;
  c.area_a = a.area();
  c.area_b = b.area();
  c.intersection_area = intersection(a, b).area();
  c.a_not_in_b_area = difference(a, b).area();
  c.b_not_in_a_area = difference(b, a).area();
  c.hausdorff_distance = hausdorff_distance(a, b);
  return c;
}

}  // namespace seahop

#include "seahop/reach/boundary_compare.h"

#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "seahop/models/io.h"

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

}  // namespace seahop

#pragma once
// The traced OCP boundary against a sampled family (families.h) of the same start apex: which fraction of
// the family's admitted apexes lie inside the boundary, how far the others are from it, and the area ratio.
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "seahop/reach/boundary.h"
#include "seahop/reach/families.h"

namespace seahop {

struct FamilyComparison {
  std::string family;            // unit | ramp | accel
  int admitted = 0;              // family points with status ok (and not bottomed out, with the spring limit)
  int inside = 0;                // of those, inside the OCP boundary (closed set)
  double inclusion = 0;          // inside / admitted (1 when admitted == 0)
  double max_outside_distance = 0;  // largest distance of an outside point to the boundary [apex units]
  int outside_beyond_tol = 0;    // outside points farther than tol from the boundary
  double tol = 1e-3;
  double family_area = 0;        // concave-hull area of the admitted points
  double area_ratio = 0;         // OCP area / family concave-hull area (NaN when the family area is 0)
};

// Compares with an already sampled family (sample_family / family_regions from the boundary's start apex and
// alpha_td): the points admitted under `spring_limit`, and `family_hull` (their concave hull) for the area.
FamilyComparison compare_with_family(const BoundaryResult& b, const std::vector<FamilyPoint>& points,
                                     bool spring_limit, const Region& family_hull, const std::string& family,
                                     double tol = 1e-3);
// Samples `motion` on `grid` from the boundary's start apex (same alpha_td) with the boundary's spring-limit
// setting, and compares.
FamilyComparison compare_with_family(const Params& p, const BoundaryOptions& o, const BoundaryResult& b,
                                     MotionClass motion, const FamilyGrid& grid, double tol = 1e-3);

nlohmann::json to_json(const FamilyComparison& c);

// Where the two tracers (rays and sweep lines) disagree by more than tol: each run of consecutive vertices
// (cyclic, in the polygon's order) of one tracer that lie farther than tol from the other's boundary. `beyond`
// says whether the run lies outside the other's polygon (this tracer found states the other missed: the
// other stopped in a local optimum there) or inside it (this tracer fell short).
struct UncertainArc {
  std::string tracer;  // "rays" | "sweep": whose vertices these are
  double xdot_min = 0, xdot_max = 0, y_min = 0, y_max = 0;  // the run's extent [m/s], [m]
  double gap = 0;      // largest distance of a run vertex to the other tracer's boundary [apex units]
  int vertices = 0;
  bool beyond = false;
};
std::vector<UncertainArc> uncertain_arcs(const BoundaryResult& rays, const BoundaryResult& sweep, double tol);
nlohmann::json to_json(const UncertainArc& a);

}  // namespace seahop

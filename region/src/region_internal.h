#pragma once
// Shared by the region implementation files only (not installed, CGAL-free).
#include <optional>
#include <vector>

#include "seahop/region/region.h"

namespace seahop {

struct RegionBuilder {
  static Region make(std::vector<RegionPiece> pieces, double area, std::optional<double> alpha = std::nullopt) {
    Region r;
    r.pieces_ = std::move(pieces);
    r.area_ = area;
    r.alpha_ = alpha;
    return r;
  }
};

namespace region_detail {

// Signed area of a ring (shoelace, positive when counter-clockwise), about the first vertex for accuracy.
double signed_area(const Ring& ring);

// Cleans a ring for use as a polygon boundary: drops a closing copy of the first vertex and repeated
// consecutive vertices, checks finiteness, non-collinearity and simplicity (exact predicates), and orients
// it counter-clockwise (ccw = true) or clockwise. Returns ok or the reason it is unusable.
RegionStatus normalise_ring(Ring& ring, bool ccw);

}  // namespace region_detail
}  // namespace seahop

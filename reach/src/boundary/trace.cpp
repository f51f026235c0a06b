// Ray-shooting trace of the true reachable-apex boundary (see boundary.h for the method): its stages in
// order (ray_trace.h).
#include "seahop/reach/boundary.h"

#include <chrono>
#include <cmath>

#include "ray_trace.h"

namespace seahop {

using namespace boundary_detail;
using ocp::ApexGoal;

namespace boundary_detail {
double scaled_angle(Point2 c, std::array<double, 2> s, double xdot, double y) {
  return std::atan2((y - c.second) / s[1], (xdot - c.first) / s[0]);
}
}  // namespace boundary_detail

BoundaryResult trace_boundary(const Params& p, const BoundaryOptions& o) {
  const auto t_start = std::chrono::steady_clock::now();
  BoundaryResult r;
  r.refinement.targets = static_cast<int>(o.refine_targets.size());
  r.refinement.tol = o.refine_tol;
  RayTrace trace(p, o, r);
  if (trace.start()) {
    trace.check_centre();
    trace.base_rays();
    trace.sag_rays();
    trace.refine_vertices();
    trace.probes();
    trace.targeted_refinement();
    trace.finish();
  }
  r.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return r;
}

}  // namespace seahop

// Two overlapping squares through the installed seahop::region (CGAL Booleans: GMP, MPFR at link time),
// plus references into seahop::ocp (Ipopt) and seahop::sysid (Ceres) that the linker must resolve.
#include <cstdio>

#include "seahop/ocp/ipopt_solver.h"
#include "seahop/region/region.h"
#include "seahop/sysid/fit.h"

int main() {
  const auto a = seahop::Region::from_polygon({{0, 0}, {2, 0}, {2, 2}, {0, 2}});
  const auto b = seahop::Region::from_polygon({{1, 1}, {3, 1}, {3, 3}, {1, 3}});
  const seahop::RegionComparison c = seahop::compare_regions(a, b);
  volatile auto solve = &seahop::ocp::solve;
  volatile auto fit = &seahop::sysid::fit_drops;
  std::printf("intersection_area %.17g\n", c.intersection_area);
  return (solve && fit && c.intersection_area == 1.0) ? 0 : 1;
}

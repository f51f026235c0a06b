// The goal of one ray of the boundary tracer (stance_ocp.h).
#include <cmath>

#include "seahop/ocp/stance_ocp.h"

namespace seahop::ocp {

ApexGoal ray_goal(Point2 c, std::array<double, 2> s, double th) {
  const double ct = std::cos(th), st = std::sin(th);
  ApexGoal g;
  // On the ray: the scaled offset from c has no component across it ...
  const double across0 = -st * c.first / s[0] + ct * c.second / s[1];
  g.rows.push_back({{0, -st / s[0], ct / s[1]}, across0, across0});
  // ... and lies beyond c along it, as far as possible.
  const double along0 = ct * c.first / s[0] + st * c.second / s[1];
  g.rows.push_back({{0, ct / s[0], st / s[1]}, along0, kInf});
  g.minimise = {0, -ct / s[0], -st / s[1]};
  return g;
}

}  // namespace seahop::ocp

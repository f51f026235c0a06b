// Step-length ranges at interior apexes of a traced boundary (boundary.h).
#include <algorithm>
#include <cmath>

#include "parallel.h"
#include "solve.h"
#include "seahop/models/simulator.h"

namespace seahop {

using namespace boundary_detail;
using ocp::ApexGoal;
using ocp::StanceOcp;
using ocp::StanceSolution;
using ocp::StanceTrajectory;

std::vector<StepLengthRange> step_length_ranges(const Params& p, const BoundaryOptions& o, const BoundaryResult& b,
                                                std::vector<Point2> targets) {
  std::vector<StepLengthRange> out;
  if (b.status != BoundaryStatus::ok || b.vertices.empty()) return out;
  const StanceOcp ocp(p, o.xdot, o.y, b.alpha_td, o.ocp);
  if (targets.empty()) {
    targets.push_back(b.center);
    const size_t n = b.vertices.size();
    for (size_t q = 0; q < 4; ++q) {
      const Point2& v = b.vertices[q * n / 4];
      targets.emplace_back(b.center.first + 0.5 * (v.first - b.center.first),
                           b.center.second + 0.5 * (v.second - b.center.second));
    }
  }
  // Two solves per target (min x, then max x), independent of each other: one parallel batch.
  const int n_targets = static_cast<int>(targets.size());
  std::vector<Results> solved = run_batch(2 * n_targets, o.workers, [&](int k) {
    const Point2& t = targets[k / 2];
    // Warm start from the vertex nearest to the target.
    size_t best = 0;
    double dbest = INFINITY;
    for (size_t i = 0; i < b.vertices.size(); ++i) {
      const double d = std::hypot((b.vertices[i].first - t.first) / b.scale[0],
                                  (b.vertices[i].second - t.second) / b.scale[1]);
      if (d < dbest) dbest = d, best = i;
    }
    std::vector<Guess> guesses{{"nearest vertex", b.ray_motions[best]}, {"passive", ocp.passive_guess()}};
    ApexGoal g = point_goal(t.first, t.second);
    g.minimise = {k % 2 == 0 ? 1.0 : -1.0, 0, 0};
    return Results{solve_with_retries(ocp, g, guesses, o.max_attempts)};
  });
  for (int q = 0; q < n_targets; ++q) {
    StepLengthRange s;
    s.xdot = targets[q].first;
    s.y = targets[q].second;
    s.apex_error = 0;
    s.ok = true;
    for (int side = 0; side < 2; ++side) {
      const Attempted& a = solved[2 * q + side][0];
      (side == 0 ? s.status_min : s.status_max) = a.record.ok ? "ok" : a.record.status;
      s.ok = s.ok && a.record.ok;
      if (a.record.ok) {
        (side == 0 ? s.x_min : s.x_max) = a.solution.apex[0];
        s.apex_error = std::max(s.apex_error, a.record.apex_error);
      }
    }
    out.push_back(s);
  }
  return out;
}

}  // namespace seahop

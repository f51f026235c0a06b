#pragma once
// The dh edge search shared by the step-class and the true-limits (OCP) deadbeat tolerance.
#include <cmath>
#include <string>

#include "seahop/deadbeat/deadbeat.h"

namespace seahop {

struct DhEdge {
  double dh = 0, bracket = 0;
  DeadbeatStatus beyond = DeadbeatStatus::ok;  // why the first dh beyond the edge fails
  bool at_limit = false;                       // still reachable at the search limit
};

// Stores an edge found in direction `dir` (> 0: rise, dh_max; < 0: drop, dh_min) into the result.
inline void set_edge(ToleranceEdges& t, const DhEdge& e, double dir) {
  (dir > 0 ? t.dh_max : t.dh_min) = e.dh;
  (dir > 0 ? t.dh_max_bracket : t.dh_min_bracket) = e.bracket;
  (dir > 0 ? t.beyond_max : t.beyond_min) = e.beyond;
  (dir > 0 ? t.dh_max_at_search_limit : t.dh_min_at_search_limit) = e.at_limit;
}

// The outward step of a search: the options' (or the method's default), at most the search limit.
inline ToleranceOptions with_search_step(ToleranceOptions topt, double method_default) {
  topt.search_step = std::min(topt.search_step > 0 ? topt.search_step : method_default, topt.search_limit);
  return topt;
}

// Walks outward from dh = 0 (reachable) in `dir` by search_step until a dh fails, then bisects the last
// bracket to bisect_tol. `solve(dh)` returns the status at dh (and may keep state for continuation).
// Assumes the reachable dh form an interval around 0 on the scale of search_step: this finds the edge of
// the interval that contains dh = 0 (docs/deadbeat.md shows a gap beyond it for some classes).
// topt.progress hears the solves done: of a total not known while walking outward (the walk may stop at
// any step), then, once the edge is bracketed, of the solves done plus the bisections left (exact).
template <class Solve>
DhEdge find_dh_edge(Solve&& solve, const ToleranceOptions& topt, double dir) {
  DhEdge edge;
  double lo = 0, hi = 0;
  long done = 0;
  const std::string stage = dir > 0 ? "dh_max search" : "dh_min search";
  auto bisections = [&](double width) {
    return width > topt.bisect_tol ? static_cast<long>(std::ceil(std::log2(width / topt.bisect_tol))) : 0L;
  };
  auto tick = [&](long left) { ++done, report(topt.progress, stage, done, left < 0 ? kUnknownTotal : done + left); };
  for (;;) {
    hi = lo + dir * topt.search_step;
    if (std::fabs(hi) >= topt.search_limit) hi = dir * topt.search_limit;
    const DeadbeatStatus s = solve(hi);
    if (s != DeadbeatStatus::ok) {
      edge.beyond = s;
      tick(bisections(std::fabs(hi - lo)));
      break;
    }
    tick(-1);  // still walking: how far is not known
    lo = hi;
    if (std::fabs(lo) >= topt.search_limit) {
      edge.at_limit = true;
      edge.dh = lo;
      return edge;
    }
  }
  while (std::fabs(hi - lo) > topt.bisect_tol) {
    const double mid = 0.5 * (lo + hi);
    const DeadbeatStatus s = solve(mid);
    if (s == DeadbeatStatus::ok) {
      lo = mid;
    } else {
      hi = mid;
      edge.beyond = s;
    }
    tick(bisections(std::fabs(hi - lo)));
  }
  edge.dh = lo;
  edge.bracket = std::fabs(hi - lo);
  return edge;
}

}  // namespace seahop

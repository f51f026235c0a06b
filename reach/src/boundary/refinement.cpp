// The ray tracer's stage 5 (ray_trace.h): rays through the reachable targets that the polygon leaves outside,
// and branch propagation from the vertices they find.
#include <algorithm>
#include <cmath>

#include "ray_trace.h"

namespace seahop::boundary_detail {

namespace {

// Outside distance of a target (0 when inside the closed polygon).
double outside(const Region& reg, const Point2& t) {
  return reg.contains(t.first, t.second) ? 0.0 : reg.distance_to_boundary(t.first, t.second);
}

}  // namespace

void RayTrace::count_outside(const Region& reg, int& n, double& worst) const {
  n = 0;
  worst = 0;
  for (const Point2& t : o_.refine_targets) {
    const double d = outside(reg, t);
    worst = std::max(worst, d);
    if (d > o_.refine_tol) ++n;
  }
}

// Branch propagation: a refinement vertex may lie on a better branch of local optima than its neighbours
// (their rays, warm-started along the base trace, stopped on another one: the saw-tooth between the
// epsilon-constraint tracer's vertices on the new set's unit limits). Each neighbour's ray is re-solved
// from the new vertex's motion and replaced where it reaches farther, moving outward while that improves.
Attempted RayTrace::propagation_try(size_t from, size_t j) const {
  return solve_with_retries(*start_.ocp, ray_goal(r_.center, r_.scale, found_[j].angle),
                            {{"propagated neighbour", found_[from].motion, true}}, 1);
}

// Moves outward from vertex `from` in direction dir, starting with the try `a` at its neighbour j.
void RayTrace::propagate_chain(size_t from, size_t j, int dir, Attempted a) {
  auto radius = [&](const std::array<double, 3>& x) {
    return std::hypot((x[1] - cx_) / r_.scale[0], (x[2] - cy_) / r_.scale[1]);
  };
  const size_t n = found_.size();
  for (int step = 0;;) {
    // The try is on the starting mesh, compared with the neighbour's optimum there: only a better branch is
    // refined (most tries do not improve, and a refined try costs several solves on finer meshes).
    const bool better = a.record.ok && (!adaptive_ || std::isnan(found_[j].coarse[1]) ||
                                        radius(a.coarse_apex) > radius(found_[j].coarse) + 1e-6);
    if (better) refine_attempt(*start_.ocp, ray_goal(r_.center, r_.scale, found_[j].angle), a, vertex_accuracy_);
    a.record.role = "propagate";
    a.record.index = static_cast<int>(j);
    a.record.angle = found_[j].angle;
    account(r_, a.record);
    if (!better || radius(a.solution.apex) <= radius(found_[j].apex) + 1e-6) return;
    note_unestimated(r_, a.record);
    found_[j].apex = a.solution.apex;
    found_[j].error = a.record.error_estimate;
    found_[j].motion = std::move(a.solution.trajectory);
    found_[j].coarse = a.coarse_apex;
    ++r_.refinement.propagated;
    from = j;
    if (++step >= o_.propagate_steps || step + 2 >= static_cast<int>(n)) return;
    j = (from + n + dir) % n;
    a = propagation_try(from, j);
  }
}

// The first step from each new vertex to each side is one parallel batch (most stop there); a chain that
// improves goes on serially.
void RayTrace::propagate(const std::vector<double>& angles) {
  const size_t n = found_.size();
  if (o_.propagate_steps < 1 || n < 3) return;
  auto index_of = [&](double th) {
    size_t idx = 0;
    while (idx < found_.size() && found_[idx].angle != th) ++idx;
    return idx;
  };
  std::vector<std::pair<size_t, int>> steps;  // (from, dir)
  for (double th : angles)
    if (index_of(th) < n)
      for (int dir : {-1, +1}) steps.emplace_back(index_of(th), dir);
  std::vector<Results> first = run_batch(static_cast<int>(steps.size()), o_.workers, [&](int k) {
    const auto [from, dir] = steps[k];
    return Results{propagation_try(from, (from + n + dir) % n)};
  });
  for (size_t k = 0; k < steps.size(); ++k) {
    const auto [from, dir] = steps[k];
    propagate_chain(from, (from + n + dir) % n, dir, std::move(first[k][0]));
  }
}

// 5. A ray through every reachable target that the polygon leaves outside, in rounds.
void RayTrace::targeted_refinement() {
  BoundaryRefinement& rf = r_.refinement;
  rf.targets = static_cast<int>(o_.refine_targets.size());
  rf.tol = o_.refine_tol;
  if (o_.refine_targets.empty() || found_.size() < 3) return;
  Region reg = polygon();
  count_outside(reg, rf.outside_before, rf.max_outside_before);
  std::vector<double> tried;  // refinement ray angles (normalised to [th0, th0 + 2 pi))
  const size_t solves_before = r_.solves.size();
  for (int round = 0; round < o_.refine_rounds && reg.status() == RegionStatus::ok && !rf.budget_exhausted; ++round) {
    std::vector<std::pair<double, size_t>> out;  // (outside distance, target index)
    for (size_t q = 0; q < o_.refine_targets.size(); ++q) {
      const double d = outside(reg, o_.refine_targets[q]);
      if (d > o_.refine_tol) out.push_back({d, q});
    }
    if (out.empty()) break;
    std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    // One ray per polygon gap and round (the worst target there), solved as one parallel batch: every ray
    // depends only on the polygon at the start of the round. Targets a new vertex covers are skipped in the
    // next round.
    struct Pick {
      size_t q;
      double th;
      size_t hi;  // the first vertex at or past th: the gap is (hi - 1, hi)
    };
    std::vector<Pick> picks;
    for (const auto& [d0, q] : out) {
      const Point2& t = o_.refine_targets[q];
      const double th = normalised(scaled_angle(r_.center, r_.scale, t.first, t.second));
      bool again = false;
      for (double e : tried) again = again || std::abs(e - th) < 1e-9;
      for (const Pick& k : picks) again = again || std::abs(k.th - th) < 1e-9;
      if (again) continue;
      const size_t n = found_.size();
      size_t hi = 0;
      while (hi < n && found_[hi].angle < th) ++hi;
      hi %= n;
      if (std::any_of(picks.begin(), picks.end(), [&](const Pick& k) { return k.hi == hi; })) continue;
      if (rf.rays + static_cast<int>(picks.size()) >= o_.refine_budget) {
        rf.budget_exhausted = true;
        break;
      }
      picks.push_back({q, th, hi});
    }
    if (picks.empty()) break;
    std::vector<Results> solved = run_batch(static_cast<int>(picks.size()), o_.workers, [&](int k) {
      const Pick& pk = picks[k];
      const size_t n = found_.size();
      // Warm start from the target's own motion (a sweep vertex), then the two vertices bracketing the ray.
      std::vector<ocp::StanceTrajectory> near;
      if (pk.q < o_.refine_motions.size() && !o_.refine_motions[pk.q].empty()) near.push_back(o_.refine_motions[pk.q]);
      near.push_back(found_[(pk.hi + n - 1) % n].motion);
      near.push_back(found_[pk.hi].motion);
      return Results{solve_ray(ray_angle(pk.th), near)};
    }, [&](int done, int total) { report(o_.progress, "refinement rays", done, total); });
    std::vector<double> added;
    for (size_t k = 0; k < picks.size(); ++k) {
      tried.push_back(picks[k].th);
      ++rf.rays;
      current_ = reg;
      const bool ok = shoot(ray_angle(picks[k].th), std::move(solved[k][0]), &o_.refine_targets[picks[k].q]);
      if (last_short_) ++rf.short_rays;
      if (ok) {
        by_angle();
        added.push_back(ray_angle(picks[k].th));
        reg = polygon();
      } else if (!last_short_) {
        ++rf.failed_rays;
      }
    }
    solved.clear();
    propagate(added);
    probes();
    reg = polygon();
    ++rf.rounds;
    if (reg.status() != RegionStatus::ok) break;
  }
  rf.extra_solves = static_cast<int>(r_.solves.size() - solves_before);
  count_outside(reg, rf.outside_after, rf.max_outside_after);
  if (rf.outside_after > 0)
    r_.warnings.push_back("refinement: " + std::to_string(rf.outside_after) + " of " + std::to_string(rf.targets) +
                          " reachable targets are still outside the boundary by more than " + fmt(o_.refine_tol) +
                          " (largest " + fmt(rf.max_outside_after) + ")");
}

}  // namespace seahop::boundary_detail

// Ray-shooting trace of the true reachable-apex boundary (see boundary.h for the method).
#include "seahop/reach/boundary.h"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cmath>
#include <utility>

#include <nlohmann/json.hpp>

#include "seahop/base/io.h"
#include "seahop/models/simulator.h"
#include "parallel.h"
#include "solve.h"

namespace seahop {

using namespace boundary_detail;
using ocp::ApexGoal;
using ocp::StanceOcp;
using ocp::StanceSolution;
using ocp::StanceTrajectory;

namespace {

double scaled_angle(Point2 c, std::array<double, 2> s, double xdot, double y) {
  return std::atan2((y - c.second) / s[1], (xdot - c.first) / s[0]);
}

// How far the boundary curve bulges beyond the chord b-c, in apex units (xdot, y): the chord length times
// the angles it makes with the tangents at b and c (estimated by the secants a-c and b-d), over 8. Exact to
// leading order for a circular arc, and it vanishes as the chord shrinks, so bisection converges.
constexpr double kChordShare = 0.05;
// Parallel work units of the base trace: uniform rays in warm-started chains of kChain, sag rays kBatch at a
// time. Fixed numbers, so that the vertices do not depend on the thread count.
constexpr int kChain = 4;
constexpr int kBatch = 4;

double sag_estimate(const std::array<double, 3>& a, const std::array<double, 3>& b, const std::array<double, 3>& c,
                    const std::array<double, 3>& d) {
  auto angle = [](double ux, double uy, double vx, double vy) {
    return std::abs(std::atan2(ux * vy - uy * vx, ux * vx + uy * vy));
  };
  const double cx = c[1] - b[1], cy = c[2] - b[2];
  const double len = std::hypot(cx, cy);
  if (len == 0) return 0;
  const double t1 = angle(cx, cy, c[1] - a[1], c[2] - a[2]);
  const double t2 = angle(cx, cy, d[1] - b[1], d[2] - b[2]);
  return len * (t1 + t2) / 8.0;
}

}  // namespace

ApexGoal ray_goal(Point2 c, std::array<double, 2> s, double th) {
  const double ct = std::cos(th), st = std::sin(th);
  ApexGoal g;
  g.rows.push_back({{0, -st / s[0], ct / s[1]}, -st * c.first / s[0] + ct * c.second / s[1],
                    -st * c.first / s[0] + ct * c.second / s[1]});
  const double along0 = ct * c.first / s[0] + st * c.second / s[1];
  g.rows.push_back({{0, ct / s[0], st / s[1]}, along0, ocp::kInf});
  g.minimise = {0, -ct / s[0], -st / s[1]};
  return g;
}

BoundaryResult trace_boundary(const Params& p, const BoundaryOptions& o) {
  const auto t_start = std::chrono::steady_clock::now();
  BoundaryResult r;
  r.refinement.targets = static_cast<int>(o.refine_targets.size());
  r.refinement.tol = o.refine_tol;
  // 1. Extremes: extent and centre.
  const TraceStart start(p, o, r);
  if (!start.ok) return r;
  const StanceOcp& ocp = *start.ocp;
  const Guess& passive = start.passive;
  const std::vector<Guess>& family = start.family;
  const std::vector<Attempted>& extremes = start.extremes;
  std::vector<const Attempted*> good;
  for (const auto& e : extremes)
    if (e.record.ok) good.push_back(&e);
  if (good.empty()) {
    r.status = "infeasible";
    r.warnings.push_back("no admissible motion found for any extreme (every guess failed): the reachable set is "
                         "empty or was not found");
    r.region = Region::empty(RegionStatus::empty_input);
    r.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
    return r;
  }
  double lo_x = INFINITY, hi_x = -INFINITY, lo_y = INFINITY, hi_y = -INFINITY, cx = 0, cy = 0;
  for (const Attempted* e : good) {
    lo_x = std::min(lo_x, e->solution.apex[1]);
    hi_x = std::max(hi_x, e->solution.apex[1]);
    lo_y = std::min(lo_y, e->solution.apex[2]);
    hi_y = std::max(hi_y, e->solution.apex[2]);
    cx += e->solution.apex[1] / good.size();
    cy += e->solution.apex[2] / good.size();
  }
  r.center = {cx, cy};
  r.scale = {std::max(0.5 * (hi_x - lo_x), 1e-4), std::max(0.5 * (hi_y - lo_y), 1e-4)};
  if (good.size() < 4) r.warnings.push_back("only " + std::to_string(good.size()) + " of 4 extremes solved");

  // 2. Is the centre reachable? (The rays are only meaningful from an interior point.)
  StanceTrajectory center_motion;
  {
    std::vector<Guess> guesses{passive};
    for (const Attempted* e : good) guesses.push_back({"extreme " + std::to_string(e->record.index), e->solution.trajectory});
    Attempted a = solve_with_retries(ocp, point_goal(cx, cy), guesses, o.max_attempts);
    a.record.role = "center";
    account(r, a.record);
    if (a.record.ok) center_motion = a.solution.trajectory;
    if (!a.record.ok)
      r.warnings.push_back("the centre (" + std::to_string(cx) + ", " + std::to_string(cy) +
                           ") is not reachable: the region is not star-shaped from it (or not convex)");
  }

  // 3. Rays, starting towards the max-speed extreme so that the first ray is warm-started from it.
  const Attempted* first = good.front();
  const double th0 = scaled_angle(r.center, r.scale, first->solution.apex[1], first->solution.apex[2]);
  const int P = std::max(3, o.points);
  struct Vertex {
    double angle;  // in [th0, th0 + 2 pi)
    std::array<double, 3> apex;
    StanceTrajectory motion;
    double error;  // estimated discretisation error (NaN: none)
    std::array<double, 3> coarse;  // its optimum on the starting mesh
    int ray = -1;     // ray index (-1: an extreme)
    int record = -1;  // its solve record in r.solves while not yet refined (-1: refined, or an extreme)
    StanceSolution pending;  // the starting-mesh optimum awaiting refinement (record >= 0)
  };
  const Accuracy vertex_accuracy{&o.accuracy, ocp::ErrorMeasure::apex_distance};
  const bool adaptive = o.accuracy.mode == ocp::MeshMode::adaptive;
  std::vector<Vertex> found;
  int ray_index = 0;
  // The solve of one ray, warm-started from `near` (neighbouring vertices' motions), then the other guesses.
  // It depends only on its arguments and the fixed start of the trace (extremes, centre), so that a batch of
  // rays can run in worker processes in any order (parallel.h).
  // refine = false leaves the optimum on the starting mesh (refined later, in one batch).
  auto solve_ray = [&](double th, const std::vector<StanceTrajectory>& near, bool refine = true) -> Attempted {
    std::vector<Guess> guesses;
    for (const StanceTrajectory& n : near)
      if (!n.empty()) guesses.push_back({"neighbour", n, true});
    const Attempted* nearest = nullptr;
    double best = INFINITY;
    for (const Attempted* e : good) {
      const double d = std::abs(std::remainder(
          scaled_angle(r.center, r.scale, e->solution.apex[1], e->solution.apex[2]) - th, 2.0 * M_PI));
      if (d < best) best = d, nearest = e;
    }
    guesses.push_back({"extreme " + std::to_string(nearest->record.index), nearest->solution.trajectory});
    guesses.push_back(passive);
    guesses.insert(guesses.end(), family.begin(), family.end());
    return solve_with_retries(ocp, ray_goal(r.center, r.scale, th), guesses, o.max_attempts,
                              refine ? vertex_accuracy : Accuracy{});
  };
  // Star-shapedness probe of a vertex: the middle of the segment centre -> vertex must be reachable too.
  struct Probe {
    int index;
    double angle;
    std::array<double, 3> apex;
    StanceTrajectory motion;
  };
  auto solve_probe = [&](const Probe& q) {
    const double px = cx + 0.5 * (q.apex[1] - cx), py = cy + 0.5 * (q.apex[2] - cy);
    // First from the motion halfway between the centre's and the vertex's: the apex map is smooth, so it
    // lands near the probe point (from the vertex's own motion a probe took 25 iterations).
    std::vector<Guess> guesses;
    if (!center_motion.empty()) guesses.push_back({"halfway motion", ocp::blend(center_motion, q.motion, 0.5), true});
    guesses.push_back({"ray solution", q.motion, true});
    guesses.push_back(passive);
    Attempted pr = solve_with_retries(ocp, point_goal(px, py), guesses, center_motion.empty() ? 2 : 3);
    pr.record.role = "probe";
    pr.record.index = q.index;
    pr.record.angle = q.angle;
    return pr;
  };
  auto account_probe = [&](const Attempted& pr) {
    account(r, pr.record);
    if (!pr.record.ok)
      r.warnings.push_back("not star-shaped: ray " + std::to_string(pr.record.index) + " leaves the region between "
                           "the centre and its boundary point (probe at half radius: " + pr.record.status + ")");
  };
  std::vector<Probe> pending_probes;  // solved as one batch after the base rays and after each refinement round
  // One ray (solved in a batch), accounted and inserted.
  // With a target (refinement), a vertex that stops short of the target by more than refine_tol is a local
  // optimum strictly dominated along its ray by a reachable apex: it is reported, not inserted.
  bool last_short = false;
  Region current;  // the polygon before a refinement ray
  auto shoot = [&](double th, Attempted&& solved, const Point2* target = nullptr) -> bool {
    last_short = false;
    const int i = ray_index++;
    Attempted a = std::move(solved);
    a.record.role = target ? "refine" : "ray";
    a.record.index = i;
    a.record.angle = th;
    // A base ray solved on the starting mesh only is refined with the others after the base trace.
    const bool unrefined = adaptive && awaits_refinement(a.record);
    const int record_at = static_cast<int>(r.solves.size());
    account(r, a.record);
    if (!unrefined) note_unestimated(r, a.record);
    if (!a.record.ok) {
      ++r.failed_rays;
      r.warnings.push_back(std::string(target ? "refinement ray " : "ray ") + std::to_string(i) + " failed after " +
                           std::to_string(a.record.attempts) + " attempts; its vertex is left out");
      return false;
    }
    if (target) {
      // The transcription's admissible set is a little smaller than the true one (L_a'' linear per interval
      // cannot switch inside an interval; the rate and travel bounds are conservative Bernstein bounds), so a
      // ray through a reachable target can stop short of it. Then the ray is re-solved on finer meshes
      // (2x, 4x intervals), warm-started from the coarser solution; the farthest verified vertex is kept.
      // (An adaptive mesh is already refined to tol: then the ray is reported short as it stands.)
      auto shortfall = [&](const std::array<double, 3>& apex) {
        return std::hypot(target->first - cx, target->second - cy) - std::hypot(apex[1] - cx, apex[2] - cy);
      };
      for (int factor : {2, 4}) {
        if (adaptive) break;
        if (shortfall(a.solution.apex) <= o.refine_tol) break;
        ocp::StanceOcpOptions fo = o.ocp;
        fo.intervals = o.ocp.intervals * factor;
        const StanceOcp fine(p, o.xdot, o.y, r.alpha_td, fo);
        Attempted f = solve_with_retries(
            fine, ray_goal(r.center, r.scale, th),
            {{"coarser mesh solution", a.solution.trajectory, true},
             {"passive", fine.passive_guess()}},
            2, vertex_accuracy);
        f.record.role = "refine";
        f.record.index = i;
        f.record.angle = th;
        f.record.guess = "intervals " + std::to_string(fo.intervals) + ": " + f.record.guess;
        account(r, f.record);
        if (!f.record.ok) break;
        if (shortfall(f.solution.apex) < shortfall(a.solution.apex)) a = std::move(f);
      }
      const double short_by = shortfall(a.solution.apex);
      if (short_by > o.refine_tol) {
        last_short = true;
        // Kept only where it extends the polygon (it is a verified reachable apex either way).
        const bool extends = !current.contains(a.solution.apex[1], a.solution.apex[2]);
        r.warnings.push_back("refinement ray " + std::to_string(i) + " stops " + fmt(short_by) +
                             " short of its reachable target (" + std::to_string(target->first) + ", " +
                             std::to_string(target->second) + ") on the finest mesh" +
                             (extends ? "; its vertex still extends the boundary" : "; left out"));
        if (!extends) return false;
      }
    }
    // 4. Star-shapedness probe (solved in batches: solve_pending_probes).
    if (o.probe) pending_probes.push_back({i, th, a.solution.apex, a.solution.trajectory});
    Vertex v{th, a.solution.apex, a.solution.trajectory, a.record.error_estimate, a.coarse_apex, i, -1, {}};
    if (unrefined && !target) {
      v.record = record_at;
      v.pending = std::move(a.solution);
    }
    found.push_back(std::move(v));
    return true;
  };
  auto by_angle = [&] {
    std::stable_sort(found.begin(), found.end(), [](const Vertex& a, const Vertex& b) { return a.angle < b.angle; });
  };

  // Half the rays uniformly in angle, in chains of kChain, each ray warm-started from the previous one of
  // its chain (the first chain from the max-speed extreme, the others from their nearest extreme). The
  // chains are independent, so they run in parallel; their length does not depend on the thread count.
  const int P0 = std::min(P, std::max(8, P / 2));
  const int chains = (P0 + kChain - 1) / kChain;
  long rays_done = 0;
  auto ray_progress = [&](long add) {
    rays_done += add;
    report(o.progress, "boundary rays", rays_done, P);
  };
  auto chain = [&](int c) {
    Results out;
    StanceTrajectory prev = c == 0 ? first->solution.trajectory : StanceTrajectory{};
    for (int i = c * kChain; i < std::min(P0, (c + 1) * kChain); ++i) {
      Attempted a = solve_ray(th0 + 2.0 * M_PI * i / P0,
                              prev.empty() ? std::vector<StanceTrajectory>{} : std::vector<StanceTrajectory>{prev},
                              !adaptive);
      if (a.record.ok) prev = a.solution.trajectory;
      out.push_back(std::move(a));
    }
    return out;
  };
  std::vector<Results> base = run_batch(chains, o.threads, chain, [&](int, int) { ray_progress(0); });
  for (int c = 0, i = 0; c < chains; ++c)
    for (Attempted& a : base[c]) {
      shoot(th0 + 2.0 * M_PI * i++ / P0, std::move(a));
      ray_progress(1);
    }
  base.clear();
  // ... plus the four extremes, which are boundary points too (the region is pointed at its extreme heights,
  // where uniform rays would cut the tip off) ...
  for (const Attempted* e : good) {
    double th = scaled_angle(r.center, r.scale, e->solution.apex[1], e->solution.apex[2]);
    th = th0 + std::fmod(std::fmod(th - th0, 2.0 * M_PI) + 2.0 * M_PI, 2.0 * M_PI);
    found.push_back({th, e->solution.apex, e->solution.trajectory, e->record.error_estimate, e->coarse_apex, -1, -1, {}});
  }
  by_angle();
  // Angles are kept in [th0, th0 + 2 pi) to sort the vertices; a ray is shot at the plain angle.
  auto ray_angle = [&](double th) { return th >= th0 + 2.0 * M_PI ? th - 2.0 * M_PI : th; };
  // ... and the other half where the polygon is least accurate: the gaps with the largest estimated sag,
  // kBatch at a time (solved in parallel, each warm-started from the two vertices bracketing it).
  std::vector<double> exhausted;  // mid-angles whose ray failed: not tried twice
  for (int extra = P0; extra < P && found.size() >= 3;) {
    const size_t n = found.size();
    struct Gap {
      double sag, mid;
      size_t at;
    };
    std::vector<Gap> gaps;
    for (size_t i = 0; i < n; ++i) {
      const Vertex &a = found[(i + n - 1) % n], &b = found[i], &c = found[(i + 1) % n], &d = found[(i + 2) % n];
      // The sag estimate misses bulges that the neighbours do not show; a small share of the chord length
      // keeps long gaps from being starved.
      const double chord = std::hypot(c.apex[1] - b.apex[1], c.apex[2] - b.apex[2]);
      const double sag = std::max(sag_estimate(a.apex, b.apex, c.apex, d.apex), kChordShare * chord);
      const double hi = i + 1 < n ? c.angle : c.angle + 2.0 * M_PI;
      const double mid = 0.5 * (b.angle + hi);
      bool tried = false;
      for (double e : exhausted) tried = tried || std::abs(e - mid) < 1e-12;
      if (!tried) gaps.push_back({sag, mid, i});
    }
    if (gaps.empty()) break;
    std::stable_sort(gaps.begin(), gaps.end(), [](const Gap& a, const Gap& b) { return a.sag > b.sag; });
    gaps.resize(std::min<size_t>({gaps.size(), static_cast<size_t>(kBatch), static_cast<size_t>(P - extra)}));
    std::vector<Results> solved = run_batch(static_cast<int>(gaps.size()), o.threads, [&](int k) {
      const Gap& g = gaps[k];
      return Results{solve_ray(ray_angle(g.mid), {found[g.at].motion, found[(g.at + 1) % n].motion}, !adaptive)};
    });
    for (size_t k = 0; k < gaps.size(); ++k) {
      if (!shoot(ray_angle(gaps[k].mid), std::move(solved[k][0]))) exhausted.push_back(gaps[k].mid);
      ray_progress(1);
      ++extra;
    }
    by_angle();
  }
  // The base rays' vertices to tol, one batch: each refinement depends only on its own optimum, and as the
  // last stage of the base trace it keeps every worker busy (the chains before it warm-start each other on
  // the starting mesh, where a solve is several times cheaper).
  {
    std::vector<size_t> todo;
    for (size_t k = 0; k < found.size(); ++k)
      if (found[k].record >= 0) todo.push_back(k);
    std::vector<Results> refined = run_batch(static_cast<int>(todo.size()), o.threads, [&](int k) {
      const Vertex& v = found[todo[k]];
      Attempted a{r.solves[v.record], v.pending, v.coarse};
      refine_attempt(ocp, ray_goal(r.center, r.scale, v.angle), a, vertex_accuracy);
      return Results{std::move(a)};
    }, [&](int done, int total) { report(o.progress, "refining rays", done, total); });
    for (size_t k = 0; k < todo.size(); ++k) {
      Vertex& v = found[todo[k]];
      Attempted& a = refined[k][0];
      r.iterations += a.record.iterations - r.solves[v.record].iterations;
      r.solves[v.record] = a.record;
      note_unestimated(r, a.record);
      v.apex = a.solution.apex;
      v.error = a.record.error_estimate;
      v.motion = std::move(a.solution.trajectory);
      v.record = -1;
      v.pending = {};
      for (Probe& q : pending_probes)
        if (q.index == v.ray) q.apex = v.apex, q.motion = v.motion;
    }
    recount_verification(r);
    by_angle();
  }
  // The probes of the base rays (and later of each refinement round): one batch.
  auto solve_pending_probes = [&] {
    std::vector<Results> probes = run_batch(static_cast<int>(pending_probes.size()), o.threads,
                                            [&](int k) { return Results{solve_probe(pending_probes[k])}; },
                                            [&](int done, int total) { report(o.progress, "probes", done, total); });
    for (Results& pr : probes) account_probe(pr[0]);
    pending_probes.clear();
  };
  solve_pending_probes();

  // 5. Targeted refinement: a ray through every reachable target that the polygon leaves outside.
  BoundaryRefinement& rf = r.refinement;
  rf.targets = static_cast<int>(o.refine_targets.size());
  rf.tol = o.refine_tol;
  auto polygon = [&] {
    std::vector<std::array<double, 3>> apexes;
    for (const Vertex& v : found) apexes.push_back(v.apex);
    std::vector<Point2> ring;
    for (size_t i : distinct_vertices(apexes, r.scale)) ring.emplace_back(apexes[i][1], apexes[i][2]);
    return ring.size() >= 3 ? Region::from_polygon(ring) : Region::empty(RegionStatus::empty_input);
  };
  // Outside distance of a target (0 when inside the closed polygon).
  auto outside = [](const Region& reg, const Point2& t) {
    return reg.contains(t.first, t.second) ? 0.0 : reg.distance_to_boundary(t.first, t.second);
  };
  auto count_outside = [&](const Region& reg, int& n, double& worst) {
    n = 0;
    worst = 0;
    for (const Point2& t : o.refine_targets) {
      const double d = outside(reg, t);
      worst = std::max(worst, d);
      if (d > o.refine_tol) ++n;
    }
  };
  // Branch propagation: a refinement vertex may lie on a better branch of local optima than its neighbours
  // (their rays, warm-started along the base trace, stopped on another one: the saw-tooth between sweep
  // vertices on the new set's unit limits). Each neighbour's ray is re-solved from the new vertex's motion
  // and replaced where it reaches farther, moving outward while that improves.
  auto radius = [&](const std::array<double, 3>& a) {
    return std::hypot((a[1] - cx) / r.scale[0], (a[2] - cy) / r.scale[1]);
  };
  auto index_of = [&](double th) {
    size_t idx = 0;
    while (idx < found.size() && found[idx].angle != th) ++idx;
    return idx;
  };
  auto propagation_try = [&](size_t from, size_t j) {
    return solve_with_retries(ocp, ray_goal(r.center, r.scale, found[j].angle),
                              {{"propagated neighbour", found[from].motion, true}}, 1);
  };
  // Moves outward from vertex `from` in direction dir, starting with the try `a` at its neighbour j.
  auto propagate_chain = [&](size_t from, size_t j, int dir, Attempted a) {
    const size_t n = found.size();
    for (int step = 0;;) {
      // The try is on the starting mesh, compared with the neighbour's optimum there: only a better branch
      // is refined (most tries do not improve, and a refined try costs several solves on finer meshes).
      const bool better = a.record.ok && (!adaptive || std::isnan(found[j].coarse[1]) ||
                                          radius(a.coarse_apex) > radius(found[j].coarse) + 1e-6);
      if (better) refine_attempt(ocp, ray_goal(r.center, r.scale, found[j].angle), a, vertex_accuracy);
      a.record.role = "propagate";
      a.record.index = static_cast<int>(j);
      a.record.angle = found[j].angle;
      account(r, a.record);
      if (!better || radius(a.solution.apex) <= radius(found[j].apex) + 1e-6) return;
      note_unestimated(r, a.record);
      found[j].apex = a.solution.apex;
      found[j].error = a.record.error_estimate;
      found[j].motion = std::move(a.solution.trajectory);
      found[j].coarse = a.coarse_apex;
      ++r.refinement.propagated;
      from = j;
      if (++step >= o.propagate_steps || step + 2 >= static_cast<int>(n)) return;
      j = (from + n + dir) % n;
      a = propagation_try(from, j);
    }
  };
  // The first step from each new vertex to each side is one parallel batch (most stop there); a chain
  // that improves goes on serially.
  auto propagate = [&](const std::vector<double>& angles) {
    const size_t n = found.size();
    if (o.propagate_steps < 1 || n < 3) return;
    std::vector<std::pair<size_t, int>> steps;  // (from, dir)
    for (double th : angles)
      if (index_of(th) < n)
        for (int dir : {-1, +1}) steps.emplace_back(index_of(th), dir);
    std::vector<Results> first = run_batch(static_cast<int>(steps.size()), o.threads, [&](int k) {
      const auto [from, dir] = steps[k];
      return Results{propagation_try(from, (from + n + dir) % n)};
    });
    for (size_t k = 0; k < steps.size(); ++k) {
      const auto [from, dir] = steps[k];
      propagate_chain(from, (from + n + dir) % n, dir, std::move(first[k][0]));
    }
  };
  if (!o.refine_targets.empty() && found.size() >= 3) {
    Region reg = polygon();
    count_outside(reg, rf.outside_before, rf.max_outside_before);
    std::vector<double> tried;  // refinement ray angles (normalised to [th0, th0 + 2 pi))
    const size_t solves_before = r.solves.size();
    for (int round = 0; round < o.refine_rounds && reg.status() == RegionStatus::ok && !rf.budget_exhausted;
         ++round) {
      std::vector<std::pair<double, size_t>> out;  // (outside distance, target index)
      for (size_t q = 0; q < o.refine_targets.size(); ++q) {
        const double d = outside(reg, o.refine_targets[q]);
        if (d > o.refine_tol) out.push_back({d, q});
      }
      if (out.empty()) break;
      std::stable_sort(out.begin(), out.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
      // One ray per polygon gap and round (the worst target there), solved as one parallel batch: every ray
      // depends only on the polygon at the start of the round. Targets a new vertex covers are skipped
      // in the next round.
      struct Pick {
        size_t q;
        double th;
        size_t hi;  // the first vertex at or past th: the gap is (hi - 1, hi)
      };
      std::vector<Pick> picks;
      for (const auto& [d0, q] : out) {
        const Point2& t = o.refine_targets[q];
        double th = scaled_angle(r.center, r.scale, t.first, t.second);
        th = th0 + std::fmod(std::fmod(th - th0, 2.0 * M_PI) + 2.0 * M_PI, 2.0 * M_PI);
        bool again = false;
        for (double e : tried) again = again || std::abs(e - th) < 1e-9;
        for (const Pick& k : picks) again = again || std::abs(k.th - th) < 1e-9;
        if (again) continue;
        const size_t n = found.size();
        size_t hi = 0;
        while (hi < n && found[hi].angle < th) ++hi;
        hi %= n;
        if (std::any_of(picks.begin(), picks.end(), [&](const Pick& k) { return k.hi == hi; })) continue;
        if (rf.rays + static_cast<int>(picks.size()) >= o.refine_budget) {
          rf.budget_exhausted = true;
          break;
        }
        picks.push_back({q, th, hi});
      }
      if (picks.empty()) break;
      std::vector<Results> solved = run_batch(static_cast<int>(picks.size()), o.threads, [&](int k) {
        const Pick& pk = picks[k];
        const size_t n = found.size();
        // Warm start from the target's own motion (a sweep vertex), then the two vertices bracketing the ray.
        std::vector<StanceTrajectory> near;
        if (pk.q < o.refine_motions.size() && !o.refine_motions[pk.q].empty()) near.push_back(o.refine_motions[pk.q]);
        near.push_back(found[(pk.hi + n - 1) % n].motion);
        near.push_back(found[pk.hi].motion);
        return Results{solve_ray(ray_angle(pk.th), near)};
      }, [&](int done, int total) { report(o.progress, "refinement rays", done, total); });
      std::vector<double> added;
      for (size_t k = 0; k < picks.size(); ++k) {
        tried.push_back(picks[k].th);
        ++rf.rays;
        current = reg;
        const bool ok = shoot(ray_angle(picks[k].th), std::move(solved[k][0]), &o.refine_targets[picks[k].q]);
        if (last_short) ++rf.short_rays;
        if (ok) {
          by_angle();
          added.push_back(ray_angle(picks[k].th));
          reg = polygon();
        } else if (!last_short) {
          ++rf.failed_rays;
        }
      }
      solved.clear();
      propagate(added);
      solve_pending_probes();
      reg = polygon();
      ++rf.rounds;
      if (reg.status() != RegionStatus::ok) break;
    }
    rf.extra_solves = static_cast<int>(r.solves.size() - solves_before);
    count_outside(reg, rf.outside_after, rf.max_outside_after);
    if (rf.outside_after > 0)
      r.warnings.push_back("refinement: " + std::to_string(rf.outside_after) + " of " + std::to_string(rf.targets) +
                           " reachable targets are still outside the boundary by more than " +
                           fmt(o.refine_tol) + " (largest " + fmt(rf.max_outside_after) + ")");
  }

  // 6. The polygon, in angle order.
  std::vector<std::array<double, 3>> apexes;
  std::vector<StanceTrajectory> motions;
  std::vector<double> errors;
  for (Vertex& v : found) {
    apexes.push_back(v.apex);
    motions.push_back(std::move(v.motion));
    errors.push_back(v.error);
  }
  set_polygon(r, apexes, std::move(motions), errors,
              "the region is not star-shaped from the centre, or a ray found a local optimum");
  r.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return r;
}

std::vector<StepLengthRange> step_length_ranges(const Params& p, const BoundaryOptions& o, const BoundaryResult& b,
                                                std::vector<Point2> targets) {
  std::vector<StepLengthRange> out;
  if (b.status != "ok" || b.vertices.empty()) return out;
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
  std::vector<Results> solved = run_batch(2 * n_targets, o.threads, [&](int k) {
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

nlohmann::json to_json(const BoundarySolve& s) {
  nlohmann::json j;
  j["role"] = s.role;
  j["index"] = s.index;
  j["angle_deg"] = finite_or_null(s.angle * 180 / M_PI);  // angles in files are degrees (docs/model.md §7)
  j["status"] = s.ok ? "ok" : "failed";
  j["ipopt_status"] = s.status;
  j["guess"] = s.guess;
  j["attempts"] = s.attempts;
  j["failed_attempts"] = s.failed_attempts;
  j["iterations"] = s.iterations;
  j["time_s"] = finite_or_null(s.time_s);
  j["apex"] = {{"x", finite_or_null(s.apex[0])}, {"xdot", finite_or_null(s.apex[1])}, {"y", finite_or_null(s.apex[2])}};
  j["apex_error"] = finite_or_null(s.apex_error);
  j["limit_violation"] = finite_or_null(s.limit_violation);
  j["constraint_violation"] = finite_or_null(s.constraint_violation);
  j["error_estimate"] = finite_or_null(s.error_estimate);
  j["intervals"] = s.intervals;
  j["mesh_refinements"] = s.refinements;
  j["refine_solves"] = s.refine_solves;
  return j;
}

nlohmann::json to_json(const BoundaryResult& r) {
  nlohmann::json j;
  j["trace"] = r.trace;
  j["status"] = r.status;
  nlohmann::json verts = nlohmann::json::array();
  for (const auto& [x, y] : r.vertices) verts.push_back({finite_or_null(x), finite_or_null(y)});
  nlohmann::json errs = nlohmann::json::array();
  for (double e : r.vertex_error) errs.push_back(finite_or_null(e));
  j["boundary"] = {{"vertices", verts}, {"error_estimate", errs}, {"area", finite_or_null(r.area)},
                   {"polygon_status", to_string(r.region.status())},
                   {"vertex_order", r.trace == "sweep" ? "xdot_mps, y_m: min-speed extreme, highest apexes by rising "
                                                         "speed, max-speed extreme, lowest by falling speed"
                                                       : "xdot_mps, y_m by ray angle"}};
  const BoundaryAccuracy& acc = r.accuracy;
  j["accuracy"] = {{"tol", acc.tol},
                   {"max_error_estimate", finite_or_null(acc.max_error_estimate)},
                   {"method", acc.method},
                   {"estimated", acc.estimated},
                   {"intervals_min", r.vertices.empty() ? 0 : acc.intervals_min},
                   {"intervals_max", acc.intervals_max},
                   {"refinements", acc.refinements}};
  j["center"] = {{"xdot", finite_or_null(r.center.first)}, {"y", finite_or_null(r.center.second)}};
  j["scale"] = {{"xdot", r.scale[0]}, {"y", r.scale[1]}};
  nlohmann::json solves = nlohmann::json::array();
  int failed = 0, retried = 0;
  for (const auto& s : r.solves) {
    solves.push_back(to_json(s));
    failed += s.ok ? 0 : 1;
    retried += s.attempts > 1 ? 1 : 0;
  }
  j["solves"] = solves;
  const bool any = std::any_of(r.solves.begin(), r.solves.end(), [](const BoundarySolve& s) { return s.ok; });
  j["verification"] = {{"max_apex_error", any ? finite_or_null(r.max_apex_error) : nlohmann::json(nullptr)},
                       {"max_limit_violation", any ? finite_or_null(r.max_limit_violation) : nlohmann::json(nullptr)},
                       {"accepted_solves", static_cast<int>(r.solves.size()) - failed},
                       {"failed_solves", failed},
                       {"retried_solves", retried},
                       {"failed_rays", r.failed_rays}};
  const BoundaryRefinement& f = r.refinement;
  j["refinement"] = {{"targets", f.targets},
                     {"outside_before", f.outside_before},
                     {"outside_after", f.outside_after},
                     {"max_outside_before", finite_or_null(f.max_outside_before)},
                     {"max_outside_after", finite_or_null(f.max_outside_after)},
                     {"rays", f.rays},
                     {"failed_rays", f.failed_rays},
                     {"short_rays", f.short_rays},
                     {"propagated", f.propagated},
                     {"extra_solves", f.extra_solves},
                     {"rounds", f.rounds},
                     {"budget_exhausted", f.budget_exhausted},
                     {"tol", f.tol}};
  nlohmann::json lines = nlohmann::json::array();
  for (const SweepLine& l : r.sweep_lines)
    lines.push_back({{"xdot", l.xdot}, {"y_min", l.ok_min ? finite_or_null(l.y_min) : nlohmann::json(nullptr)},
                     {"y_max", l.ok_max ? finite_or_null(l.y_max) : nlohmann::json(nullptr)},
                     {"probed", l.probed}, {"cuts_twice", l.gap}});
  if (r.trace == "sweep") j["sweep_lines"] = lines;
  nlohmann::json cut = nlohmann::json::array();
  for (double c : r.cut_twice_at) cut.push_back(c);
  j["sweep_check"] = {{"polygon_lines_cutting_twice_at_xdot", cut},
                      {"monotone_in_xdot", r.cut_twice_at.empty()},
                      {"probed_lines_cutting_twice",
                       std::count_if(r.sweep_lines.begin(), r.sweep_lines.end(), [](const SweepLine& l) { return l.gap; })}};
  j["warnings"] = r.warnings;
  j["star_shaped"] = std::none_of(r.warnings.begin(), r.warnings.end(), [](const std::string& w) {
    return w.rfind("not star-shaped", 0) == 0 || w.rfind("boundary polygon", 0) == 0 || w.rfind("the centre", 0) == 0;
  });
  j["time_s"] = finite_or_null(r.time_s);
  j["iterations"] = r.iterations;
  return j;
}

nlohmann::json to_json(const StepLengthRange& s) {
  return {{"xdot", finite_or_null(s.xdot)},     {"y", finite_or_null(s.y)},
          {"status", s.ok ? "ok" : "failed"},   {"x_min", finite_or_null(s.x_min)},
          {"x_max", finite_or_null(s.x_max)},   {"x_range", finite_or_null(s.x_max - s.x_min)},
          {"status_min", s.status_min},         {"status_max", s.status_max},
          {"apex_error", finite_or_null(s.apex_error)}};
}

}  // namespace seahop

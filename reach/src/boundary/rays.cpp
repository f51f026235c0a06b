// The ray tracer's stages 1-4 and 6 (ray_trace.h): the start, the base rays, their refinement and probes,
// and the polygon.
#include <algorithm>
#include <cmath>

#include "ray_trace.h"

namespace seahop::boundary_detail {

using ocp::StanceTrajectory;

namespace {

constexpr double kChordShare = 0.05;
// Parallel work units of the base trace: uniform rays in warm-started chains of kChain, sag rays kBatch at a
// time. Fixed numbers, so that the vertices do not depend on the thread count.
constexpr int kChain = 4;
constexpr int kBatch = 4;


}  // namespace

RayTrace::RayTrace(const Params& p, const BoundaryOptions& o, BoundaryResult& r)
    : p_(p), o_(o), r_(r), start_(p, o, r), vertex_accuracy_{&o.accuracy, ocp::ErrorMeasure::apex_distance, o.structure_vertices},
      adaptive_(o.accuracy.mode == ocp::MeshMode::adaptive) {}

// 1. The extremes give the extent, the centre and the scale of the plane the rays are shot in.
bool RayTrace::start() {
  if (!start_.ok) return false;
  for (const auto& e : start_.extremes)
    if (e.record.ok) good_.push_back(&e);
  if (good_.empty()) {
    r_.status = BoundaryStatus::infeasible;
    r_.warnings.push_back("no admissible motion found for any extreme (every guess failed): the reachable set is "
                          "empty or was not found");
    r_.region = Region::empty(RegionStatus::empty_input);
    return false;
  }
  double lo_x = INFINITY, hi_x = -INFINITY, lo_y = INFINITY, hi_y = -INFINITY;
  for (const Attempted* e : good_) {
    lo_x = std::min(lo_x, e->solution.apex[1]);
    hi_x = std::max(hi_x, e->solution.apex[1]);
    lo_y = std::min(lo_y, e->solution.apex[2]);
    hi_y = std::max(hi_y, e->solution.apex[2]);
    cx_ += e->solution.apex[1] / good_.size();
    cy_ += e->solution.apex[2] / good_.size();
  }
  r_.center = {cx_, cy_};
  r_.scale = {std::max(0.5 * (hi_x - lo_x), 1e-4), std::max(0.5 * (hi_y - lo_y), 1e-4)};
  if (good_.size() < 4) r_.warnings.push_back("only " + std::to_string(good_.size()) + " of 4 extremes solved");
  // The rays start towards the max-speed extreme, so that the first ray is warm-started from it.
  first_ = good_.front();
  th0_ = scaled_angle(r_.center, r_.scale, first_->solution.apex[1], first_->solution.apex[2]);
  points_ = std::max(3, o_.points);
  return true;
}

// 2. The rays are only meaningful from an interior point.
void RayTrace::check_centre() {
  std::vector<Guess> guesses{start_.passive};
  for (const Attempted* e : good_) guesses.push_back({"extreme " + std::to_string(e->record.index), e->solution.trajectory});
  Attempted a = solve_with_retries(*start_.ocp, point_goal(cx_, cy_), guesses, o_.max_attempts);
  a.record.role = "center";
  account(r_, a.record);
  if (a.record.ok) center_motion_ = a.solution.trajectory;
  if (!a.record.ok)
    r_.warnings.push_back("the centre (" + std::to_string(cx_) + ", " + std::to_string(cy_) +
                          ") is not reachable: the region is not star-shaped from it (or not convex)");
}

double RayTrace::ray_angle(double th) const { return th >= th0_ + 2.0 * M_PI ? th - 2.0 * M_PI : th; }

double RayTrace::normalised(double th) const {
  return th0_ + std::fmod(std::fmod(th - th0_, 2.0 * M_PI) + 2.0 * M_PI, 2.0 * M_PI);
}

// The solve of one ray, warm-started from `near` (neighbouring vertices' motions), then the other guesses.
// It depends only on its arguments and the fixed start of the trace (extremes, centre), so that a batch of
// rays can run in worker processes in any order (parallel.h). refine = false leaves the optimum on the
// starting mesh (refined later, in one batch).
Attempted RayTrace::solve_ray(double th, const std::vector<StanceTrajectory>& near, bool refine) const {
  std::vector<Guess> guesses;
  for (const StanceTrajectory& n : near)
    if (!n.empty()) guesses.push_back({"neighbour", n, true});
  const Attempted* nearest = nullptr;
  double best = INFINITY;
  for (const Attempted* e : good_) {
    const double d = std::abs(std::remainder(
        scaled_angle(r_.center, r_.scale, e->solution.apex[1], e->solution.apex[2]) - th, 2.0 * M_PI));
    if (d < best) best = d, nearest = e;
  }
  guesses.push_back({"extreme " + std::to_string(nearest->record.index), nearest->solution.trajectory});
  guesses.push_back(start_.passive);
  guesses.insert(guesses.end(), start_.family.begin(), start_.family.end());
  return solve_with_retries(*start_.ocp, ray_goal(r_.center, r_.scale, th), guesses, o_.max_attempts,
                            refine ? vertex_accuracy_ : Accuracy{});
}

Attempted RayTrace::solve_probe(const Probe& q) const {
  const double px = cx_ + 0.5 * (q.apex[1] - cx_), py = cy_ + 0.5 * (q.apex[2] - cy_);
  // First from the motion halfway between the centre's and the vertex's: the apex map is smooth, so it
  // lands near the probe point (from the vertex's own motion a probe took 25 iterations).
  std::vector<Guess> guesses;
  if (!center_motion_.empty()) guesses.push_back({"halfway motion", ocp::blend(center_motion_, q.motion, 0.5), true});
  guesses.push_back({"ray solution", q.motion, true});
  guesses.push_back(start_.passive);
  Attempted pr = solve_with_retries(*start_.ocp, point_goal(px, py), guesses, center_motion_.empty() ? 2 : 3);
  pr.record.role = "probe";
  pr.record.index = q.index;
  pr.record.angle = q.angle;
  return pr;
}

void RayTrace::account_probe(const Attempted& pr) {
  account(r_, pr.record);
  if (!pr.record.ok)
    r_.warnings.push_back("not star-shaped: ray " + std::to_string(pr.record.index) + " leaves the region between "
                          "the centre and its boundary point (probe at half radius: " + pr.record.status + ")");
}

// One ray (solved in a batch), accounted and inserted. With a target (refinement), a vertex that stops
// short of the target by more than refine_tol is a local optimum strictly dominated along its ray by a
// reachable apex: it is reported, not inserted.
bool RayTrace::shoot(double th, Attempted&& solved, const Point2* target) {
  last_short_ = false;
  const int i = ray_index_++;
  Attempted a = std::move(solved);
  a.record.role = target ? "refine" : "ray";
  a.record.index = i;
  a.record.angle = th;
  // A base ray solved on the starting mesh only is refined with the others after the base trace.
  const bool unrefined = adaptive_ && awaits_refinement(a.record);
  const int record_at = static_cast<int>(r_.solves.size());
  account(r_, a.record);
  if (!unrefined) note_unestimated(r_, a.record);
  if (!a.record.ok) {
    ++r_.failed_rays;
    r_.warnings.push_back(std::string(target ? "refinement ray " : "ray ") + std::to_string(i) + " failed after " +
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
      return std::hypot(target->first - cx_, target->second - cy_) - std::hypot(apex[1] - cx_, apex[2] - cy_);
    };
    for (int factor : {2, 4}) {
      if (adaptive_) break;
      if (shortfall(a.solution.apex) <= o_.refine_tol) break;
      ocp::StanceOcpOptions fo = o_.ocp;
      fo.intervals = o_.ocp.intervals * factor;
      const ocp::StanceOcp fine(p_, o_.xdot, o_.y, r_.alpha_td, fo);
      Attempted f = solve_with_retries(fine, ray_goal(r_.center, r_.scale, th),
                                       {{"coarser mesh solution", a.solution.trajectory, true},
                                        {"passive", fine.passive_guess()}},
                                       2, vertex_accuracy_);
      f.record.role = "refine";
      f.record.index = i;
      f.record.angle = th;
      f.record.guess = "intervals " + std::to_string(fo.intervals) + ": " + f.record.guess;
      account(r_, f.record);
      if (!f.record.ok) break;
      if (shortfall(f.solution.apex) < shortfall(a.solution.apex)) a = std::move(f);
    }
    const double short_by = shortfall(a.solution.apex);
    if (short_by > o_.refine_tol) {
      last_short_ = true;
      // Kept only where it extends the polygon (it is a verified reachable apex either way).
      const bool extends = !current_.contains(a.solution.apex[1], a.solution.apex[2]);
      r_.warnings.push_back("refinement ray " + std::to_string(i) + " stops " + fmt(short_by) +
                            " short of its reachable target (" + std::to_string(target->first) + ", " +
                            std::to_string(target->second) + ") on the finest mesh" +
                            (extends ? "; its vertex still extends the boundary" : "; left out"));
      if (!extends) return false;
    }
  }
  // The star-shapedness probe of the vertex is solved in a batch (probes()).
  if (o_.probe) pending_probes_.push_back({i, th, a.solution.apex, a.solution.trajectory});
  Vertex v{th, a.solution.apex, a.solution.trajectory, a.record.error_estimate, a.coarse_apex, i, -1, {}};
  if (unrefined && !target) {
    v.record = record_at;
    v.pending = std::move(a.solution);
  }
  found_.push_back(std::move(v));
  return true;
}

void RayTrace::by_angle() {
  std::stable_sort(found_.begin(), found_.end(), [](const Vertex& a, const Vertex& b) { return a.angle < b.angle; });
}

void RayTrace::ray_progress(long add) {
  rays_done_ += add;
  report(o_.progress, "boundary rays", rays_done_, points_);
}

// 3a. Half the rays uniformly in angle, in chains of kChain, each ray warm-started from the previous one of
// its chain (the first chain from the max-speed extreme, the others from their nearest extreme). The chains
// are independent, so they run in parallel; their length does not depend on the thread count. The four
// extremes are boundary points too (the region is pointed at its extreme heights, where uniform rays would
// cut the tip off).
void RayTrace::base_rays() {
  base_points_ = std::min(points_, std::max(8, points_ / 2));
  const int P0 = base_points_;
  const int chains = (P0 + kChain - 1) / kChain;
  auto chain = [&](int c) {
    Results out;
    StanceTrajectory prev = c == 0 ? first_->solution.trajectory : StanceTrajectory{};
    for (int i = c * kChain; i < std::min(P0, (c + 1) * kChain); ++i) {
      Attempted a = solve_ray(th0_ + 2.0 * M_PI * i / P0,
                              prev.empty() ? std::vector<StanceTrajectory>{} : std::vector<StanceTrajectory>{prev},
                              !adaptive_);
      if (a.record.ok) prev = a.solution.trajectory;
      out.push_back(std::move(a));
    }
    return out;
  };
  std::vector<Results> base = run_batch(chains, o_.workers, chain, [&](int, int) { ray_progress(0); });
  for (int c = 0, i = 0; c < chains; ++c)
    for (Attempted& a : base[c]) {
      shoot(th0_ + 2.0 * M_PI * i++ / P0, std::move(a));
      ray_progress(1);
    }
  base.clear();
  for (const Attempted* e : good_) {
    const double th = normalised(scaled_angle(r_.center, r_.scale, e->solution.apex[1], e->solution.apex[2]));
    found_.push_back({th, e->solution.apex, e->solution.trajectory, e->record.error_estimate, e->coarse_apex, -1, -1, {}});
  }
  by_angle();
}

// 3b. The other half of the rays where the polygon is least accurate: the gaps with the largest estimated
// sag, kBatch at a time (solved in parallel, each warm-started from the two vertices bracketing it).
void RayTrace::sag_rays() {
  std::vector<double> exhausted;  // mid-angles whose ray failed: not tried twice
  for (int extra = base_points_; extra < points_ && found_.size() >= 3;) {
    const size_t n = found_.size();
    struct Gap {
      double sag, mid;
      size_t at;
    };
    std::vector<Gap> gaps;
    for (size_t i = 0; i < n; ++i) {
      const Vertex &a = found_[(i + n - 1) % n], &b = found_[i], &c = found_[(i + 1) % n], &d = found_[(i + 2) % n];
      // The sag estimate misses bulges that the neighbours do not show; a small share of the chord length
      // keeps long gaps from being starved.
      const double chord = std::hypot(c.apex[1] - b.apex[1], c.apex[2] - b.apex[2]);
      const double sag = std::max(chord_sag({a.apex[1], a.apex[2]}, {b.apex[1], b.apex[2]}, {c.apex[1], c.apex[2]}, {d.apex[1], d.apex[2]}), kChordShare * chord);
      const double hi = i + 1 < n ? c.angle : c.angle + 2.0 * M_PI;
      const double mid = 0.5 * (b.angle + hi);
      bool tried = false;
      for (double e : exhausted) tried = tried || std::abs(e - mid) < 1e-12;
      if (!tried) gaps.push_back({sag, mid, i});
    }
    if (gaps.empty()) break;
    std::stable_sort(gaps.begin(), gaps.end(), [](const Gap& a, const Gap& b) { return a.sag > b.sag; });
    gaps.resize(std::min<size_t>({gaps.size(), static_cast<size_t>(kBatch), static_cast<size_t>(points_ - extra)}));
    std::vector<Results> solved = run_batch(static_cast<int>(gaps.size()), o_.workers, [&](int k) {
      const Gap& g = gaps[k];
      return Results{solve_ray(ray_angle(g.mid), {found_[g.at].motion, found_[(g.at + 1) % n].motion}, !adaptive_)};
    });
    for (size_t k = 0; k < gaps.size(); ++k) {
      if (!shoot(ray_angle(gaps[k].mid), std::move(solved[k][0]))) exhausted.push_back(gaps[k].mid);
      ray_progress(1);
      ++extra;
    }
    by_angle();
  }
}

// 4a. The base rays' vertices to tol, one batch: each refinement depends only on its own optimum, and as the
// last stage of the base trace it keeps every worker busy (the chains before it warm-start each other on
// the starting mesh, where a solve is several times cheaper).
void RayTrace::refine_vertices() {
  std::vector<size_t> todo;
  for (size_t k = 0; k < found_.size(); ++k)
    if (found_[k].record >= 0) todo.push_back(k);
  std::vector<Results> refined = run_batch(static_cast<int>(todo.size()), o_.workers, [&](int k) {
    const Vertex& v = found_[todo[k]];
    Attempted a{r_.solves[v.record], v.pending, v.coarse};
    refine_attempt(*start_.ocp, ray_goal(r_.center, r_.scale, v.angle), a, vertex_accuracy_);
    return Results{std::move(a)};
  }, [&](int done, int total) { report(o_.progress, "refining rays", done, total); });
  for (size_t k = 0; k < todo.size(); ++k) {
    Vertex& v = found_[todo[k]];
    Attempted& a = refined[k][0];
    r_.iterations += a.record.iterations - r_.solves[v.record].iterations;
    r_.solves[v.record] = a.record;
    note_unestimated(r_, a.record);
    v.apex = a.solution.apex;
    v.error = a.record.error_estimate;
    v.motion = std::move(a.solution.trajectory);
    v.record = -1;
    v.pending = {};
    for (Probe& q : pending_probes_)
      if (q.index == v.ray) q.apex = v.apex, q.motion = v.motion;
  }
  recount_verification(r_);
  by_angle();
}

// 4b. The probes of the base rays (and later of each refinement round): one batch.
void RayTrace::probes() {
  std::vector<Results> solved = run_batch(static_cast<int>(pending_probes_.size()), o_.workers,
                                          [&](int k) { return Results{solve_probe(pending_probes_[k])}; },
                                          [&](int done, int total) { report(o_.progress, "probes", done, total); });
  for (Results& pr : solved) account_probe(pr[0]);
  pending_probes_.clear();
}

Region RayTrace::polygon() const {
  std::vector<std::array<double, 3>> apexes;
  for (const Vertex& v : found_) apexes.push_back(v.apex);
  std::vector<Point2> ring;
  for (size_t i : distinct_vertices(apexes, r_.scale)) ring.emplace_back(apexes[i][1], apexes[i][2]);
  return ring.size() >= 3 ? Region::from_polygon(ring) : Region::empty(RegionStatus::empty_input);
}

// 6. The polygon, in angle order.
void RayTrace::finish() {
  std::vector<std::array<double, 3>> apexes;
  std::vector<StanceTrajectory> motions;
  std::vector<double> errors;
  for (Vertex& v : found_) {
    apexes.push_back(v.apex);
    motions.push_back(std::move(v.motion));
    errors.push_back(v.error);
  }
  set_polygon(r_, apexes, std::move(motions), errors,
              "the region is not star-shaped from the centre, or a ray found a local optimum");
}

}  // namespace seahop::boundary_detail

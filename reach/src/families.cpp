#include "seahop/reach/families.h"

#include <cmath>
#include <algorithm>
#include <atomic>
#include <thread>

#include <nlohmann/json.hpp>

#include "seahop/models/errors.h"
#include "seahop/models/io.h"
#include "seahop/reach/region_io.h"

namespace seahop {

double passive_stance_time(const Params& p, const ApexStart& start) {
  const StepResult r = apex_step(p, start.xdot, start.y, start.alpha_td, ActuatorProfile::none());
  return r.status == StepStatus::ok ? r.stance_time : NAN;
}

namespace {

// The nodes of one class; grid.progress hears "sampling" with `offset` + the nodes done of `total` (the
// nodes of every class sampled in one call), from the calling thread only.
std::vector<FamilyPoint> sample_nodes(const Params& p, const ApexStart& start, MotionClass motion,
                                      const FamilyGrid& grid, long offset, long total) {
  if (grid.n_t0 < 1 || grid.n_A < 1) throw InputError("grid: expected at least 1x1 nodes");
  double t0_max = grid.t0_max;
  if (t0_max < 0) t0_max = passive_stance_time(p, start);
  if (!std::isfinite(t0_max))
    throw InputError("--t0-range: the passive step fails at this apex start, so there is no default range");
  const int n = grid.n_t0 * grid.n_A;
  std::vector<FamilyPoint> pts(n);
  auto lin = [](double a, double b, int i, int m) { return m == 1 ? a : a + (b - a) * i / (m - 1); };
  // Nodes differ in cost (late starts end early, large steps take more steps): threads take chunks of
  // nodes from a shared counter instead of fixed halves, so none idles while another still works.
  std::atomic<int> next{0}, finished{0};
  constexpr int kChunk = 8;
  auto work = [&](bool reports) {
    for (int begin; (begin = next.fetch_add(kChunk)) < n;) {
      const int end = std::min(begin + kChunk, n);
      for (int k = begin; k < end; ++k) {
        FamilyPoint& q = pts[k];
        q.t0 = lin(grid.t0_min, t0_max, k / grid.n_A, grid.n_t0);
        q.A = lin(grid.A_min, grid.A_max, k % grid.n_A, grid.n_A);
        const StepResult r =
            apex_step(p, start.xdot, start.y, start.alpha_td, ActuatorProfile::step(motion, q.t0, q.A, p.v_max, p.a_max));
        q.status = r.status;
        q.x = r.x;
        q.xdot = r.xdot;
        q.y = r.y;
        q.min_spring_length = r.min_spring_length;
        q.bottomed_out = r.bottomed_out;
      }
      const int done = finished.fetch_add(end - begin) + (end - begin);
      if (reports) report(grid.progress, "sampling", offset + done, total);
    }
  };
  const int threads = std::max(1, std::min(grid.threads, n));
  std::vector<std::thread> pool;
  for (int i = 1; i < threads; ++i) pool.emplace_back(work, false);
  work(true);  // the calling thread works too, and is the one that reports
  for (auto& t : pool) t.join();
  report(grid.progress, "sampling", offset + n, total);
  return pts;
}

}  // namespace

std::vector<FamilyPoint> sample_family(const Params& p, const ApexStart& start, MotionClass motion,
                                       const FamilyGrid& grid) {
  const long n = long(grid.n_t0) * grid.n_A;
  return sample_nodes(p, start, motion, grid, 0, n);
}

std::vector<Point2> admitted_apexes(const std::vector<FamilyPoint>& pts, bool spring_limit) {
  std::vector<Point2> out;
  for (const auto& q : pts)
    if (q.status == StepStatus::ok && !(spring_limit && q.bottomed_out)) out.emplace_back(q.xdot, q.y);
  return out;
}

namespace {

// Convex and concave hull of one limit setting of a sampled family.
void build_hulls(FamilyRegions& f, int lim) {
  const auto apexes = admitted_apexes(f.points, lim == 1);
  if (apexes.empty() && !f.points.empty()) {  // sampled, but no step admitted: say so
    f.convex[lim] = f.concave[lim] = Region::empty(RegionStatus::all_failed);
    return;
  }
  f.convex[lim] = Region::convex_hull(apexes);
  f.concave[lim] = Region::concave_hull(apexes);
}

}  // namespace

std::vector<FamilyRegions> family_regions(const Params& p, const ApexStart& start,
                                          const std::vector<MotionClass>& motions, const FamilyGrid& grid) {
  std::vector<FamilyRegions> out;
  const long n = long(grid.n_t0) * grid.n_A, total = n * long(motions.size());
  for (MotionClass m : motions) out.push_back({m, sample_nodes(p, start, m, grid, n * long(out.size()), total), {}, {}});
  // The hulls (two per class) are independent: spread them over the threads too.
  const int tasks = 2 * static_cast<int>(out.size());
  std::atomic<int> next{0}, finished{0};
  auto work = [&](bool reports) {
    for (int k; (k = next.fetch_add(1)) < tasks;) {
      build_hulls(out[k / 2], k % 2);
      const int done = finished.fetch_add(1) + 1;
      if (reports) report(grid.progress, "hulls", done, tasks);
    }
  };
  std::vector<std::thread> pool;
  for (int i = 1; i < std::min(grid.threads, tasks); ++i) pool.emplace_back(work, false);
  work(true);
  for (auto& t : pool) t.join();
  report(grid.progress, "hulls", tasks, tasks);
  return out;
}

FamilyRegions family_regions(const Params& p, const ApexStart& start, MotionClass motion, const FamilyGrid& grid) {
  return std::move(family_regions(p, start, std::vector<MotionClass>{motion}, grid).front());
}

nlohmann::json to_json(const FamilyRegions& f, const Params& p, bool write_no_limit, bool write_limit) {
  nlohmann::json out = nlohmann::json::object();
  for (int lim = 0; lim < 2; ++lim) {
    if (!(lim == 0 ? write_no_limit : write_limit)) continue;
    nlohmann::json pts = nlohmann::json::array();
    for (const auto& q : f.points) {
      const bool ok = q.status == StepStatus::ok;
      const bool excluded = lim == 1 && ok && q.bottomed_out;
      pts.push_back({{"t0", q.t0},
                     {"A", q.A},
                     {"x", ok ? finite_or_null(q.x) : nlohmann::json()},
                     {"xdot", ok ? finite_or_null(q.xdot) : nlohmann::json()},
                     {"y", ok ? finite_or_null(q.y) : nlohmann::json()},
                     {"min_spring_length", q.status == StepStatus::no_touchdown ? nlohmann::json()
                                                                                  : finite_or_null(q.min_spring_length)},
                     {"status", excluded ? std::string("bottomed_out") : to_string(q.status)}});
    }
    out[lim == 0 ? "no_limit" : "limit"] = {
        {"points", pts}, {"convex_hull", to_json(f.convex[lim])}, {"concave_hull", to_json(f.concave[lim])},
        {"spring_limit_Lk_min", lim == 1 ? nlohmann::json(p.Lk_min) : nlohmann::json()}};
  }
  return out;
}

double min_precompression_passive(const Params& base, double xdot, double y, double tol, double p_hi) {
  // g(p) = min L_k - Lk_min of the passive neutral jump; more precompression, less spring travel.
  auto margin = [&](double pc) -> double {
    Params p = base;
    set_param(p, "precompression", pc);
    const NeutralResult n = neutral_touchdown_angle(p, xdot, y);
    if (!n.ok) return NAN;
    const StepResult r = apex_step(p, xdot, y, n.alpha_td, ActuatorProfile::none());
    if (r.status != StepStatus::ok) return NAN;
    return r.min_spring_length - p.Lk_min;
  };
  double lo = 0, hi = p_hi;
  const double g_lo = margin(lo), g_hi = margin(hi);
  if (!(g_hi >= 0)) return NAN;
  if (g_lo >= 0) return 0.0;
  for (int it = 0; it < 200 && hi - lo > tol; ++it) {  // bounded even for tol <= 0 or below one ulp
    const double mid = 0.5 * (lo + hi);
    const double g = margin(mid);
    if (!std::isfinite(g)) return NAN;
    (g >= 0 ? hi : lo) = mid;
  }
  return hi;
}

}  // namespace seahop

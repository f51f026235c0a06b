#include "seahop/reach/families.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "seahop/base/errors.h"
#include "seahop/base/io.h"
#include "seahop/parallel/batch.h"
#include "seahop/region/region_io.h"

namespace seahop {

double passive_stance_time(const Params& p, const ApexStart& start) {
  const StepResult r = apex_step(p, start.xdot, start.y, start.alpha_td, ActuatorProfile::none());
  return r.status == StepStatus::ok ? r.stance_time : NAN;
}

namespace {

// The grid nodes of one family: sized and ranged up front, each node then simulated on its own.
struct FamilySampler {
  FamilySampler(const Params& p, const ApexStart& start, MotionClass motion, const FamilyGrid& grid)
      : p(p), start(start), motion(motion), grid(grid), t0_max(grid.t0_max) {
    if (grid.n_t0 < 1 || grid.n_A < 1) throw InputError("grid: expected at least 1x1 nodes");
    if (t0_max < 0) t0_max = passive_stance_time(p, start);
    if (!std::isfinite(t0_max))
      throw InputError("--t0-range: the passive step fails at this apex start, so there is no default range");
    pts.resize(grid.n_t0 * grid.n_A);
  }
  int size() const { return static_cast<int>(pts.size()); }
  void node(int k) {
    auto lin = [](double a, double b, int i, int m) { return m == 1 ? a : a + (b - a) * i / (m - 1); };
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
  const Params& p;
  const ApexStart& start;
  MotionClass motion;
  const FamilyGrid& grid;
  double t0_max;
  std::vector<FamilyPoint> pts;
};

// Nodes differ in cost (late starts end early, large steps take more steps): threads take chunks of nodes
// from a shared counter (parallel::run_on_threads) instead of fixed halves, so none idles while another
// still works. A chunk, not a node, is a task: the counter is not touched once per node.
constexpr int kChunk = 8;
}  // namespace

std::vector<FamilyPoint> sample_family(const Params& p, const ApexStart& start, MotionClass motion,
                                       const FamilyGrid& grid) {
  FamilySampler s(p, start, motion, grid);
  const int n = s.size(), chunks = (n + kChunk - 1) / kChunk;
  std::atomic<int> finished{0};
  parallel::run_on_threads(
      chunks, grid.workers,
      [&](int c) {
        const int begin = c * kChunk, end = std::min(begin + kChunk, n);
        for (int k = begin; k < end; ++k) s.node(k);
        finished += end - begin;
      },
      [&](int, int) { report(grid.progress, "sampling", finished, n); });
  report(grid.progress, "sampling", n, n);
  return std::move(s.pts);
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
  if (apexes.empty() && !f.points.empty()) {  // sampled, but no step admitted: say why
    // Steps that completed, all excluded by the spring-travel limit, are what the design does, not a
    // numerical failure (the paper's Fig. 5: no precompression, every jump bottoms out).
    const bool completed = std::any_of(f.points.begin(), f.points.end(),
                                       [](const FamilyPoint& q) { return q.status == StepStatus::ok; });
    f.convex[lim] = f.concave[lim] =
        Region::empty(completed ? RegionStatus::empty_spring_travel_exceeded : RegionStatus::all_failed);
    return;
  }
  f.convex[lim] = Region::convex_hull(apexes);
  f.concave[lim] = Region::concave_hull(apexes);
}

}  // namespace

// One pool of work for all classes. With the sampling so cheap, the concave hulls are a third of the work: built
// only after all sampling, their few large pieces left threads idle. Here the thread that finishes a class's
// last chunk builds that class's hulls at once, while the others go on sampling; the chunks of the last two
// classes are interleaved so that both finish near the end and their hulls are built side by side.
// grid.progress hears "sampling" (nodes done of all classes' nodes) while the pool runs, then "hulls".
std::vector<FamilyRegions> family_regions(const Params& p, const ApexStart& start,
                                          const std::vector<MotionClass>& motions, const FamilyGrid& grid) {
  std::vector<FamilySampler> samplers;
  samplers.reserve(motions.size());
  for (MotionClass m : motions) samplers.emplace_back(p, start, m, grid);
  const int classes = static_cast<int>(motions.size());
  // The order of the chunks: (class, first node), classes one after the other, the last two interleaved.
  std::vector<std::pair<int, int>> chunks;
  const int interleave_from = std::max(0, classes - 2);
  for (int c = 0; c < interleave_from; ++c)
    for (int b = 0; b < samplers[c].size(); b += kChunk) chunks.push_back({c, b});
  int interleaved_size = 0;
  for (int c = interleave_from; c < classes; ++c) interleaved_size = std::max(interleaved_size, samplers[c].size());
  for (int b = 0; b < interleaved_size; b += kChunk)
    for (int c = interleave_from; c < classes; ++c)
      if (b < samplers[c].size()) chunks.push_back({c, b});
  std::vector<FamilyRegions> out(motions.size());
  std::vector<std::atomic<int>> chunks_left(motions.size());
  long total = 0;
  for (int c = 0; c < classes; ++c) {
    chunks_left[c] = (samplers[c].size() + kChunk - 1) / kChunk;
    total += samplers[c].size();
  }
  std::atomic<long> finished{0};
  parallel::run_on_threads(
      static_cast<int>(chunks.size()), grid.workers,
      [&](int i) {
        const auto [c, begin] = chunks[i];
        FamilySampler& s = samplers[c];
        const int end = std::min(begin + kChunk, s.size());
        for (int k = begin; k < end; ++k) s.node(k);
        finished += end - begin;
        if (chunks_left[c].fetch_sub(1) == 1) {  // this class is sampled: its hulls now
          out[c] = {motions[c], std::move(s.pts), {}, {}};
          build_hulls(out[c], 0);
          build_hulls(out[c], 1);
        }
      },
      [&](int, int) { report(grid.progress, "sampling", finished, total); });
  report(grid.progress, "sampling", total, total);
  report(grid.progress, "hulls", 2L * classes, 2L * classes);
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

// region.csv: one row per sampled node and one per hull vertex, so a spreadsheet or plotting script needs no
// JSON reader. kind = point | convex_hull | concave_hull; piece and ring index the polygon (ring 0: outer).
std::string family_regions_csv(const std::vector<FamilyRegions>& fams, bool no_limit, bool limit) {
  std::string s = "family,limit,kind,piece,ring,index,t0_s,A_m,xdot_mps,y_m,status\n";
  char b[256];
  auto g = [](double v) { return std::isfinite(v) ? std::to_string(v) : std::string(""); };
  for (const FamilyRegions& f : fams)
    for (int lim = 0; lim < 2; ++lim) {
      if (!(lim == 0 ? no_limit : limit)) continue;
      const std::string head = to_string(f.motion) + "," + (lim ? "limit" : "no_limit") + ",";
      for (size_t i = 0; i < f.points.size(); ++i) {
        const auto& q = f.points[i];
        const bool ok = q.status == StepStatus::ok;
        const std::string status = lim == 1 && ok && q.bottomed_out ? "bottomed_out" : to_string(q.status);
        std::snprintf(b, sizeof b, "point,,,%zu,%.9g,%.9g,", i, q.t0, q.A);
        s += head + b + (ok ? g(q.xdot) : "") + "," + (ok ? g(q.y) : "") + "," + status + "\n";
      }
      for (int h = 0; h < 2; ++h) {
        const Region& r = h ? f.concave[lim] : f.convex[lim];
        for (size_t pc = 0; pc < r.pieces().size(); ++pc) {
          std::vector<const Ring*> rings{&r.pieces()[pc].outer};
          for (const auto& hole : r.pieces()[pc].holes) rings.push_back(&hole);
          for (size_t ri = 0; ri < rings.size(); ++ri)
            for (size_t v = 0; v < rings[ri]->size(); ++v) {
              std::snprintf(b, sizeof b, "%s,%zu,%zu,%zu,,,%.9g,%.9g,%s\n", h ? "concave_hull" : "convex_hull", pc, ri, v,
                            (*rings[ri])[v].first, (*rings[ri])[v].second, to_string(r.status()));
              s += head + b;
            }
        }
      }
    }
  return s;
}


}  // namespace seahop

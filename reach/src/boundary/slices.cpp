// The slice tracer of the true reachable-apex boundary, an epsilon-constraint method (see boundary.h; the
// command line and the JSON call it `sweep`).
#include <algorithm>
#include <chrono>
#include <cmath>

#include "parallel.h"
#include "solve.h"
#include "seahop/reach/boundary.h"

namespace seahop {

using namespace boundary_detail;
using ocp::ApexGoal;
using ocp::StanceOcp;
using ocp::StanceTrajectory;

namespace {

// Lowest (sign +1) or highest (sign -1) apex at speed xdot.
ApexGoal height_at_speed(double xdot, double sign) {
  ApexGoal g;
  g.rows.push_back({{0, 1, 0}, xdot, xdot});
  g.minimise = {0, 0, sign};
  return g;
}

}  // namespace

BoundaryResult slice_boundary(const Params& p, const BoundaryOptions& o, int lines) {
  const auto t_start = std::chrono::steady_clock::now();
  BoundaryResult r;
  r.trace = "sweep";
  auto stamp = [&] { r.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count(); };
  // 1. The speed range: the min- and max-speed extremes (all four are solved, so that a speed extreme
  // stuck in a local optimum is caught by the height extremes' apexes).
  const TraceStart start(p, o, r);
  if (!start.ok) {
    stamp();
    return r;
  }
  const StanceOcp& ocp = *start.ocp;
  const Guess& passive = start.passive;
  const std::vector<Guess>& family = start.family;
  const std::vector<Attempted>& extremes = start.extremes;
  const Attempted* ends[2] = {&extremes[2], &extremes[0]};  // min xdot, max xdot
  if (!ends[0]->record.ok || !ends[1]->record.ok) {
    r.status = BoundaryStatus::infeasible;
    r.warnings.push_back(std::string("the ") + (ends[0]->record.ok ? "max" : "min") +
                         "-speed extreme was not found (every guess failed): no speed range to sweep");
    r.region = Region::empty(RegionStatus::empty_input);
    stamp();
    return r;
  }
  const double xlo = ends[0]->solution.apex[1], xhi = ends[1]->solution.apex[1];
  if (!(xhi - xlo > 1e-9)) {
    r.status = BoundaryStatus::infeasible;
    r.warnings.push_back("the speed extremes coincide (" + fmt(xlo) + " m/s): no speed range to sweep");
    r.region = Region::empty(RegionStatus::collinear);
    stamp();
    return r;
  }
  const double ymid = 0.5 * (ends[0]->solution.apex[2] + ends[1]->solution.apex[2]);
  r.center = {0.5 * (xlo + xhi), ymid};
  r.scale = {std::max(0.5 * (xhi - xlo), 1e-4), std::max(std::abs(ymid), 1e-4)};

  // 2. Per speed, the highest apex (rising speeds) and the lowest (same order), each chain warm-started
  // along itself from the min-speed extreme.
  const int M = std::max(1, lines);
  r.slices.resize(M);
  // The two chains are independent (one parallel batch of two).
  auto speed = [&](int j) { return xlo + (xhi - xlo) * 0.5 * (1 - std::cos(M_PI * (j + 1) / (M + 1))); };
  // With the adaptive mesh the chains stay on the starting mesh (each line warm-started from the previous
  // one with its multipliers, a few iterations) and every line is refined afterwards, independently, in
  // one batch of 2M tasks: two serial chains of refinements would leave all but two workers idle.
  const bool adaptive = o.accuracy.mode == ocp::MeshMode::adaptive;
  const Accuracy line_accuracy{&o.accuracy, ocp::ErrorMeasure::objective};
  auto chain = [&](int side) {
    const double sign = side == 0 ? -1.0 : 1.0;
    Results out;
    StanceTrajectory prev = ends[0]->solution.trajectory;
    for (int j = 0; j < M; ++j) {
      const double c = speed(j);
      std::vector<Guess> guesses{{"neighbour", prev, true}};
      guesses.push_back({"extreme " + std::to_string(c < r.center.first ? 2 : 0),
                         (c < r.center.first ? ends[0] : ends[1])->solution.trajectory});
      guesses.push_back(passive);
      guesses.insert(guesses.end(), family.begin(), family.end());
      Attempted a = solve_with_retries(ocp, height_at_speed(c, sign), guesses, o.max_attempts,
                                       adaptive ? Accuracy{} : line_accuracy);
      a.record.role = side == 0 ? "sweep_max" : "sweep_min";
      a.record.index = j;
      if (a.record.ok) prev = a.solution.trajectory;
      out.push_back(std::move(a));
    }
    return out;
  };
  std::vector<Results> chains = run_batch(2, o.workers, chain, [&](int done, int) {
    report(o.progress, "sweep lines", done * M, 2 * M);
  });
  if (adaptive) {
    std::vector<Results> refined = run_batch(2 * M, o.workers, [&](int k) {
      Attempted a = chains[k / M][k % M];
      refine_attempt(ocp, height_at_speed(speed(k % M), k < M ? -1.0 : 1.0), a, line_accuracy);
      return Results{std::move(a)};
    }, [&](int done, int total) { report(o.progress, "refining sweep lines", done, total); });
    for (int k = 0; k < 2 * M; ++k) chains[k / M][k % M] = std::move(refined[k][0]);
  }
  std::vector<Attempted>& top = chains[0];
  std::vector<Attempted>& bottom = chains[1];
  for (int side = 0; side < 2; ++side)
    for (int j = 0; j < M; ++j) {
      SpeedSlice& line = r.slices[j];
      line.xdot = speed(j);
      const Attempted& a = (side == 0 ? top : bottom)[j];
      account(r, a.record);
      note_unestimated(r, a.record);
      if (a.record.ok) {
        (side == 0 ? line.y_max : line.y_min) = a.solution.apex[2];
        (side == 0 ? line.ok_max : line.ok_min) = true;
      } else {
        ++r.failed_rays;
        r.warnings.push_back(std::string("sweep line ") + std::to_string(j) + " (xdot = " + fmt(line.xdot) +
                             " m/s): the " + (side == 0 ? "highest" : "lowest") + " apex failed after " +
                             std::to_string(a.record.attempts) + " attempts; its vertex is left out");
      }
    }

  // 3. Does a line cut the region twice? Its middle height must be reachable.
  if (o.probe) {
    std::vector<int> probed;
    for (int j = 0; j < M; ++j) {
      const SpeedSlice& line = r.slices[j];
      if (line.ok_min && line.ok_max && line.y_max - line.y_min >= 1e-9) probed.push_back(j);
    }
    std::vector<Results> probes = run_batch(static_cast<int>(probed.size()), o.workers, [&](int k) {
      const int j = probed[k];
      const SpeedSlice& line = r.slices[j];
      // First from the motion halfway between the line's lowest and highest: it lands near the middle.
      const StanceTrajectory& hi = top[j].solution.trajectory;
      const StanceTrajectory& lo = bottom[j].solution.trajectory;
      Attempted pr = solve_with_retries(ocp, point_goal(line.xdot, 0.5 * (line.y_min + line.y_max)),
                                        {{"halfway motion", ocp::blend(hi, lo, 0.5), true},
                                         {"highest at this speed", hi, true},
                                         {"lowest at this speed", lo, true},
                                         passive},
                                        4);
      pr.record.role = "sweep_probe";
      pr.record.index = j;
      return Results{std::move(pr)};
    }, [&](int done, int total) { report(o.progress, "sweep probes", done, total); });
    for (size_t k = 0; k < probed.size(); ++k) {
      const Attempted& pr = probes[k][0];
      SpeedSlice& line = r.slices[probed[k]];
      account(r, pr.record);
      line.probed = true;
      line.gap = !pr.record.ok;
      if (line.gap)
        r.warnings.push_back("sweep line " + std::to_string(probed[k]) + " (xdot = " + fmt(line.xdot) +
                             " m/s) cuts the region twice: the apex height " +
                             fmt(0.5 * (line.y_min + line.y_max)) + " m between its lowest " + fmt(line.y_min) +
                             " and highest " + fmt(line.y_max) + " is unreachable (" + pr.record.status + ")");
    }
  }

  // 4. The polygon: min-speed extreme, tops by rising speed, max-speed extreme, bottoms by falling speed.
  // The height extremes join their chains at their own speeds (the region is pointed there, between lines).
  struct Node {
    std::array<double, 3> apex;
    const StanceTrajectory* motion;
    double error;
  };
  auto node = [](const Attempted& a) { return Node{a.solution.apex, &a.solution.trajectory, a.record.error_estimate}; };
  std::vector<Node> tops, bottoms;
  for (int j = 0; j < M; ++j) {
    if (top[j].record.ok) tops.push_back(node(top[j]));
    if (bottom[j].record.ok) bottoms.push_back(node(bottom[j]));
  }
  if (extremes[1].record.ok) tops.push_back(node(extremes[1]));
  if (extremes[3].record.ok) bottoms.push_back(node(extremes[3]));
  auto by_speed = [](const Node& a, const Node& b) { return a.apex[1] < b.apex[1]; };
  std::stable_sort(tops.begin(), tops.end(), by_speed);
  std::stable_sort(bottoms.begin(), bottoms.end(), by_speed);
  std::vector<std::array<double, 3>> apexes;
  std::vector<StanceTrajectory> motions;
  std::vector<double> errors;
  auto add = [&](const Node& v) {
    apexes.push_back(v.apex);
    motions.push_back(*v.motion);
    errors.push_back(v.error);
  };
  add(node(*ends[0]));
  for (const Node& v : tops) add(v);
  add(node(*ends[1]));
  for (auto it = bottoms.rbegin(); it != bottoms.rend(); ++it) add(*it);
  set_polygon(r, apexes, std::move(motions), errors,
              "a sweep line found a local optimum, or the region is not monotone in speed");
  stamp();
  return r;
}

std::string resolve_trace(const std::string& trace, ocp::ActuatorLimits limits) {
  if (trace != "auto") return trace;
  return limits == ocp::ActuatorLimits::unit ? "both" : "rays";
}

TracedBoundary run_tracers(const Params& p, BoundaryOptions o, const std::string& trace, bool feed_slices) {
  const int lines = std::max(2, o.points / 2);  // two vertices per line: about o.points in all
  TracedBoundary t;
  if (trace == "both") {
    t.slices = slice_boundary(p, o, lines);
    if (feed_slices) {
      o.refine_motions.resize(o.refine_targets.size());  // none for the targets already there
      o.refine_targets.insert(o.refine_targets.end(), t.slices.vertices.begin(), t.slices.vertices.end());
      o.refine_motions.insert(o.refine_motions.end(), t.slices.ray_motions.begin(), t.slices.ray_motions.end());
    }
  }
  t.boundary = trace == "sweep" ? slice_boundary(p, o, lines) : trace_boundary(p, o);
  return t;
}

}  // namespace seahop

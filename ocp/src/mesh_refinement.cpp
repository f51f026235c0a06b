// Mesh refinement to a stated accuracy (mesh_refinement.h).
#include "seahop/ocp/mesh_refinement.h"

#include <algorithm>
#include <cmath>

#include "seahop/models/errors.h"

namespace seahop::ocp {

namespace {
constexpr double kSwitchShare = 0.05;  // of the limited quantity's range, within one interval
// Estimate = kSafety x the change between the two meshes (see the header): the finer mesh's error is at most
// the change when the error halves per bisection; 2 also covers errors of either sign (path constraints are
// sampled at knots and midpoints, so a finer mesh can be more constrained, not only less) and, for the
// uniform mode's coarser mesh, the change plus the finer mesh's error.
constexpr double kSafety = 2.0;
}  // namespace

std::string to_string(MeshMode m) { return m == MeshMode::adaptive ? "adaptive" : "uniform"; }

MeshMode parse_mesh_mode(const std::string& name, const std::string& option) {
  if (name == "adaptive") return MeshMode::adaptive;
  if (name == "uniform") return MeshMode::uniform;
  throw InputError(option + ": expected adaptive or uniform, got '" + name + "'");
}

double apex_change(const ApexGoal& goal, ErrorMeasure measure, const std::array<double, 3>& a,
                   const std::array<double, 3>& b) {
  if (measure == ErrorMeasure::apex_distance) return std::hypot(a[1] - b[1], a[2] - b[2]);
  const auto& m = goal.minimise;
  const double norm = std::sqrt(m[0] * m[0] + m[1] * m[1] + m[2] * m[2]);
  if (norm == 0) return std::hypot(a[1] - b[1], a[2] - b[2]);
  return std::abs(m[0] * (a[0] - b[0]) + m[1] * (a[1] - b[1]) + m[2] * (a[2] - b[2])) / norm;
}

std::vector<double> bisect_all(const std::vector<double>& tau) {
  return split_intervals(tau, std::vector<bool>(tau.size() - 1, true), 2);
}

std::vector<double> split_intervals(const std::vector<double>& tau, const std::vector<bool>& flag, int parts) {
  std::vector<double> out{tau.front()};
  for (size_t k = 0; k + 1 < tau.size(); ++k) {
    const int n = flag[k] ? parts : 1;
    for (int j = 1; j < n; ++j) out.push_back(tau[k] + (tau[k + 1] - tau[k]) * j / n);
    out.push_back(tau[k + 1]);
  }
  return out;
}

std::vector<bool> transition_intervals(const StanceTrajectory& t, const Params& p) {
  const int N = t.intervals();
  std::vector<bool> flag(N, false);
  // A switch inside an interval shows as the limited quantity sweeping a good part of its range there (the
  // first-order hold smears a jump into a ramp). A smooth arc (riding a state constraint, say) changes by a
  // small share per interval and is integrated well without splitting: splitting it would only grow the mesh.
  for (int k = 0; k < N; ++k) {
    double a, b, lo, hi;
    switch (t.limits) {
      case ActuatorLimits::accel: a = t.u[k][0], b = t.u[k][1], lo = -p.a_max, hi = p.a_max; break;
      case ActuatorLimits::ramp: a = t.z[k][5], b = t.z[k + 1][5], lo = -p.v_max, hi = p.v_max; break;
      default: a = t.u[k][0], b = t.u[k][1], lo = p.La_min, hi = p.La_max; break;
    }
    flag[k] = std::abs(b - a) > kSwitchShare * (hi - lo);
  }
  return flag;
}

RefinedSolution refine_to_tolerance(const StanceOcp& ocp, const ApexGoal& goal, const StanceSolution& coarse,
                                    const AccuracyOptions& acc, ErrorMeasure measure) {
  RefinedSolution r;
  r.solution = coarse;
  r.mesh = ocp.mesh();
  auto finer = [&](const std::vector<double>& tau, const StanceTrajectory& from) {
    StanceSolution s = ocp.on_mesh(tau).solve(goal, from, true);
    ++r.solves;
    r.iterations += s.summary.iterations;
    r.time_s += s.summary.time_s;
    return s;
  };
  auto failed = [](const StanceSolution& s) {
    return "finer mesh: " + (s.summary.success() ? "re-simulation error " + std::to_string(s.verification.apex_error)
                                                 : s.summary.ipopt_status);
  };
  if (acc.mode == MeshMode::uniform) {
    if (!acc.estimate) return r;
    const StanceSolution f = finer(bisect_all(r.mesh), coarse.trajectory);
    if (!f.ok()) {
      r.message = failed(f);
      return r;
    }
    r.error_estimate = kSafety * apex_change(goal, measure, coarse.apex, f.apex);
    r.converged = r.error_estimate <= acc.tol;  // (the tracer warns once for the whole polygon)
    return r;
  }
  StanceSolution cur = coarse;
  std::vector<double> mesh = r.mesh;
  double previous = INFINITY;
  for (int round = 0;; ++round) {
    const std::vector<double> fine_mesh = bisect_all(mesh);
    StanceSolution f = finer(fine_mesh, cur.trajectory);
    if (!f.ok()) {  // keep the last good solution, without an estimate
      r.solution = std::move(cur);
      r.mesh = mesh;
      r.message = failed(f);
      return r;
    }
    r.error_estimate = kSafety * apex_change(goal, measure, cur.apex, f.apex);
    r.solution = f;
    r.mesh = fine_mesh;
    r.converged = r.error_estimate <= acc.tol;
    if (r.converged) return r;
    if (round >= acc.max_refinements || static_cast<int>(fine_mesh.size()) - 1 > acc.max_intervals / 2) {
      r.message = "refinement stopped (" + std::to_string(round) + " rounds, " +
                  std::to_string(fine_mesh.size() - 1) + " intervals) above tol";
      return r;
    }
    // Split the intervals of `mesh` in which the finer solution switches (either half a transition) ...
    const std::vector<bool> fine_flag = transition_intervals(f.trajectory, ocp.params());
    std::vector<bool> flag(mesh.size() - 1);
    bool any = false;
    for (size_t k = 0; k < flag.size(); ++k) any |= (flag[k] = fine_flag[2 * k] || fine_flag[2 * k + 1]);
    ++r.refinements;
    // ... unless no switch is left, or splitting them did not halve the estimate last round (the error is
    // elsewhere): then the finer mesh, every interval halved, is the next one.
    const bool stalled = round > 0 && r.error_estimate > 0.5 * previous;
    previous = r.error_estimate;
    if (!any || stalled) {
      mesh = fine_mesh;
      cur = std::move(f);
      continue;
    }
    mesh = split_intervals(mesh, flag, acc.split);
    StanceSolution c = finer(mesh, f.trajectory);
    if (!c.ok()) {
      r.message = "refined mesh: " + failed(c);
      return r;  // f stays reported, with the estimate of its own pair
    }
    cur = std::move(c);
  }
}

}  // namespace seahop::ocp

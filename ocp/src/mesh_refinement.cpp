// Mesh refinement to a stated accuracy (mesh_refinement.h).
#include "seahop/ocp/mesh_refinement.h"

#include <algorithm>
#include <cmath>

#include "seahop/base/errors.h"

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

std::vector<bool> switch_intervals(const StanceTrajectory& t, const Params& p) {
  std::vector<bool> flag = transition_intervals(t, p);
  if (t.limits == ActuatorLimits::ramp) return flag;  // its limited quantity, L_a', is a state: no jumps
  const double range = t.limits == ActuatorLimits::accel ? 2 * p.a_max : p.La_max - p.La_min;
  // A control that jumps at a knot switches there on this mesh, but the true switch lies anywhere within
  // the two intervals around it, and their bisection may keep it on the same knot: neither mesh resolves
  // it, and their optimum agree while both are off (the initial set's max-speed extreme: 4.5e-6 with an
  // estimate of 1.4e-6). So both intervals count as holding the switch.
  for (int k = 1; k < t.intervals(); ++k)
    if (std::abs(t.u[k][0] - t.u[k - 1][1]) > kSwitchShare * range) flag[k - 1] = flag[k] = true;
  return flag;
}

int first_split_for(const AccuracyOptions& acc, ActuatorLimits limits) {
  if (acc.first_split > 0) return acc.first_split;
  // The accelerated limits' switches are jumps of the control L_a'', which the switch intervals hold with
  // both neighbours of a knot where it jumps; split 8x at once, one pair of solves is then below tol for
  // most vertices (4x left most of them at 1-2e-5, a second round), and the estimates are more honest
  // (4x: the initial set's max-speed optimum 8e-7 off with an estimate of 3.8e-7, against the 1024/2048-
  // interval references of the test). Ramp limits switch in L_a', a state: 8x there fails the test of the new
  // set's max-height error (MeshRefinement.EstimateBoundsTheErrorNewRamp: estimate 7.5e-7 against 1.5e-6,
  // with a doubtful 1024-interval reference), so they keep 4x, as do the unit limits.
  return limits == ActuatorLimits::accel ? 8 : 4;
}

double bisection_mu_init_for(const AccuracyOptions& acc, ActuatorLimits limits) {
  if (acc.bisection_mu_init > 0) return acc.bisection_mu_init;
  // The bisection starts from the optimum of the mesh it halves: the same first-order-hold controls, the
  // states interpolated at the new knots. Its own optimum is near (the estimate is about that change), so
  // Ipopt can start near the end of the barrier path: 1e-8 takes 6 % fewer iterations on the default
  // boundary (on its largest meshes) and moves no vertex by more than 2e-10. With unit limits (jumps of
  // L_a, several branches of local optima) the smaller barrier left the initial set's min-speed optimum
  // 3.5e-8 beyond its estimate (MeshRefinement.EstimateBoundsTheErrorInitialUnit): they keep resolve_mu_init.
  return limits == ActuatorLimits::unit ? acc.resolve_mu_init : 1e-8;
}

RefinedSolution refine_to_tolerance(const StanceOcp& ocp, const ApexGoal& goal, const StanceSolution& coarse,
                                    const AccuracyOptions& acc, ErrorMeasure measure) {
  RefinedSolution r;
  r.solution = coarse;
  r.mesh = ocp.mesh();
  // A re-solve on a nested mesh starts from the previous optimum resampled onto it, which is optimal but
  // for the split switch intervals: a small initial barrier (with bound multipliers on its central path)
  // keeps Ipopt from first walking away from it (with the warm default 1e-4 the re-solves took 15-40
  // iterations, about half of that now). 1e-8 was faster still, but the initial set's unit-limits
  // min-speed optimum then stopped 1.3e-7 off (test MeshRefinement.EstimateBoundsTheErrorInitialUnit).
  // Should a re-solve fail (the switching structure moved), the ordinary warm start is tried as well.
  SolverOptions near = ocp.options().solver;
  near.mu_init = acc.resolve_mu_init;
  near.bound_mult_init_mu_based = true;
  // (The uniform mode's one estimate solve keeps the ordinary warm start, as its estimates were measured.)
  const bool small_barrier = acc.mode == MeshMode::adaptive;
  SolverOptions bisection = near;
  bisection.mu_init = bisection_mu_init_for(acc, ocp.options().limits);
  auto finer = [&](const std::vector<double>& tau, const StanceTrajectory& from, bool bisect = false) {
    const StanceOcp fine = ocp.on_mesh(tau);
    auto counted = [&](StanceSolution s) {
      ++r.solves;
      r.iterations += s.summary.iterations;
      r.time_s += s.summary.time_s;
      return s;
    };
    StanceSolution s = counted(fine.solve(goal, from, true, small_barrier ? (bisect ? &bisection : &near) : nullptr));
    if (!s.ok() && small_barrier) s = counted(fine.solve(goal, from, true));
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
  // The starting mesh is far from tol wherever the coarse optimum switches (the first comparison, starting
  // mesh against its bisection, never converged), so its switch intervals are split first_split times at
  // once: one solve and its bisection then usually suffice. A switch that moved to a neighbouring interval
  // shows in the estimate, and the rounds below go on from there.
  const int first_split = first_split_for(acc, ocp.options().limits);
  if (first_split > 1) {
    const std::vector<bool> flag = switch_intervals(coarse.trajectory, ocp.params());
    if (std::find(flag.begin(), flag.end(), true) != flag.end()) {
      const std::vector<double> split = split_intervals(mesh, flag, first_split);
      StanceSolution c = finer(split, coarse.trajectory);
      if (c.ok()) {
        mesh = split;
        cur = std::move(c);
        ++r.refinements;
      }
    }
  }
  for (int round = 0;; ++round) {
    const std::vector<double> fine_mesh = bisect_all(mesh);
    StanceSolution f = finer(fine_mesh, cur.trajectory, true);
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

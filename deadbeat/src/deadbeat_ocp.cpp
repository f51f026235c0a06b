#include "seahop/deadbeat/deadbeat_ocp.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <nlohmann/json.hpp>

#include "seahop/base/io.h"
#include "edge.h"
#include "seahop/ocp/trajectory_bytes.h"
#include "seahop/parallel/batch.h"

namespace seahop {

DeadbeatOcpResult deadbeat_ocp_for_dh(const Params& p, double alpha_td, double xt, double yt, double dh,
                                      const DeadbeatOcpOptions& opt, const std::vector<ocp::StanceTrajectory>& warm) {
  DeadbeatOcpResult res;
  const double y = yt - dh;
  const ocp::StanceOcp prob(p, xt, y, alpha_td, opt.ocp);
  if (!prob.has_touchdown()) {
    res.status = DeadbeatStatus::no_touchdown;
    res.solver_status = "no_touchdown";
    return res;
  }
  ocp::ApexGoal goal;  // the target apex as two equality rows; no objective
  goal.rows.push_back({{0, 1, 0}, xt, xt});
  goal.rows.push_back({{0, 0, 1}, yt, yt});

  // Guesses: continuation first, then the step class's own deadbeat command, the passive stance and two
  // spread-out steps of the class.
  struct Guess {
    ocp::StanceTrajectory t;
    bool warm;
  };
  std::vector<Guess> guesses;
  for (const auto& w : warm)
    if (!w.empty()) guesses.push_back({w, true});
  DeadbeatOptions step;
  step.motion = ocp::motion_class(opt.ocp.limits);
  step.spring_limit = opt.ocp.spring_limit;
  const DeadbeatCommand c = deadbeat_for_dh(p, alpha_td, xt, yt, dh, step);
  if (c.status == DeadbeatStatus::ok) guesses.push_back({prob.guess(deadbeat_profile(p, step, c.t0, c.A)), false});
  guesses.push_back({prob.passive_guess(), false});
  const double Tp = guesses.back().t.empty() ? 0.2 : guesses.back().t.duration;
  for (double a : {0.6, -0.6})
    guesses.push_back({prob.guess(deadbeat_profile(p, step, 0.3 * Tp, a * std::min(p.La_max, -p.La_min))), false});

  for (const Guess& g : guesses) {
    if (res.attempts >= opt.max_attempts) break;
    if (g.t.empty()) continue;
    const ocp::StanceSolution s = prob.solve(goal, g.t, g.warm);
    ++res.attempts;
    res.iterations += s.summary.iterations;
    res.time_s += s.summary.time_s;
    res.solver_status = s.summary.ipopt_status;
    if (s.verification.ran && s.verification.status == StepStatus::ok)
      res.residual = std::max(std::fabs(s.verification.apex[1] - xt), std::fabs(s.verification.apex[2] - yt));
    if (s.ok()) {
      res.status = DeadbeatStatus::ok;
      res.duration = s.trajectory.duration;
      res.trajectory = s.trajectory;
      return res;
    }
  }
  res.status = DeadbeatStatus::no_solution;
  return res;
}

namespace {

// A grid node's solve on the wire (seahop/parallel/wire.h), bit for bit.
struct ResultCodec {
  template <class IO, class R>
  static void fields(IO& io, R& r) {
    io.raw(r.status);
    io.str(r.solver_status);
    io.raw(r.residual);
    io.raw(r.duration);
    io.raw(r.attempts);
    io.raw(r.iterations);
    io.raw(r.time_s);
    io.template with<ocp::TrajectoryCodec>(r.trajectory);
  }
};

struct EdgeSearch {
  DhEdge edge;
  int solves = 0;
};

// An edge search on the wire.
struct EdgeCodec {
  template <class IO, class E>
  static void fields(IO& io, E& e) {
    io.raw(e.edge.dh);
    io.raw(e.edge.bracket);
    io.raw(e.edge.beyond);
    io.raw(e.edge.at_limit);
    io.raw(e.solves);
  }
};

// The edge in direction dir from dh = 0, each solve continuing from the last reachable dh's solution.
EdgeSearch search_edge(const Params& p, double alpha_td, double xt, double yt, const DeadbeatOcpOptions& opt,
                       const ocp::StanceTrajectory& flat, const ToleranceOptions& topt, double dir) {
  EdgeSearch e;
  ocp::StanceTrajectory last = flat;
  auto solve = [&](double dh) {
    const DeadbeatOcpResult r = deadbeat_ocp_for_dh(p, alpha_td, xt, yt, dh, opt, {last});
    ++e.solves;
    if (r.status == DeadbeatStatus::ok) last = r.trajectory;
    return r.status;
  };
  e.edge = find_dh_edge(solve, topt, dir);
  return e;
}

double grid_dh(const ToleranceOptions& topt, int i) {
  return topt.grid_count > 1 ? topt.grid_lo + (topt.grid_hi - topt.grid_lo) * i / (topt.grid_count - 1) : topt.grid_lo;
}

}  // namespace

OcpTolerance terrain_tolerance_ocp(const Params& p, double xt, double yt, const OcpToleranceOptions& o) {
  const auto t_start = std::chrono::steady_clock::now();
  const DeadbeatOcpOptions& opt = o.controller;
  const ToleranceOptions topt = with_search_step(o, 0.01);  // each step is an OCP solve
  OcpTolerance t;
  t.search_step = topt.search_step;
  if (!init_edges(t, p, xt, yt)) return t;
  const DeadbeatOcpResult flat = deadbeat_ocp_for_dh(p, t.alpha_td, xt, yt, 0.0, opt);
  ++t.solves;
  t.status = flat.status;
  // One batch of independent tasks, all inputs fixed here (the flat-ground solution): 0 and 1 the two edge
  // searches (when dh = 0 is reachable), then the grid nodes; the results are used in task order, so the
  // result is the same for any number of workers. The edge searches are the longest tasks: first.
  const int n_edges = flat.status == DeadbeatStatus::ok ? 2 : 0;
  const int n = n_edges + topt.grid_count;
  const bool forked = std::min(opt.workers, n) > 1;
  ToleranceOptions task_topt = topt;  // a task in a worker process must not report: the parent does
  if (forked) task_topt.progress = nullptr;
  std::vector<ocp::StanceTrajectory> grid_warm;
  if (flat.status == DeadbeatStatus::ok) grid_warm.push_back(flat.trajectory);
  auto task = [&](int i) {
    if (i < n_edges)
      return wire::encode<EdgeCodec>(
          search_edge(p, t.alpha_td, xt, yt, opt, flat.trajectory, task_topt, i == 0 ? +1.0 : -1.0));
    const int k = i - n_edges;
    const DeadbeatOcpResult r = deadbeat_ocp_for_dh(p, t.alpha_td, xt, yt, grid_dh(topt, k), opt, grid_warm);
    report(task_topt.progress, "dh grid", k + 1, topt.grid_count);
    return wire::encode<ResultCodec>(r);
  };
  const std::vector<std::string> bytes = parallel::run_in_processes(n, opt.workers, task, [&](int done, int total) {
    if (forked) report(topt.progress, "dh solves", done, total);
  });
  for (int i = 0; i < n; ++i) {
    if (i < n_edges) {
      const EdgeSearch e = wire::decode<EdgeCodec, EdgeSearch>(bytes[i]);
      set_edge(t, e.edge, i == 0 ? +1.0 : -1.0);
      t.solves += e.solves;
    } else {
      t.grid.push_back({grid_dh(topt, i - n_edges), wire::decode<ResultCodec, DeadbeatOcpResult>(bytes[i])});
      ++t.solves;
    }
  }
  t.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return t;
}

nlohmann::json to_json(const OcpTolerance& t, const OcpToleranceOptions& o) {
  const DeadbeatOcpOptions& opt = o.controller;
  const ToleranceOptions& topt = o;
  nlohmann::json j;
  j["motion"] = "ocp";
  j["limits"] = ocp::to_string(opt.ocp.limits);
  j["spring_limit"] = opt.ocp.spring_limit;
  j["intervals"] = opt.ocp.intervals;
  j.update(edges_json(t, topt));
  j["residual_note"] = "re-simulated apex vs target; the collocation is verified to 1e-4 (ocp::Verification)";
  nlohmann::json grid = nlohmann::json::array();
  for (const auto& e : t.grid) {
    const auto& r = e.result;
    grid.push_back({{"dh_m", e.dh},
                    {"status", to_string(r.status)},
                    {"solver_status", r.solver_status},
                    {"residual", finite_or_null(r.residual)},
                    {"stance_time_s", r.status == DeadbeatStatus::ok ? finite_or_null(r.duration) : nlohmann::json()},
                    {"attempts", r.attempts},
                    {"iterations", r.iterations},
                    {"time_s", finite_or_null(r.time_s)}});
  }
  j["grid"] = grid;
  j["solves"] = t.solves;
  j["time_s"] = finite_or_null(t.time_s);
  return j;
}

}  // namespace seahop

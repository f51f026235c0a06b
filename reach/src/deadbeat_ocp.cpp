#include "seahop/reach/deadbeat_ocp.h"

#include <chrono>
#include <cmath>

#include <nlohmann/json.hpp>

#include "seahop/models/io.h"
#include "seahop/reach/deadbeat_edge.h"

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

OcpTolerance terrain_tolerance_ocp(const Params& p, double xt, double yt, const DeadbeatOcpOptions& opt,
                                   const ToleranceOptions& topt) {
  const auto t_start = std::chrono::steady_clock::now();
  OcpTolerance t;
  if (!init_edges(t, p, xt, yt)) return t;
  const DeadbeatOcpResult flat = deadbeat_ocp_for_dh(p, t.alpha_td, xt, yt, 0.0, opt);
  ++t.solves;
  t.status = flat.status;
  if (flat.status == DeadbeatStatus::ok) {
    for (double dir : {+1.0, -1.0}) {
      ocp::StanceTrajectory last = flat.trajectory;
      auto solve = [&](double dh) {
        const DeadbeatOcpResult r = deadbeat_ocp_for_dh(p, t.alpha_td, xt, yt, dh, opt, {last});
        ++t.solves;
        if (r.status == DeadbeatStatus::ok) last = r.trajectory;
        return r.status;
      };
      set_edge(t, find_dh_edge(solve, topt, dir), dir);
    }
  }
  for (int i = 0; i < topt.grid_count; ++i) {
    const double dh = topt.grid_count > 1 ? topt.grid_lo + (topt.grid_hi - topt.grid_lo) * i / (topt.grid_count - 1)
                                          : topt.grid_lo;
    std::vector<ocp::StanceTrajectory> warm;
    if (flat.status == DeadbeatStatus::ok) warm.push_back(flat.trajectory);
    t.grid.push_back({dh, deadbeat_ocp_for_dh(p, t.alpha_td, xt, yt, dh, opt, warm)});
    ++t.solves;
    report(topt.progress, "dh grid", i + 1, topt.grid_count);
  }
  t.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return t;
}

nlohmann::json to_json(const OcpTolerance& t, const DeadbeatOcpOptions& opt, const ToleranceOptions& topt) {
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

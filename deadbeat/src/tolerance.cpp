// The largest unsensed drop and rise the deadbeat controller absorbs (bisection), and the dh grid.
#include <cmath>

#include <nlohmann/json.hpp>

#include "seahop/base/io.h"
#include "seahop/deadbeat/deadbeat.h"
#include "edge.h"

namespace seahop {

DeadbeatCommand deadbeat_for_dh(const Params& p, double alpha_td, double xt, double yt, double dh,
                                const DeadbeatOptions& opt, const std::vector<std::pair<double, double>>& hints) {
  // The hopper leaves the target apex above the old ground; above the new ground it is dh lower.
  return deadbeat_command(p, xt, yt - dh, alpha_td, xt, yt, opt, hints);
}

namespace {

using Hint = std::pair<double, double>;

// The edge in `dir`; each solve starts from the command at the last reachable dh (continuation) besides
// its own scan.
DhEdge find_edge(const Params& p, double alpha, double xt, double yt, const DeadbeatOptions& opt,
                 const ToleranceOptions& topt, double dir, Hint flat, int* sims) {
  Hint last = flat;
  auto solve = [&](double dh) {
    const DeadbeatCommand c = deadbeat_for_dh(p, alpha, xt, yt, dh, opt, {last});
    *sims += c.simulations;
    if (c.status == DeadbeatStatus::ok) last = {c.t0, c.A};
    return c.status;
  };
  return find_dh_edge(solve, topt, dir);
}

nlohmann::json apex_json(const StepResult& s) {
  return {{"x", finite_or_null(s.x)}, {"xdot", finite_or_null(s.xdot)}, {"y", finite_or_null(s.y)}};
}

}  // namespace

bool init_edges(ToleranceEdges& t, const Params& p, double xt, double yt) {
  t.xdot_target = xt;
  t.y_target = yt;
  const NeutralResult neutral = neutral_touchdown_angle(p, xt, yt);
  if (!neutral.ok) {
    t.status = DeadbeatStatus::no_neutral_angle;
    return false;
  }
  t.alpha_td = neutral.alpha_td;
  return true;
}

TerrainTolerance terrain_tolerance(const Params& p, double xt, double yt, const TerrainToleranceOptions& o) {
  const DeadbeatOptions& opt = o.controller;
  const ToleranceOptions topt = with_search_step(o, 0.005);
  TerrainTolerance t;
  t.search_step = topt.search_step;
  if (!init_edges(t, p, xt, yt)) return t;
  const DeadbeatCommand flat = deadbeat_for_dh(p, t.alpha_td, xt, yt, 0.0, opt);
  t.simulations += flat.simulations;
  t.status = flat.status;
  if (flat.status == DeadbeatStatus::ok) {
    const Hint h{flat.t0, flat.A};
    for (double dir : {+1.0, -1.0}) set_edge(t, find_edge(p, t.alpha_td, xt, yt, opt, topt, dir, h, &t.simulations), dir);
  }
  // The grid is swept outward from the node nearest dh = 0 in both directions, continuing from the
  // neighbour's command (and the flat-ground command).
  const int n = topt.grid_count;
  t.grid.resize(std::max(n, 0));
  for (int i = 0; i < n; ++i)
    t.grid[i].dh = n > 1 ? topt.grid_lo + (topt.grid_hi - topt.grid_lo) * i / (n - 1) : topt.grid_lo;
  int i0 = 0;
  for (int i = 0; i < n; ++i)
    if (std::fabs(t.grid[i].dh) < std::fabs(t.grid[i0].dh)) i0 = i;
  long grid_done = 0;
  for (int dir : {+1, -1}) {
    std::vector<Hint> hints;
    if (flat.status == DeadbeatStatus::ok) hints.push_back({flat.t0, flat.A});
    for (int i = dir > 0 ? i0 : i0 - 1; i >= 0 && i < n; i += dir) {
      t.grid[i].cmd = deadbeat_for_dh(p, t.alpha_td, xt, yt, t.grid[i].dh, opt, hints);
      t.simulations += t.grid[i].cmd.simulations;
      report(topt.progress, "dh grid", ++grid_done, n);
      if (t.grid[i].cmd.status == DeadbeatStatus::ok) hints = {{t.grid[i].cmd.t0, t.grid[i].cmd.A}, hints.back()};
    }
  }
  return t;
}

nlohmann::json to_json(const DeadbeatCommand& c) {
  nlohmann::json j;
  j["status"] = to_string(c.status);
  const bool ok = c.status == DeadbeatStatus::ok;
  j["t0_s"] = ok ? finite_or_null(c.t0) : nlohmann::json();
  j["A_m"] = ok ? finite_or_null(c.A) : nlohmann::json();
  j["residual"] = finite_or_null(c.residual);
  j["t0_max_s"] = finite_or_null(c.t0_max);
  const bool stepped = c.step.status == StepStatus::ok;
  j["apex_out"] = stepped ? apex_json(c.step) : nlohmann::json();
  j["min_spring_length_m"] = stepped ? finite_or_null(c.step.min_spring_length) : nlohmann::json();
  j["bottomed_out"] = stepped && c.step.bottomed_out;
  if (!ok && stepped) j["best_attempt"] = {{"t0_s", finite_or_null(c.t0)}, {"A_m", finite_or_null(c.A)}};
  j["iterations"] = c.iterations;
  j["simulations"] = c.simulations;
  return j;
}

nlohmann::json edges_json(const ToleranceEdges& t, const ToleranceOptions& topt) {
  nlohmann::json j;
  j["target"] = {{"xdot", t.xdot_target}, {"y", t.y_target}};
  j["alpha_td_deg"] = t.status == DeadbeatStatus::no_neutral_angle ? nlohmann::json() : nlohmann::json(t.alpha_td * 180 / M_PI);
  j["alpha_td_rule"] = "neutral angle of the target apex on flat ground, committed before touchdown";
  j["status"] = to_string(t.status);
  const bool ok = t.status == DeadbeatStatus::ok;
  j["dh_min"] = ok ? finite_or_null(t.dh_min) : nlohmann::json();
  j["dh_max"] = ok ? finite_or_null(t.dh_max) : nlohmann::json();
  j["dh_min_bracket_m"] = ok ? finite_or_null(t.dh_min_bracket) : nlohmann::json();
  j["dh_max_bracket_m"] = ok ? finite_or_null(t.dh_max_bracket) : nlohmann::json();
  // Beyond an edge that is the search limit nothing was searched, so there is no status to give: the key is
  // left out (dh_*_at_search_limit says why) rather than null beside status ok.
  if (!ok) j["beyond_dh_min"] = j["beyond_dh_max"] = nullptr;
  if (ok && !t.dh_min_at_search_limit) j["beyond_dh_min"] = to_string(t.beyond_min);
  if (ok && !t.dh_max_at_search_limit) j["beyond_dh_max"] = to_string(t.beyond_max);
  j["dh_min_at_search_limit"] = t.dh_min_at_search_limit;
  j["dh_max_at_search_limit"] = t.dh_max_at_search_limit;
  j["bisect_tol_m"] = topt.bisect_tol;
  j["search_step_m"] = t.search_step;
  j["search_limit_m"] = topt.search_limit;
  return j;
}

nlohmann::json to_json(const TerrainTolerance& t, const TerrainToleranceOptions& o) {
  const DeadbeatOptions& opt = o.controller;
  const ToleranceOptions& topt = o;
  nlohmann::json j;
  j["motion"] = to_string(opt.motion);
  j["spring_limit"] = opt.spring_limit;
  j.update(edges_json(t, topt));
  j["residual_tol"] = opt.tol;
  nlohmann::json grid = nlohmann::json::array();
  for (const auto& e : t.grid) {
    nlohmann::json g = to_json(e.cmd);
    g["dh_m"] = e.dh;
    grid.push_back(g);
  }
  j["grid"] = grid;
  j["simulations"] = t.simulations;
  return j;
}

}  // namespace seahop

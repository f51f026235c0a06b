// Multi-hop deadbeat runs over foothold heights: the hop loop, its CSV and the COM-path picture.
#include <cmath>
#include <sstream>

#include "seahop/models/dynamics.h"
#include "seahop/models/simulator.h"
#include "seahop/deadbeat/terrain.h"

namespace seahop {

std::string to_string(RunStatus s) {
  switch (s) {
    case RunStatus::completed: return "completed";
    case RunStatus::beyond_reachable_set: return "beyond_reachable_set";
    case RunStatus::no_neutral_angle: return "no_neutral_angle";
  }
  return "unknown";
}

RunResult run_terrain(const Params& p, const std::vector<double>& heights, double xt, double yt, const RunOptions& o) {
  const DeadbeatOptions& opt = o.controller;
  RunResult run;
  run.xdot_target = xt;
  run.y_target = yt;
  const NeutralResult n = neutral_touchdown_angle(p, xt, yt);
  if (!n.ok) {
    run.status = RunStatus::no_neutral_angle;
    run.message = "the target apex has no neutral touchdown angle: " + n.message;
    return run;
  }
  const double alpha = run.alpha_td = n.alpha_td;
  const double mu_b = p.M / p.total_mass();  // the COM sits at mu_b times the body position from the foot
  double X = 0, Y = yt;                      // apex in the world frame
  double xdot = xt, y = yt, ground = 0;      // apex above the current foothold
  std::vector<std::pair<double, double>> hints;
  auto flight = [&](double x0, double y0, double vx, double t_end, bool backwards) {
    const int m = 16;
    for (int k = 0; k <= m; ++k) {
      const double s = t_end * (backwards ? m - k : k) / m;
      run.com_path.emplace_back(x0 + (backwards ? -vx : vx) * s, y0 - 0.5 * p.g * s * s);
    }
  };
  for (size_t i = 0; i < heights.size(); ++i) {
    HopRecord h;
    h.hop = static_cast<int>(i) + 1;
    h.ground = heights[i];
    h.dh = heights[i] - ground;
    h.xdot_in = xdot;
    h.y_in = y - h.dh;
    const Touchdown td = touchdown(p, h.xdot_in, h.y_in, alpha);
    h.foot_x = std::nan("");  // no foothold when the foot never reaches the ground
    if (td.ok) {
      flight(X, Y, xdot, td.flight_time, false);
      h.foot_x = X + td.x_com_from_apex - mu_b * p.L0 * std::cos(alpha);
    }
    h.cmd = deadbeat_command(p, h.xdot_in, h.y_in, alpha, xt, yt, opt, hints);
    report(o.progress, "hops", static_cast<long>(i) + 1, static_cast<long>(heights.size()));
    if (h.cmd.status != DeadbeatStatus::ok) {
      run.status = RunStatus::beyond_reachable_set;
      std::ostringstream m;
      m << "hop " << h.hop << ": dh = " << h.dh << " m: " << to_string(h.cmd.status);
      run.message = m.str();
      run.fail_x = X;
      run.hops.push_back(h);
      return run;
    }
    StepOptions so = opt.step;
    so.record_trajectory = true;
    const StepResult r = apex_step(p, h.xdot_in, h.y_in, alpha, deadbeat_profile(p, opt, h.cmd.t0, h.cmd.A), so);
    for (const auto& s : r.trajectory)
      run.com_path.emplace_back(h.foot_x + mu_b * s.L * std::cos(s.alpha), h.ground + mu_b * s.L * std::sin(s.alpha));
    const double vy_to = mu_b * body_velocity(r.to_state)[1];
    X = h.foot_x + r.x;
    Y = h.ground + r.y;
    flight(X, Y, r.xdot, vy_to / p.g, true);
    xdot = r.xdot;
    y = r.y;
    ground = h.ground;
    hints = {{h.cmd.t0, h.cmd.A}};
    run.max_apex_error = std::max({run.max_apex_error, std::fabs(r.xdot - xt), std::fabs(r.y - yt)});
    run.hops.push_back(h);
    ++run.hops_completed;
  }
  return run;
}

std::string run_csv(const RunResult& r) {
  std::ostringstream o;
  o.precision(12);
  o << "hop,ground_m,dh_m,apex_in_xdot_mps,apex_in_y_m,t0_s,A_m,status,apex_x_m,apex_xdot_mps,apex_y_m,residual,"
       "min_spring_length_m,foot_x_m\n";
  for (const auto& h : r.hops) {
    const bool ok = h.cmd.status == DeadbeatStatus::ok;
    o << h.hop << "," << h.ground << "," << h.dh << "," << h.xdot_in << "," << h.y_in << ",";
    if (ok)
      o << h.cmd.t0 << "," << h.cmd.A << ",";
    else
      o << ",,";
    o << to_string(h.cmd.status) << ",";
    if (ok)
      o << h.cmd.step.x << "," << h.cmd.step.xdot << "," << h.cmd.step.y << "," << h.cmd.residual << ","
        << h.cmd.step.min_spring_length << ",";
    else
      o << ",,,,,";
    if (std::isfinite(h.foot_x)) o << h.foot_x;
    o << "\n";
  }
  return o.str();
}

std::string run_svg(const RunResult& r, const FigureOptions& fig) {
  std::vector<Point2> ground, feet;
  double prev_foot = 0, level = 0;
  ground.emplace_back(-0.3, 0.0);
  for (const auto& h : r.hops) {
    const double foot = std::isfinite(h.foot_x) ? h.foot_x : r.fail_x + 0.3;
    const double edge = 0.5 * (prev_foot + foot);
    ground.emplace_back(edge, level);
    ground.emplace_back(edge, h.ground);
    feet.emplace_back(foot, h.ground);
    level = h.ground;
    prev_foot = foot;
  }
  ground.emplace_back(prev_foot + 0.3, level);
  std::ostringstream title;
  title << "Deadbeat run: target apex xdot = " << r.xdot_target << " m/s, y = " << r.y_target << " m; "
        << r.hops_completed << " hops, " << to_string(r.status);
  SvgPlot plot(title.str(), "x [m]", "height [m]");
  plot.line(ground, "#8c564b", 1.2, "ground (foothold heights)");
  plot.points(feet, "#8c564b", 2.0, "footholds");
  plot.line(r.com_path, "#1f4fd8", 0.9, "COM path");
  if (!r.hops.empty() && r.hops.back().cmd.status != DeadbeatStatus::ok)
    plot.points({feet.back()}, "#d62728", 3.0, "hop beyond the reachable set");
  return svg_document({plot}, fig, 0.5);
}

}  // namespace seahop

// `seahop deadbeat`: terrain tolerance of the deadbeat controller (largest unsensed drop and rise).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <thread>

#include "commands.h"
#include "common.h"
#include "option_checks.h"
#include "seahop/base/errors.h"
#include "seahop/base/io.h"
#include "seahop/base/provenance.h"
#include "seahop/plot/svg.h"
#include "seahop/deadbeat/deadbeat.h"
#include "seahop/deadbeat/deadbeat_ocp.h"

namespace seahop::cli {
namespace {

struct DeadbeatArgs {
  ParamOptions params;
  std::string target = "1.0,0.7";
  std::string motion = "accel";
  std::string spring_limit = "on";
  std::string limits = "accel";
  int intervals = 32;
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));  // results do not depend on it
  std::string dh_range = "-0.15,0.15";
  int dh_count = 31;
  double tol = 1e-9, bisect_tol = 1e-4, search_limit = 0.5;
  std::string out;
  bool json = false;
  std::string progress = "auto";
  FigureArgs figure;
};

// Tolerances with a lower end: a residual or bracket below what the integrator resolves is never reached,
// and the search would run to its iteration limits on every node.
const Range kRootTol{1e-12, 1e-2, "m/s, m", false, true};
const Range kBisectTol{1e-9, 0.1, "m", false, true};
const Range kSearchLimit{0.0, 5.0, "m", true};

// Shared by both pictures: failed nodes as crosses on the dh axis, the tolerance edges as vertical lines;
// named in the legend where `label` (one legend for what stacked panels share).
void mark_failures_and_edges(SvgPlot& panel, const std::vector<double>& fail, const ToleranceEdges& t,
                             bool label = true) {
  Style fs = series_style(4);
  fs.color = kFailColor;
  fs.width = 2.5;
  if (!fail.empty())
    panel.x_markers(fail, fs, label ? "no command (" + std::to_string(fail.size()) + (fail.size() == 1 ? " node)" : " nodes)") : "");
  if (t.status != DeadbeatStatus::ok) return;
  Style ls = series_style(2, 0.8), hs = series_style(3, 0.8);
  ls.dash = "6,4";
  hs.dash = "2,2";
  auto name = [&](const char* what, double v, bool at_limit) {
    char b[80];
    std::snprintf(b, sizeof b, "%s = %.3g m (%s)", what, v, at_limit ? "search limit" : v < 0 ? "largest drop" : "largest rise");
    return label ? std::string(b) : std::string();
  };
  panel.vline(t.dh_min, ls, name("dh_min", t.dh_min, t.dh_min_at_search_limit));
  panel.vline(t.dh_max, hs, name("dh_max", t.dh_max, t.dh_max_at_search_limit));
}

// The grid's commands, and for the figure only (deadbeat.json keeps the grid) commands beyond the grid out
// to the edges the searches found, at the grid's spacing, each continuing from its neighbour: the curves
// then run to the dh_min and dh_max lines they are drawn with.
std::vector<ToleranceEntry> curve_nodes(const Params& p, const TerrainTolerance& t, const DeadbeatOptions& opt) {
  std::vector<ToleranceEntry> nodes = t.grid;
  if (t.status != DeadbeatStatus::ok || t.grid.empty()) return nodes;
  const double lo = t.grid.front().dh, hi = t.grid.back().dh;
  const double step = t.grid.size() > 1 ? (hi - lo) / double(t.grid.size() - 1) : 0.02;
  auto extend = [&](double from, double to, const DeadbeatCommand& start) {
    std::vector<std::pair<double, double>> hint;
    if (start.status == DeadbeatStatus::ok) hint = {{start.t0, start.A}};
    const int n = int(std::ceil(std::fabs(to - from) / std::max(step, 1e-3)));
    std::vector<ToleranceEntry> out;
    for (int k = 1; k <= n; ++k) {
      const double dh = from + (to - from) * k / n;
      const DeadbeatCommand c = deadbeat_for_dh(p, t.alpha_td, t.xdot_target, t.y_target, dh, opt, hint);
      if (c.status == DeadbeatStatus::ok) hint = {{c.t0, c.A}};
      out.push_back({dh, c});
    }
    return out;
  };
  if (t.dh_max > hi + 1e-9) {
    const auto more = extend(hi, t.dh_max, t.grid.back().cmd);
    nodes.insert(nodes.end(), more.begin(), more.end());
  }
  if (t.dh_min < lo - 1e-9) {
    const auto more = extend(lo, t.dh_min, t.grid.front().cmd);
    nodes.insert(nodes.begin(), more.rbegin(), more.rend());
  }
  return nodes;
}

std::string tolerance_svg(const Params& p, const TerrainTolerance& t, const DeadbeatOptions& opt, const FigureOptions& fig) {
  // A node without a command is a gap in both curves and a cross on the dh axis; both panels share dh.
  std::vector<Point2> A, t0;
  std::vector<double> fail;
  const double gap = std::nan("");
  const std::vector<ToleranceEntry> nodes = curve_nodes(p, t, opt);
  double held_again = -INFINITY;  // the largest drop beyond dh_min with a command again
  for (const auto& e : nodes) {
    const bool ok = e.cmd.status == DeadbeatStatus::ok;
    A.emplace_back(e.dh, ok ? e.cmd.A : gap);
    t0.emplace_back(e.dh, ok ? e.cmd.t0 : gap);
    if (!ok) fail.push_back(e.dh);
    if (ok && e.dh < t.dh_min - 1e-9) held_again = std::max(held_again, e.dh);
  }
  const std::string dh_label = "unsensed height change dh [m] (> 0: a rise)";
  SvgPlot a("Deadbeat command: amplitude", dh_label, "A [m]");
  SvgPlot b("Deadbeat command: start time", dh_label, "t0 [s]");
  // dh_min is the largest drop held with every smaller one; past the band without a command beyond it,
  // larger drops have commands again (drawn left of the band), though the drops in the band are lost.
  auto mark_band = [&](SvgPlot& panel, const std::vector<Point2>& v, bool label) {
    if (!std::isfinite(held_again) || t.status != DeadbeatStatus::ok) return;
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& q : v)
      if (std::isfinite(q.second)) lo = std::min(lo, q.second), hi = std::max(hi, q.second);
    Style band;
    band.color = kFailColor;
    band.opacity = 0.12;
    band.width = 0;
    panel.polygon({{held_again, lo}, {t.dh_min, lo}, {t.dh_min, hi}, {held_again, hi}}, band,
                  label ? "unreachable band (larger drops: reachable again)" : "");
  };
  // One legend, in the upper panel: the lower one shares its styles (its curve is named by its axis).
  mark_band(a, A, true);
  mark_band(b, t0, false);
  a.line(A, series_style(1, 1.0), "command A(dh), t0(dh)");
  b.line(t0, series_style(1, 1.0));
  mark_failures_and_edges(a, fail, t);
  mark_failures_and_edges(b, fail, t, false);
  return svg_document({a, b}, fig);
}

// --motion ocp: the stance duration of each verified command against dh (no (t0, A) there).
std::string ocp_tolerance_svg(const OcpTolerance& t, const FigureOptions& fig) {
  std::vector<Point2> T;
  std::vector<double> fail;
  for (const auto& e : t.grid) {
    const bool ok = e.result.status == DeadbeatStatus::ok;
    T.emplace_back(e.dh, ok ? e.result.duration : std::nan(""));
    if (!ok) fail.push_back(e.dh);
  }
  SvgPlot a("Deadbeat stance (true limits, OCP) per unsensed height change",
            "unsensed height change dh [m] (> 0: a rise)", "stance duration [s]");
  a.line(T, series_style(0, 1.0), "stance duration(dh)");
  mark_failures_and_edges(a, fail, t);
  return svg_document({a}, fig);
}

}  // namespace

void add_deadbeat_command(CLI::App& app) {
  auto args = std::make_shared<DeadbeatArgs>();
  args->params.preset = "new";
  auto* cmd = app.add_subcommand(
      "deadbeat",
      "terrain tolerance of the deadbeat controller: after an unsensed ground change dh the stance command "
      "(t0, A) is solved so that the next apex is the target; reports the largest drop dh_min and rise dh_max "
      "(bisection) and a grid of dh");
  args->params.add_to(cmd);
  cmd->add_option("--target", args->target, "target apex XDOT_MPS,Y_M (above the new foothold)")->capture_default_str();
  cmd->add_option("--motion", args->motion,
                  "actuator step class unit|ramp|accel, or ocp: any L_a(t) within --limits (stance OCP with the "
                  "target as end constraint)")->capture_default_str();
  cmd->add_option("--limits", args->limits, "with --motion ocp: the limit set unit|ramp|accel (docs/model.md §2)")->capture_default_str();
  cmd->add_option("--intervals", args->intervals, "with --motion ocp: collocation intervals")
      ->transform(count_in(4, 400))
      ->capture_default_str();
  cmd->add_option("--threads", args->threads,
                  "with --motion ocp: worker processes (default and 0: every core; the result does not depend on it)")
      ->transform(count_in(0, 256))
      ->capture_default_str();
  cmd->add_option("--spring-limit", args->spring_limit, "on|off: commands must keep L_k >= Lk_min")->capture_default_str();
  cmd->add_option("--dh-range", args->dh_range, "grid of dh LO,HI [m]")->capture_default_str();
  cmd->add_option("--dh-count", args->dh_count, "grid nodes")->transform(count_in(0, 2001))->capture_default_str();
  cmd->add_option("--tol", args->tol, "residual tolerance of the root solve [m/s, m]")
      ->check(in_range(kRootTol))
      ->capture_default_str();
  cmd->add_option("--bisect-tol", args->bisect_tol, "dh_min/dh_max bracket width [m]")
      ->check(in_range(kBisectTol))
      ->capture_default_str();
  cmd->add_option("--search-limit", args->search_limit, "largest |dh| searched [m]")
      ->check(in_range(kSearchLimit))
      ->capture_default_str();
  cmd->add_option("--out", args->out, "also write DIR/deadbeat.json and DIR/deadbeat.svg");
  cmd->add_flag("--json", args->json, "print the result as JSON");
  add_progress_option(cmd, &args->progress);
  add_figure_options(cmd, &args->figure);
  cmd->callback([args, cmd] {
    const Params p = args->params.resolve();
    const auto target = parse_apex(args->target, "--target");
    if (!(target[1] > 0)) throw InputError("--target '" + args->target + "': expected an apex height > 0");
    DeadbeatOptions opt;
    if (args->motion != "unit" && args->motion != "ramp" && args->motion != "accel" && args->motion != "ocp")
      throw InputError("--motion '" + args->motion + "': expected unit, ramp, accel or ocp");
    const bool ocp_mode = args->motion == "ocp";
    if (!ocp_mode)
      for (const char* name : {"--limits", "--intervals", "--threads"})
        if (cmd->count(name) > 0)
          throw InputError(std::string(name) + " belongs to --motion ocp; it has no effect with --motion " + args->motion);
    opt.motion = ocp_mode ? MotionClass::accel : parse_motion_class(args->motion);
    if (opt.motion == MotionClass::none) throw InputError("--motion none: the controller needs an actuator class");
    opt.spring_limit = parse_on_off(args->spring_limit, "--spring-limit");
    opt.tol = check_range(args->tol, "--tol", kRootTol);
    ToleranceOptions topt;
    const auto r = parse_list_in(args->dh_range, "--dh-range", 2, {-5.0, 5.0, "m"});
    if (!(r[0] <= r[1])) throw InputError("--dh-range '" + args->dh_range + "': expected LO <= HI");
    topt.grid_lo = r[0];
    topt.grid_hi = r[1];
    topt.grid_count = args->dh_count;  // --dh-count, --intervals, --threads: count_in above
    topt.bisect_tol = check_range(args->bisect_tol, "--bisect-tol", kBisectTol);
    topt.search_limit = check_range(args->search_limit, "--search-limit", kSearchLimit);
    topt.progress = output().progress(args->progress);

    if (ocp_mode) {
      DeadbeatOcpOptions oo;
      oo.ocp.limits = ocp::parse_limits(args->limits, "--limits");
      oo.ocp.spring_limit = opt.spring_limit;
      oo.ocp.intervals = args->intervals;
      oo.workers = std::min(threads_or_every_core(args->threads), 256);  // the default is the core count
      const OcpToleranceOptions to{topt, oo};
      const OcpTolerance t = terrain_tolerance_ocp(p, target[0], target[1], to);
      nlohmann::json j = to_json(t, to);
      j["preset"] = args->params.preset_used();
      j["parameters"] = to_json(p);
      if (!args->out.empty()) {
        const FigureOptions fig = args->figure.resolve();
        write_figure(args->out, "deadbeat.svg", ocp_tolerance_svg(t, fig), fig);
        write_json_result(j, args->out, "deadbeat.json", false);
      }
      if (t.dh_min_at_search_limit || t.dh_max_at_search_limit)
        cli_stderr() << "note: a tolerance edge reached --search-limit " << topt.search_limit
                  << " m: it is the search limit, not a bound\n";
      if (args->json)
        print_json_result(with_provenance(j));
      else
        cli_stdout() << "deadbeat controller, true " << args->limits << " limits (OCP): status " << to_string(t.status)
                  << ", dh_min = " << t.dh_min << " m" << (t.dh_min_at_search_limit ? " (search limit)" : "")
                  << ", dh_max = " << t.dh_max << " m" << (t.dh_max_at_search_limit ? " (search limit)" : "") << "\n";
      return;
    }
    const TerrainToleranceOptions to{topt, opt};
    const TerrainTolerance t = terrain_tolerance(p, target[0], target[1], to);
    nlohmann::json j = to_json(t, to);
    j["preset"] = args->params.preset_used();
    j["parameters"] = to_json(p);
    if (!args->out.empty()) {
      const FigureOptions fig = args->figure.resolve();
      write_figure(args->out, "deadbeat.svg", tolerance_svg(p, t, opt, fig), fig);
      write_json_result(j, args->out, "deadbeat.json", false);
    }
    if (args->json) {
      print_json_result(with_provenance(j));
      return;
    }
    cli_stdout() << "deadbeat controller, " << to_string(opt.motion) << " step, spring limit " << args->spring_limit
              << ", target xdot = " << target[0] << " m/s, y = " << target[1] << " m\n";
    if (t.status != DeadbeatStatus::ok) {
      cli_stdout() << "status: " << to_string(t.status) << " (the target is not held even on flat ground)\n";
      return;
    }
    cli_stdout() << "touchdown angle (neutral for the target): " << t.alpha_td * 180 / M_PI << " deg\n"
              << "dh_min = " << t.dh_min << " m" << (t.dh_min_at_search_limit ? " (search limit)" : "")
              << ", dh_max = " << t.dh_max << " m" << (t.dh_max_at_search_limit ? " (search limit)" : "") << "\n";
  });
}

}  // namespace seahop::cli

// The deadbeat tolerance figures (deadbeat/plots.h).
#include "seahop/deadbeat/plots.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "seahop/plot/svg.h"

namespace seahop {
namespace {

// Shared by both pictures: failed nodes as crosses on the dh axis, the tolerance edges as vertical lines;
// named in the legend where `label` (one legend for what stacked panels share).
void mark_failures_and_edges(SvgPlot& panel, const std::vector<double>& fail, const ToleranceEdges& t,
                             bool label = true) {
  Style fs = series_style(4);
  fs.color = kFailColor;
  fs.width = 2.5;
  if (!fail.empty())
    panel.x_markers(fail, fs,
                    label ? "no command (" + std::to_string(fail.size()) + (fail.size() == 1 ? " node)" : " nodes)")
                          : "");
  if (t.status != DeadbeatStatus::ok) return;
  Style ls = series_style(2, 0.8), hs = series_style(3, 0.8);
  ls.dash = "6,4";
  hs.dash = "2,2";
  auto name = [&](const char* what, double v, bool at_limit) {
    char b[80];
    std::snprintf(b, sizeof b, "%s = %.3g m (%s)", what, v,
                  at_limit ? "search limit" : v < 0 ? "largest drop" : "largest rise");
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

}  // namespace

std::string tolerance_svg(const Params& p, const TerrainTolerance& t, const DeadbeatOptions& opt,
                          const FigureOptions& fig) {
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

}  // namespace seahop

// JSON and pictures of the enforced-symmetry grid (kept apart from the numerics in symmetry.cpp).
#include <algorithm>
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "seahop/base/io.h"
#include "seahop/plot/svg.h"
#include "seahop/symmetry/symmetry.h"

namespace seahop {
namespace {

nlohmann::json range_or_null(bool any, double v) { return any ? finite_or_null(v) : nlohmann::json(); }

nlohmann::json numbers(const std::vector<double>& v) {
  nlohmann::json a = nlohmann::json::array();
  for (double x : v) a.push_back(finite_or_null(x));
  return a;
}

nlohmann::json point_json(const SymmetryPoint& pt) {
  nlohmann::json j;
  j["xdot"] = pt.xdot;
  j["y"] = pt.y;
  j["status"] = to_string(pt.status);
  const bool ok = pt.status == SymmetryStatus::ok;
  auto val = [&](double v) { return ok ? finite_or_null(v) : nlohmann::json(); };
  j["a_degps"] = val(pt.law.a * 180 / M_PI);  // angles in files are degrees (docs/model.md §7)
  j["b_degps"] = val(pt.law.b * 180 / M_PI);
  j["stance_time_s"] = val(pt.stance_time);
  j["La_jump_m"] = val(pt.La_jump);
  j["max_abs_dLa_mps"] = val(pt.max_abs_dLa);
  j["La_min_m"] = val(pt.La_min);
  j["La_max_m"] = val(pt.La_max);
  j["Lk_min_m"] = val(pt.Lk_min);
  j["Lk_max_m"] = val(pt.Lk_max);
  j["feasible"] = pt.feasible;
  j["speed_ok"] = pt.speed_ok;
  j["travel_ok"] = pt.travel_ok;
  j["spring_ok"] = pt.spring_ok;
  j["contact_ok"] = pt.contact_ok;
  j["t_s"] = numbers(pt.t);
  j["La_m"] = numbers(pt.La);
  j["dLa_mps"] = numbers(pt.dLa);
  j["Lk_m"] = numbers(pt.Lk);
  return j;
}

std::vector<Point2> curve(const std::vector<double>& x, const std::vector<double>& y) {
  std::vector<Point2> c;
  for (size_t i = 0; i < x.size() && i < y.size(); ++i) c.emplace_back(x[i], y[i]);
  return c;
}

using Member = std::vector<double> SymmetryPoint::*;

// The stance phase of a curve's samples: t / stance time, 0 at TD and 1 at take-off. The curves are drawn
// over it, so that every start's curve spans the same axis: over time since TD, starts with shorter
// stances end early and the band's edge falls in a saw-tooth wherever one ends.
std::vector<double> phase(const SymmetryPoint& pt) {
  std::vector<double> s;
  const double T = pt.t.empty() ? 0 : pt.t.back();
  for (double t : pt.t) s.push_back(T > 0 ? t / T : 0);
  return s;
}

// The band every curve lies in: min and max over the curves at `n` + 1 phases (each curve interpolated
// linearly between its samples), as a closed polygon (upper edge forward, lower edge back). Hundreds of
// overplotted curves say less than it.
std::vector<Point2> envelope(const std::vector<const SymmetryPoint*>& pts, Member values, int n = 100) {
  std::vector<double> lo(n + 1, INFINITY), hi(n + 1, -INFINITY);
  for (const auto* pt : pts) {
    const std::vector<double> s = phase(*pt);
    const auto& v = pt->*values;
    const size_t m = std::min(s.size(), v.size());
    if (m < 2) continue;
    for (int k = 0, i = 0; k <= n; ++k) {
      const double u = double(k) / n;
      while (i + 2 < int(m) && s[i + 1] < u) ++i;
      const double w = s[i + 1] > s[i] ? std::clamp((u - s[i]) / (s[i + 1] - s[i]), 0.0, 1.0) : 0.0;
      const double y = (1 - w) * v[i] + w * v[i + 1];
      if (std::isfinite(y)) lo[k] = std::min(lo[k], y), hi[k] = std::max(hi[k], y);
    }
  }
  std::vector<Point2> up, down;
  for (int k = 0; k <= n; ++k)
    if (std::isfinite(lo[k])) {
      up.emplace_back(double(k) / n, hi[k]);
      down.emplace_back(double(k) / n, lo[k]);
    }
  up.insert(up.end(), down.rbegin(), down.rend());
  return up;
}

// Which ALSLIP limit a start within v_max still breaks ("" for none): the figures do not call it feasible.
std::string broken_limit(const SymmetryPoint& pt) {
  std::string b;
  if (!pt.travel_ok) b += "actuator travel";
  if (!pt.spring_ok) b += std::string(b.empty() ? "" : ", ") + "spring limit";
  if (!pt.contact_ok) b += std::string(b.empty() ? "" : ", ") + "spring stop";
  return b;
}

// A few feasible starts drawn as curves: the slowest and fastest, lowest and highest apex (distinct ones).
std::vector<const SymmetryPoint*> highlighted(const std::vector<const SymmetryPoint*>& pts) {
  std::vector<const SymmetryPoint*> out;
  if (pts.empty()) return out;
  auto pick = [&](auto better) {
    const SymmetryPoint* best = pts[0];
    for (const auto* pt : pts)
      if (better(pt, best)) best = pt;
    if (std::find(out.begin(), out.end(), best) == out.end()) out.push_back(best);
  };
  pick([](auto* a, auto* b) { return a->xdot + a->y < b->xdot + b->y; });
  pick([](auto* a, auto* b) { return a->xdot + a->y > b->xdot + b->y; });
  pick([](auto* a, auto* b) { return a->xdot - a->y < b->xdot - b->y; });
  pick([](auto* a, auto* b) { return a->xdot - a->y > b->xdot - b->y; });
  return out;
}

std::string start_label(const SymmetryPoint& pt) {
  char b[64];
  std::snprintf(b, sizeof b, "start %.2f m/s, %.3f m", pt.xdot, pt.y);
  const std::string broken = broken_limit(pt);
  return broken.empty() ? b : std::string(b) + ", breaks " + broken;
}

// Envelope of the curves of every start within v_max plus the highlighted starts, in one panel.
// label_starts false: the starts are named in another panel's legend (one legend for them per figure).
void draw_curves(SvgPlot& plot, const std::vector<const SymmetryPoint*>& feas, Member values,
                 const std::string& what, bool label_starts = true) {
  Style band;
  band.color = "#7f7f7f";
  band.opacity = 0.25;
  band.width = 0.5;
  int within = 0;
  for (const auto* pt : feas) within += broken_limit(*pt).empty();
  plot.polygon(envelope(feas, values), band,
               what + " range, " + std::to_string(feas.size()) + " starts within v_max (" + std::to_string(within) +
                   " within every limit)");
  const auto hl = highlighted(feas);
  for (size_t i = 0; i < hl.size(); ++i)
    plot.line(curve(phase(*hl[i]), hl[i]->*values), series_style(i, 1.0), label_starts ? start_label(*hl[i]) : "");
}

Style limit_style(const char* dash = "5,3") {
  Style s;
  s.color = kLimitColor;
  s.dash = dash;
  s.width = 0.8;
  return s;
}

const char* kPhase = "stance phase t / T_stance (TD to take-off)";

}  // namespace

nlohmann::json to_json(const SymmetrySummary& s, const SymmetryGrid& grid) {
  const SymmetryOptions& opt = grid.point;
  nlohmann::json j;
  j["alpha_td_deg"] = grid.alpha_td * 180 / M_PI;
  j["grid"] = {{"n_xdot", grid.n_xdot},
               {"n_y", grid.n_y},
               {"xdot_range_mps", {grid.xdot_lo, grid.xdot_hi}},
               {"y_range_m", {grid.y_lo, grid.y_hi}},
               {"order", "xdot fastest"}};
  j["v_max_mps"] = opt.v_max;
  j["feasible_criterion"] = "status ok and max |L_a'| after the TD jump <= v_max (paper Sec. II-C)";
  j["total"] = s.total;
  j["feasible_count"] = s.feasible_count;
  const bool any = s.any_feasible;
  j["La_min"] = range_or_null(any, s.La_min);
  j["La_max"] = range_or_null(any, s.La_max);
  j["Lk_min"] = range_or_null(any, s.Lk_min);
  j["Lk_max"] = range_or_null(any, s.Lk_max);
  j["La_jump_min"] = range_or_null(any, s.La_jump_min);
  j["La_jump_max"] = range_or_null(any, s.La_jump_max);
  j["feasible_with"] = {{"contact_ok", s.contact_ok_count},
                        {"travel_ok", s.travel_ok_count},
                        {"spring_ok", s.spring_ok_count}};
  nlohmann::json counts = nlohmann::json::object();
  for (const auto& pt : s.points) {
    const std::string k = to_string(pt.status);
    counts[k] = counts.value(k, 0) + 1;
  }
  j["status_counts"] = counts;
  nlohmann::json pts = nlohmann::json::array();
  for (const auto& pt : s.points) pts.push_back(point_json(pt));
  j["points"] = pts;
  return j;
}

std::string symmetry_fig7_svg(const SymmetrySummary& s, const SymmetryOptions& opt, const FigureOptions& fig) {
  // "Feasible" (the paper's criterion, |La'| <= v_max) splits into the starts within every ALSLIP limit and
  // those that still break the actuator travel, the spring limit or the spring stop.
  std::vector<Point2> within, breaks, infeas, failed;
  std::vector<const SymmetryPoint*> feasible;
  for (const auto& pt : s.points) {
    (pt.status != SymmetryStatus::ok ? failed
     : !pt.feasible                  ? infeas
     : broken_limit(pt).empty()      ? within
                                     : breaks)
        .emplace_back(pt.xdot, pt.y);
    if (pt.feasible) feasible.push_back(&pt);
  }
  char vmax[32];
  std::snprintf(vmax, sizeof vmax, "%.3g", opt.v_max);
  SvgPlot a(std::string("Fig. 7a: apex starts, |La'| <= ") + vmax + " m/s", "apex speed xdot [m/s]",
            "apex height y [m]");
  Style f = series_style(0, 2.0), lim = series_style(1, 1.6), slow = series_style(6, 1.4), bad = series_style(4, 1.8);
  lim.marker = Marker::triangle;
  slow.color = "#9a9a9a";
  bad.color = kFailColor;
  a.points(within, f, "within v_max and every limit")
      .points(breaks, lim, "within v_max, breaks a limit (travel, spring)")
      .points(infeas, slow, "too fast (max |La'| > v_max)")
      .points(failed, bad, "no symmetric stance");
  Style hl = series_style(4, 2.8);
  hl.color = "#000000";
  hl.marker = Marker::diamond;
  std::vector<Point2> starts;
  for (const auto* pt : highlighted(feasible)) starts.emplace_back(pt->xdot, pt->y);
  a.points(starts, hl, "starts drawn in Fig. 7b / 8");
  SvgPlot b("Fig. 7b: actuator speed during stance", kPhase, "La' [m/s]");
  draw_curves(b, feasible, &SymmetryPoint::dLa, "La'(t)");
  b.hline(opt.v_max, limit_style(), std::string("+-v_max = ") + vmax + " m/s").hline(-opt.v_max, limit_style());
  return svg_document({a, b}, fig);
}

std::string symmetry_fig8_svg(const SymmetrySummary& s, const Params& p, const FigureOptions& fig) {
  std::vector<const SymmetryPoint*> feasible;
  for (const auto& pt : s.points)
    if (pt.feasible) feasible.push_back(&pt);
  SvgPlot a("Fig. 8a: actuator displacement (first value: the TD jump)", kPhase, "La [m]");
  SvgPlot b("Fig. 8b: spring length", kPhase, "Lk [m]");
  draw_curves(a, feasible, &SymmetryPoint::La, "La(t)");
  draw_curves(b, feasible, &SymmetryPoint::Lk, "Lk(t)", false);
  char travel[64];
  std::snprintf(travel, sizeof travel, "actuator travel %.3g .. %.3g m", p.La_min, p.La_max);
  a.hline(p.La_max, limit_style(), travel).hline(p.La_min, limit_style());
  b.hline(p.Lk_min, limit_style(), "spring limit Lk_min").hline(p.Lk_max(), limit_style("2,2"), "spring stop L0 - L_f");
  return svg_document({a, b}, fig);
}

}  // namespace seahop

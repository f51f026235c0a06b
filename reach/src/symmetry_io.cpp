// JSON and pictures of the enforced-symmetry grid (kept apart from the numerics in symmetry.cpp).
#include <cmath>

#include <nlohmann/json.hpp>

#include "seahop/models/io.h"
#include "seahop/models/svg.h"
#include "seahop/reach/symmetry.h"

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
  j["a_radps"] = val(pt.law.a);
  j["b_radps"] = val(pt.law.b);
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

}  // namespace

nlohmann::json to_json(const SymmetrySummary& s, const SymmetryGrid& grid, const SymmetryOptions& opt) {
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

std::string symmetry_fig7_svg(const SymmetrySummary& s, const SymmetryOptions& opt) {
  std::vector<Point2> feas, infeas, failed;
  for (const auto& pt : s.points)
    (pt.status != SymmetryStatus::ok ? failed : pt.feasible ? feas : infeas).emplace_back(pt.xdot, pt.y);
  SvgPlot a("Fig. 7a: apex starts, feasible for |La'| <= " + std::to_string(opt.v_max).substr(0, 4) + " m/s",
            "apex speed xdot [m/s]", "apex height y [m]");
  a.points(feas, "#1f4fd8", 3.0, "feasible").points(infeas, "#bbbbbb", 2.0, "too fast").points(failed, "#d62728", 2.0,
                                                                                                 "no symmetric stance");
  SvgPlot b("Fig. 7b: actuator speed during stance (feasible starts)", "time since TD [s]", "La' [m/s]");
  bool first = true;
  for (const auto& pt : s.points)
    if (pt.feasible) {
      b.line(curve(pt.t, pt.dLa), "#1f4fd8", 0.6, first ? "La'(t)" : "");
      first = false;
    }
  return svg_document({a, b});
}

std::string symmetry_fig8_svg(const SymmetrySummary& s) {
  SvgPlot a("Fig. 8a: actuator displacement (feasible starts)", "time since TD [s]", "La [m]");
  SvgPlot b("Fig. 8b: spring length (feasible starts)", "time since TD [s]", "Lk [m]");
  bool first = true;
  for (const auto& pt : s.points)
    if (pt.feasible) {
      a.line(curve(pt.t, pt.La), "#1f4fd8", 0.6, first ? "La(t) (first value: the TD jump)" : "");
      b.line(curve(pt.t, pt.Lk), "#2ca02c", 0.6, first ? "Lk(t)" : "");
      first = false;
    }
  return svg_document({a, b});
}

}  // namespace seahop

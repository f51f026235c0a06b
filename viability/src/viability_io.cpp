// What a viability computation writes (viability.h): viability.json, the CSV and the picture.
#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "seahop/base/io.h"
#include "seahop/plot/svg.h"
#include "seahop/viability/viability.h"

namespace seahop::viability {

namespace {

constexpr double kDeg = 180.0 / M_PI;

// A per-node quantity as nested arrays of the grid's shape (first axis first).
template <class F>
nlohmann::json grid_array(const StateGrid& g, F value) {
  nlohmann::json out = nlohmann::json::array();
  for (int i0 = 0; i0 < g.size0(); ++i0) {
    nlohmann::json row = nlohmann::json::array();
    for (int i1 = 0; i1 < g.size1(); ++i1) row.push_back(value(g.node(i0, i1)));
    out.push_back(row);
  }
  return out;
}

struct AxisName {
  const char* name;
  const char* unit;
};
AxisName axis_name(Coords c, int k) {
  if (c == Coords::apex) return k == 0 ? AxisName{"xdot", "m/s"} : AxisName{"y", "m"};
  return k == 0 ? AxisName{"E", "J"} : AxisName{"s", "1"};
}

}  // namespace

nlohmann::json to_json(const ViabilityResult& r) {
  const ViabilityOptions& o = r.options;
  const StateGrid& g = r.grid;
  nlohmann::json j;
  j["status"] = "ok";
  j["coords"] = to_string(o.coords);
  j["axes"] = nlohmann::json::array();
  for (int k = 0; k < 2; ++k) {
    const AxisName n = axis_name(o.coords, k);
    j["axes"].push_back({{"name", n.name}, {"unit", n.unit}, {"values", g.axis(k)}});
  }
  j["edges"] = o.edges == EdgeRule::fail ? "fail" : "clamp";
  nlohmann::json alpha = nlohmann::json::array();
  for (double a : o.alpha_td) alpha.push_back(a * kDeg);
  j["actions"] = {{"alpha_td_deg", alpha}};
  nlohmann::json controls = nlohmann::json::array();
  for (const auto& c : r.controls) controls.push_back({{"t0", c[0]}, {"amp", c[1]}});
  j["motion"] = {{"class", to_string(o.motion)}, {"controls", controls}};
  j["terrain"] = {{"D_m", o.terrain}, {"dh_m", r.dh}, {"sensed", o.sensed}};
  j["failure"] = {{"spring_limit", o.spring_limit}, {"allow_reversal", o.allow_reversal},
                  {"outside_grid", o.edges == EdgeRule::fail ? "failure" : "clamped to the edge"}};
  j["kernel"] = {{"conservative", grid_array(g, [&](int i) { return int(r.conservative.viable[i]); })}};
  if (!r.optimistic.viable.empty())
    j["kernel"]["optimistic"] = grid_array(g, [&](int i) { return int(r.optimistic.viable[i]); });
  j["measure"] = grid_array(g, [&](int i) { return r.measure.empty() ? 0.0 : r.measure[i]; });
  j["counts"] = {{"nodes", g.nodes()},
                 {"conservative", r.conservative.size()},
                 {"optimistic", r.optimistic.viable.empty() ? 0 : r.optimistic.size()}};
  j["area"] = {{"conservative", r.area_conservative},
               {"optimistic", r.area_optimistic},
               {"between", r.area_optimistic - r.area_conservative},
               {"unit", std::string(axis_name(o.coords, 0).unit) + " " + axis_name(o.coords, 1).unit}};
  nlohmann::json policy = nlohmann::json::array();
  for (const PolicyEntry& e : r.policy) {
    nlohmann::json motions = nlohmann::json::array();
    for (const PolicyMotion& m : e.motions) motions.push_back({{"dh", m.dh}, {"t0", m.t0}, {"amp", m.A}});
    policy.push_back({{"state", {g.value(e.node, 0), g.value(e.node, 1)}},
                      {"alpha_td_deg", finite_or_null(e.alpha_td * kDeg)},
                      {"motions", motions}});
  }
  j["policy"] = policy;
  if (o.target) {
    const auto& t = *o.target;
    j["target"] = {{"box", {t[0], t[1], t[2], t[3]}}, {"in_kernel", contains_target(r)}};
    j["capture_steps"] = grid_array(g, [&](int i) { return r.capture.empty() ? -1 : r.capture[i]; });
  }
  j["rounds"] = {{"conservative", r.conservative.rounds}, {"optimistic", r.optimistic.rounds}};
  j["transitions"] = r.transitions;
  j["time_s"] = r.time_s;
  return j;
}

std::string viability_csv(const ViabilityResult& r) {
  const ViabilityOptions& o = r.options;
  const StateGrid& g = r.grid;
  std::string s = std::string(axis_name(o.coords, 0).name) + "," + axis_name(o.coords, 1).name +
                  ",conservative,optimistic,measure,alpha_td_deg,capture_steps\n";
  std::vector<double> angle(g.nodes(), NAN);
  for (const PolicyEntry& e : r.policy) angle[e.node] = e.alpha_td * kDeg;
  char row[256];
  for (int i = 0; i < g.nodes(); ++i) {
    std::snprintf(row, sizeof row, "%.9g,%.9g,%d,%d,%.6g,", g.value(i, 0), g.value(i, 1), r.conservative.viable[i],
                  r.optimistic.viable.empty() ? 0 : r.optimistic.viable[i], r.measure.empty() ? 0.0 : r.measure[i]);
    s += row;
    if (std::isfinite(angle[i])) {
      std::snprintf(row, sizeof row, "%.6g", angle[i]);
      s += row;
    }
    s += "," + (r.capture.empty() ? std::string() : std::to_string(r.capture[i])) + "\n";
  }
  return s;
}

std::string viability_svg(const ViabilityResult& r, const std::string& title) {
  const ViabilityOptions& o = r.options;
  const StateGrid& g = r.grid;
  const AxisName n0 = axis_name(o.coords, 0), n1 = axis_name(o.coords, 1);
  SvgPlot plot(title, std::string(n0.name) + " [" + n0.unit + "]", std::string(n1.name) + " [" + n1.unit + "]");
  // Each node is the rectangle halfway to its neighbours (a slice's axis a unit width).
  auto half = [&](int k, int idx, int side) {
    const std::vector<double>& a = g.axis(k);
    if (a.size() == 1) return a[0] + 0.5 * side;
    const int nb = std::min<int>(std::max(idx + side, 0), static_cast<int>(a.size()) - 1);
    return nb == idx ? a[idx] : 0.5 * (a[idx] + a[nb]);
  };
  auto rect = [&](int i) {
    const int i0 = g.index0(i), i1 = g.index1(i);
    const double x0 = half(0, i0, -1), x1 = half(0, i0, +1), y0 = half(1, i1, -1), y1 = half(1, i1, +1);
    return std::vector<Point2>{{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
  };
  const std::string kColor = "#0072b2";
  bool first_opt = true, first_cons = true;
  for (int i = 0; i < g.nodes(); ++i) {
    const bool cons = r.conservative.viable[i] != 0;
    const bool opt = !r.optimistic.viable.empty() && r.optimistic.viable[i] != 0;
    if (cons) {
      // Shade: the fraction of angles that keep the node viable, from light (few) to dark (all).
      Style s{kColor, "", 0.0, 0.25 + 0.75 * (r.measure.empty() ? 1.0 : r.measure[i]), Marker::square};
      plot.polygon(rect(i), s, first_cons ? "kernel (shade: fraction of viable angles)" : "");
      first_cons = false;
    } else if (opt) {
      Style s{"#999999", "", 0.0, 0.35, Marker::square};
      plot.polygon(rect(i), s, first_opt ? "optimistic kernel only" : "");
      first_opt = false;
    }
  }
  // Capture basins: the outline of {steps <= k} for a few k, as the edges between nodes in and out.
  if (!r.capture.empty()) {
    int kmax = 0;
    for (int c : r.capture) kmax = std::max(kmax, c);
    std::vector<int> levels;
    for (int k : {1, 2, 3, 5, 10, 20})
      if (k <= kmax) levels.push_back(k);
    for (size_t l = 0; l < levels.size(); ++l) {
      const int k = levels[l];
      auto in = [&](int i0, int i1) {
        if (i0 < 0 || i1 < 0 || i0 >= g.size0() || i1 >= g.size1()) return false;
        const int c = r.capture[g.node(i0, i1)];
        return c >= 0 && c <= k;
      };
      std::vector<Point2> seg;
      const double nan = std::nan("");
      for (int i0 = 0; i0 < g.size0(); ++i0)
        for (int i1 = 0; i1 < g.size1(); ++i1) {
          if (!in(i0, i1)) continue;
          const double x0 = half(0, i0, -1), x1 = half(0, i0, +1), y0 = half(1, i1, -1), y1 = half(1, i1, +1);
          if (!in(i0 - 1, i1)) seg.insert(seg.end(), {{x0, y0}, {x0, y1}, {nan, nan}});
          if (!in(i0 + 1, i1)) seg.insert(seg.end(), {{x1, y0}, {x1, y1}, {nan, nan}});
          if (!in(i0, i1 - 1)) seg.insert(seg.end(), {{x0, y0}, {x1, y0}, {nan, nan}});
          if (!in(i0, i1 + 1)) seg.insert(seg.end(), {{x0, y1}, {x1, y1}, {nan, nan}});
        }
      Style s = series_style(l + 1, 1.4);
      plot.line(seg, s, "captured in " + std::to_string(k) + (k == 1 ? " step" : " steps"));
    }
  }
  if (o.target) {
    const auto& t = *o.target;
    const double x0 = t[0], x1 = t[1], y0 = t[2], y1 = t[3];
    if (x0 == x1 && y0 == y1) {
      Style s{"#d55e00", "", 5.0, 1.0, Marker::diamond};
      plot.points({{x0, y0}}, s, "target");
    } else {
      plot.line({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}, {x0, y0}}, "#d55e00", 2.0, "target");
    }
  }
  if (first_cons) plot.note("kernel: empty");
  return plot.render(820, 620);
}

}  // namespace seahop::viability

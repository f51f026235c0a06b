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
    nlohmann::json viable = nlohmann::json::array();
    for (size_t a = 0; a < e.viable.size(); ++a)
      if (e.viable[a]) viable.push_back(o.alpha_td[a] * kDeg);
    policy.push_back({{"state", {g.value(e.node, 0), g.value(e.node, 1)}},
                      {"alpha_td_deg", finite_or_null(e.alpha_td * kDeg)},
                      {"viable_alpha_deg", viable},
                      {"motions", motions}});
  }
  j["policy"] = policy;
  if (o.target) {
    const auto& t = *o.target;
    int capture_size = 0;
    for (auto c : r.capture_nodes) capture_size += c;
    j["target"] = {{"box", {t[0], t[1], t[2], t[3]}}, {"in_kernel", contains_target(r)},
                   {"capture_nodes", capture_size}, {"capture_cells", o.capture_cells}};
    j["capture_steps"] = grid_array(g, [&](int i) { return r.capture.empty() ? -1 : r.capture[i]; });
  }
  j["verification"] = {{"dh_factor", r.verification.factor},
                       {"dh_values", r.verification.dh_values},
                       {"removed_states", r.verification.removed},
                       {"kernels_recomputed", r.verification.iterations},
                       {"transitions", r.verification.transitions},
                       {"rule", "every kernel state's policy angle keeps it in the kernel at every dh of the finer grid; "
                                "a state that fails is removed and the kernel computed again"}};
  j["integrator_rtol"] = o.step.rtol;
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

std::string viability_svg(const ViabilityResult& r, const std::string& title, const FigureOptions& fig) {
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
  double top = 0;
  for (double m : r.measure) top = std::max(top, m);
  bool first_opt = true, first_cons = true;
  for (int i = 0; i < g.nodes(); ++i) {
    const bool cons = r.conservative.viable[i] != 0;
    const bool opt = !r.optimistic.viable.empty() && r.optimistic.viable[i] != 0;
    if (cons) {
      // Shade: the fraction of angles that keep the node viable, light for few, darkest for the most any node has.
      const double share = r.measure.empty() || top <= 0 ? 1.0 : r.measure[i] / top;
      Style s{kColor, "", 0.0, 0.15 + 0.85 * share, Marker::square};
      char label[96];
      std::snprintf(label, sizeof label, "kernel (darker: more viable angles, darkest %.0f %%)", 100 * top);
      plot.polygon(rect(i), s, first_cons ? label : "");
      first_cons = false;
    } else if (opt) {
      Style s{"#999999", "", 0.0, 0.35, Marker::square};
      plot.polygon(rect(i), s, first_opt ? "optimistic kernel only" : "");
      first_opt = false;
    }
  }
  auto mark_target = [&](SvgPlot& pl) {
    if (!o.target) return;
    const auto& t = *o.target;
    const double x0 = t[0], x1 = t[1], y0 = t[2], y1 = t[3];
    if (x0 == x1 && y0 == y1) {
      Style s{"#d55e00", "", 3.0, 1.0, Marker::diamond};
      pl.points({{x0, y0}}, s, "target");
    } else {
      pl.line({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}, {x0, y0}}, "#d55e00", 1.2, "target");
    }
  };
  mark_target(plot);
  if (first_cons) plot.note("kernel: empty");
  if (r.capture.empty()) return plot.render(fig, 0.75);
  // Capture basins: each kernel node coloured by the fewest steps that bring it to the target's nodes
  // for every sequence of ground changes.
  SvgPlot basins("Capture basins of the target (fewest steps, every dh sequence)",
                 std::string(n0.name) + " [" + n0.unit + "]", std::string(n1.name) + " [" + n1.unit + "]");
  const int kCats = 5;  // 0 (target), 1, 2, 3, 4 or more
  std::vector<bool> labelled(kCats + 1, false);
  for (int i = 0; i < g.nodes(); ++i) {
    if (!r.conservative.viable[i]) continue;
    const int steps = r.capture[i];
    const int cat = steps < 0 ? kCats : std::min(steps, kCats - 1);
    Style s = series_style(static_cast<size_t>(cat));
    s.width = 0;
    s.opacity = steps < 0 ? 0.15 : 0.75;
    if (steps < 0) s.color = "#999999";
    std::string label;
    if (!labelled[cat]) {
      labelled[cat] = true;
      label = steps < 0 ? "not captured" : cat == 0 ? "target nodes" : cat == kCats - 1 ? "4 or more steps"
                                                    : std::to_string(cat) + (cat == 1 ? " step" : " steps");
    }
    basins.polygon(rect(i), s, label);
  }
  mark_target(basins);
  return svg_document({plot, basins}, fig, 0.68);
}

}  // namespace seahop::viability

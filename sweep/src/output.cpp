// The sweep's files: sweep.csv (one row per design), sweep.json (spec, parameters, per-design records) and
// the pictures (heat maps for two varied keys, line plots for one).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "seahop/base/io.h"
#include "seahop/plot/svg.h"
#include "seahop/sweep/sweep.h"

#ifndef SEAHOP_VERSION
#define SEAHOP_VERSION "unknown"
#endif

namespace seahop {
namespace {

// A metric's value for one column of one result; NaN when it has none (failed).
double value_of(const SweepResult& r, const std::string& metric, const std::string& column) {
  for (const MetricResult& m : r.metrics)
    if (m.name == metric)
      for (size_t i = 0; i < m.columns.size(); ++i)
        if (m.columns[i] == column && m.values[i].is_number()) return m.values[i].get<double>();
  return NAN;
}

std::string cell(double v) { return std::isfinite(v) ? shortest_number(v) : ""; }

// Perceptually ordered colours (viridis stops), t in [0, 1].
std::string colour(double t) {
  static const double stops[5][3] = {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}};
  t = std::clamp(t, 0.0, 1.0) * 4;
  const int i = std::min(3, static_cast<int>(t));
  const double f = t - i;
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", static_cast<int>(stops[i][0] + f * (stops[i + 1][0] - stops[i][0])),
                static_cast<int>(stops[i][1] + f * (stops[i + 1][1] - stops[i][1])),
                static_cast<int>(stops[i][2] + f * (stops[i + 1][2] - stops[i][2])));
  return buf;
}

// Cell edges around sorted distinct values (midpoints; geometric on a log axis).
std::vector<double> edges(const std::vector<double>& v, bool log) {
  std::vector<double> e(v.size() + 1);
  auto mid = [&](double a, double b) { return log ? std::sqrt(a * b) : 0.5 * (a + b); };
  if (v.size() == 1) {
    e[0] = log ? v[0] / 1.5 : v[0] - (v[0] == 0 ? 0.5 : 0.1 * std::fabs(v[0]));
    e[1] = log ? v[0] * 1.5 : v[0] + (v[0] == 0 ? 0.5 : 0.1 * std::fabs(v[0]));
    return e;
  }
  for (size_t i = 1; i < v.size(); ++i) e[i] = mid(v[i - 1], v[i]);
  e[0] = log ? v[0] * v[0] / e[1] : 2 * v[0] - e[1];
  e.back() = log ? v.back() * v.back() / e[v.size() - 1] : 2 * v.back() - e[v.size() - 1];
  return e;
}

std::vector<double> sorted_distinct(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

size_t position(const std::vector<double>& sorted, double v) {
  return std::lower_bound(sorted.begin(), sorted.end(), v) - sorted.begin();
}

// Axis label of a varied key, with its unit.
std::string key_label(const std::string& key) {
  std::string unit = key == "apex_xdot" ? "m/s" : key == "apex_y" ? "m" : key == "alpha_td" ? "deg" : param_unit(key);
  return unit.empty() ? key : key + " [" + unit + "]";
}

// A metric column with its unit (docs/sweep.md lists them).
std::string column_label(const std::string& c) {
  auto starts = [&](const char* p) { return c.rfind(p, 0) == 0; };
  const char* unit = starts("neutral_alpha_td")                                          ? "deg"
                     : starts("family_area.") || c == "ocp_area.area" || c == "ocp_area.area_sweep" ? "m^2/s"
                     : c == "ocp_area.max_error_estimate"                                ? "m, m/s"
                     : c == "min_precompression_passive" || starts("deadbeat_dh.") ||
                               c == "passive_bottoms_out.min_spring_length"
                         ? "m"
                         : "";
  return *unit ? c + " [" + unit + "]" : c;
}

// A colour-key value: three significant digits.
std::string key_value(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

struct Picture {
  std::string file;
  std::vector<SvgPlot> panels;
};

// Heat map of the designs whose keys other than a, b are at their first value.
SvgPlot heat_map(const SweepSpec& s, const std::vector<SweepDesign>& designs, const std::vector<SweepResult>& results,
                 const std::string& metric, const std::string& column, size_t a, size_t b, const std::string& fixed) {
  const SweepAxis &A = s.axes[a], &B = s.axes[b];
  SvgPlot plot(column_label(column) + (fixed.empty() ? "" : " (" + fixed + ")"), key_label(A.key), key_label(B.key));
  plot.log_x(A.log_scale).log_y(B.log_scale);
  const auto xs = sorted_distinct(A.values), ys = sorted_distinct(B.values);
  const auto ex = edges(xs, A.log_scale), ey = edges(ys, B.log_scale);
  std::vector<std::pair<const SweepDesign*, double>> cells;
  double lo = INFINITY, hi = -INFINITY;
  for (const SweepDesign& d : designs) {
    bool at_first = true;
    for (size_t k = 0; k < s.axes.size(); ++k)
      if (k != a && k != b && d.values[k] != s.axes[k].values.front()) at_first = false;
    if (!at_first) continue;
    const double v = results[d.index].index >= 0 ? value_of(results[d.index], metric, column) : NAN;
    cells.push_back({&d, v});
    if (std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  }
  bool any_failed = false;
  for (const auto& [d, v] : cells) {
    const size_t i = position(xs, d->values[a]), j = position(ys, d->values[b]);
    const double x0 = ex[i], x1 = ex[i + 1], y0 = ey[j], y1 = ey[j + 1];
    const bool ok = std::isfinite(v);
    any_failed |= !ok;
    const std::string c = ok ? colour(hi > lo ? (v - lo) / (hi - lo) : 0.5) : "#bbbbbb";
    plot.polygon({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}}, c, 1.0);
  }
  // Colour key: swatches (zero-size polygons at a cell corner) in the legend, which goes below the map
  // (the cells leave no free corner).
  const Point2 corner{ex.front(), ey.front()};
  if (std::isfinite(lo) && hi == lo)
    plot.polygon({corner, corner, corner}, colour(0.5), 1.0, key_value(lo));  // one value: one swatch
  else if (std::isfinite(lo))
    for (int q = 4; q >= 0; --q) {
      const double v = lo + (hi - lo) * q / 4.0;
      plot.polygon({corner, corner, corner}, colour(q / 4.0), 1.0, key_value(v));
    }
  if (any_failed) plot.polygon({corner, corner, corner}, "#bbbbbb", 1.0, "failed (see status)");
  return plot;
}

SvgPlot line_plot(const SweepSpec& s, const std::vector<SweepDesign>& designs, const std::vector<SweepResult>& results,
                  const std::string& metric, const std::string& column) {
  const SweepAxis& A = s.axes[0];
  std::string note;
  if (s.zip && s.axes.size() > 1) {
    note = " (zip: ";
    for (size_t k = 1; k < s.axes.size(); ++k) note += (k > 1 ? ", " : "") + s.axes[k].key;
    note += " vary with " + A.key + ")";
  }
  SvgPlot plot(column_label(column) + note, key_label(A.key), column_label(column));
  plot.log_x(A.log_scale);
  std::vector<Point2> ok, failed;
  double lo = INFINITY;
  for (const SweepDesign& d : designs) {
    const double v = results[d.index].index >= 0 ? value_of(results[d.index], metric, column) : NAN;
    if (std::isfinite(v)) ok.push_back({d.values[0], v}), lo = std::min(lo, v);
  }
  for (const SweepDesign& d : designs) {
    const double v = results[d.index].index >= 0 ? value_of(results[d.index], metric, column) : NAN;
    if (!std::isfinite(v)) failed.push_back({d.values[0], std::isfinite(lo) ? lo : 0.0});
  }
  std::sort(ok.begin(), ok.end());
  // The designs' values are named by the title and the y axis; only failed designs need a legend entry.
  plot.line(ok, "#1f4fd8", 1.0).points(ok, "#1f4fd8", 1.8);
  if (!failed.empty()) plot.points(failed, "#999999", 2.2, "failed (see status)");
  return plot;
}

}  // namespace

std::string sweep_csv(const SweepSpec& spec, const std::vector<SweepDesign>& designs,
                      const std::vector<SweepResult>& results, bool time_column) {
  std::ostringstream o;
  std::vector<std::pair<std::string, std::string>> cols;  // (metric, column)
  for (const auto& m : spec.metrics)
    for (const auto& c : m->columns()) cols.push_back({m->name(), c});
  for (const auto& a : spec.axes) o << a.key << ",";
  for (const auto& c : cols) o << c.second << ",";
  o << "status" << (time_column ? ",time_s" : "") << "\n";
  for (const SweepDesign& d : designs) {
    const SweepResult& r = results[d.index];
    for (double v : d.values) o << shortest_number(v) << ",";
    for (const auto& c : cols) o << cell(value_of(r, c.first, c.second)) << ",";
    o << (r.index >= 0 ? r.status : "not_run");
    if (time_column) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.3f", r.time_s);
      o << "," << buf;
    }
    o << "\n";
  }
  return o.str();
}

nlohmann::json sweep_json(const SweepSpec& spec, const std::vector<SweepDesign>& designs,
                          const std::vector<SweepResult>& results) {
  nlohmann::json j;
  j["seahop_version"] = SEAHOP_VERSION;
  j["spec_file"] = spec.file;
  j["spec"] = spec.source;
  j["combine"] = spec.zip ? "zip" : "product";
  nlohmann::json metrics = nlohmann::json::object();
  for (const auto& m : spec.metrics) metrics[m->name()] = {{"columns", m->columns()}, {"options", m->options_json()}};
  j["metrics"] = metrics;
  nlohmann::json axes = nlohmann::json::array();
  for (const auto& a : spec.axes) axes.push_back({{"key", a.key}, {"values", a.values}, {"scale", a.log_scale ? "log" : "linear"}});
  j["vary"] = axes;
  nlohmann::json ds = nlohmann::json::array();
  for (const SweepDesign& d : designs) {
    const SweepResult& r = results[d.index];
    nlohmann::json rec = r.index >= 0 ? to_json(r) : nlohmann::json{{"index", d.index}, {"status", "not_run"}};
    nlohmann::json keys = nlohmann::json::object();
    for (size_t k = 0; k < spec.axes.size(); ++k) keys[spec.axes[k].key] = d.values[k];
    rec["keys"] = keys;
    rec["parameters"] = to_json(d.p);
    rec["apex_in"] = {{"xdot", d.xdot}, {"y", d.y}};
    rec["alpha_td"] = d.alpha_neutral ? nlohmann::json("neutral") : nlohmann::json(d.alpha_td_deg);
    ds.push_back(rec);
  }
  j["designs"] = ds;
  return j;
}

std::vector<std::pair<std::string, std::string>> sweep_pictures(const SweepSpec& spec,
                                                                const std::vector<SweepDesign>& designs,
                                                                const std::vector<SweepResult>& results,
                                                                const FigureOptions& fig) {
  std::vector<std::pair<std::string, std::string>> out;
  const size_t n = spec.axes.size();
  for (const auto& m : spec.metrics) {
    const auto cols = m->columns();
    if (spec.zip || n == 1) {
      std::vector<SvgPlot> panels;
      for (const auto& c : cols) panels.push_back(line_plot(spec, designs, results, m->name(), c));
      out.push_back({"sweep_" + m->name() + ".svg", svg_document(panels, fig, 0.55)});
      continue;
    }
    for (size_t a = 0; a < n; ++a)
      for (size_t b = a + 1; b < n; ++b) {
        std::string fixed;
        for (size_t k = 0; k < n; ++k)
          if (k != a && k != b)
            fixed += (fixed.empty() ? "others at their first value: " : ", ") + spec.axes[k].key + " = " +
                     shortest_number(spec.axes[k].values.front());
        std::vector<SvgPlot> panels;
        for (const auto& c : cols) panels.push_back(heat_map(spec, designs, results, m->name(), c, a, b, fixed));
        const std::string name = n == 2 ? "sweep_" + m->name() + ".svg"
                                        : "sweep_" + m->name() + "_" + spec.axes[a].key + "_" + spec.axes[b].key + ".svg";
        out.push_back({name, svg_document(panels, fig, 0.7)});
      }
  }
  return out;
}

}  // namespace seahop

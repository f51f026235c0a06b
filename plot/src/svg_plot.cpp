// SvgPlot: the series a panel holds, their axis ranges and the drawing of one panel (region fills, then
// lines, points and markers, then the frame, the legend and the caption). Coordinates are points.
#include "seahop/plot/svg_plot.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "svg_shared.h"

namespace seahop {

using svg::dash_attr;
using svg::esc;
using svg::kInf;
using svg::marker_svg;
using svg::px;
using svg::tint;

SvgPlot::SvgPlot(std::string title, std::string x_label, std::string y_label)
    : title_(std::move(title)), x_label_(std::move(x_label)), y_label_(std::move(y_label)) {}

SvgPlot& SvgPlot::polygon(const std::vector<Point2>& pts, const std::string& color, double fill_opacity,
                          const std::string& label, bool dashed) {
  Style s;
  s.color = color;
  s.opacity = fill_opacity;
  s.width = 1.2;
  if (dashed) s.dash = "6,4";
  return polygon(pts, s, label);
}
SvgPlot& SvgPlot::polygon(const std::vector<Point2>& pts, const Style& s, const std::string& label) {
  series_.push_back({Series::Polygon, pts, s, label});
  return *this;
}
SvgPlot& SvgPlot::line(const std::vector<Point2>& pts, const std::string& color, double width,
                       const std::string& label, bool dashed) {
  Style s;
  s.color = color;
  s.width = width;
  if (dashed) s.dash = "6,4";
  return line(pts, s, label);
}
SvgPlot& SvgPlot::line(const std::vector<Point2>& pts, const Style& s, const std::string& label) {
  series_.push_back({Series::Line, pts, s, label});
  return *this;
}
SvgPlot& SvgPlot::points(const std::vector<Point2>& pts, const std::string& color, double radius,
                         const std::string& label) {
  Style s;
  s.color = color;
  s.width = radius;
  s.opacity = 0.8;
  return points(pts, s, label);
}
SvgPlot& SvgPlot::points(const std::vector<Point2>& pts, const Style& s, const std::string& label) {
  series_.push_back({Series::Points, pts, s, label});
  return *this;
}
SvgPlot& SvgPlot::x_markers(const std::vector<double>& xs, const Style& s, const std::string& label) {
  std::vector<Point2> pts;
  for (double x : xs) pts.emplace_back(x, std::nan(""));
  series_.push_back({Series::XMarkers, pts, s, label});
  return *this;
}
SvgPlot& SvgPlot::hline(double y, const Style& s, const std::string& label) {
  series_.push_back({Series::HLine, {{std::nan(""), y}}, s, label});
  return *this;
}
SvgPlot& SvgPlot::vline(double x, const Style& s, const std::string& label) {
  series_.push_back({Series::VLine, {{x, std::nan("")}}, s, label});
  return *this;
}
SvgPlot& SvgPlot::note(const std::string& text) {
  series_.push_back({Series::Note, {}, Style{}, text});
  return *this;
}
SvgPlot& SvgPlot::caption(std::vector<std::string> lines) {
  caption_ = std::move(lines);
  return *this;
}
SvgPlot& SvgPlot::fills_in_order(bool on) {
  fills_in_order_ = on;
  return *this;
}
SvgPlot& SvgPlot::show_x_label(bool on) {
  show_x_label_ = on;
  return *this;
}
SvgPlot& SvgPlot::log_x(bool on) {
  log_x_ = on;
  return *this;
}
SvgPlot& SvgPlot::log_y(bool on) {
  log_y_ = on;
  return *this;
}
SvgPlot& SvgPlot::x_range(double lo, double hi) {
  fixed_x_ = true;
  x_lo_ = lo;
  x_hi_ = hi;
  return *this;
}

std::vector<bool> SvgPlot::off_axis() const {
  auto tx = [&](double v) { return log_x_ ? (v > 0 ? std::log10(v) : std::nan("")) : v; };
  auto ty = [&](double v) { return log_y_ ? (v > 0 ? std::log10(v) : std::nan("")) : v; };
  double x0 = kInf, x1 = -kInf, y0 = kInf, y1 = -kInf;
  for (const auto& s : series_) {
    if (s.kind == Series::HLine || s.kind == Series::VLine || s.kind == Series::Note) continue;
    for (const auto& p : s.pts) {
      const double X = tx(p.first), Y = ty(p.second);
      if (std::isfinite(X) && (std::isfinite(Y) || s.kind == Series::XMarkers)) x0 = std::min(x0, X), x1 = std::max(x1, X);
      if (std::isfinite(X) && std::isfinite(Y)) y0 = std::min(y0, Y), y1 = std::max(y1, Y);
    }
  }
  if (fixed_x_) x0 = tx(x_lo_), x1 = tx(x_hi_);
  // A line more than a quarter of the data's span beyond the data would squeeze the data into a corner.
  auto far = [](double v, double lo, double hi) {
    return lo <= hi && (v < lo - 0.25 * (hi - lo) || v > hi + 0.25 * (hi - lo));
  };
  std::vector<bool> off(series_.size(), false);
  for (size_t i = 0; i < series_.size(); ++i) {
    const Series& s = series_[i];
    if (s.kind == Series::HLine) off[i] = far(ty(s.pts[0].second), y0, y1);
    if (s.kind == Series::VLine) off[i] = far(tx(s.pts[0].first), x0, x1);
  }
  return off;
}

std::pair<double, double> SvgPlot::data_x_range() const {
  double lo = kInf, hi = -kInf;
  const std::vector<bool> off = off_axis();
  for (size_t i = 0; i < series_.size(); ++i) {
    const Series& s = series_[i];
    if (off[i]) continue;
    for (const auto& p : s.pts)
      if (std::isfinite(p.first) && (std::isfinite(p.second) || s.kind == Series::XMarkers || s.kind == Series::VLine) &&
          (!log_x_ || p.first > 0))
        lo = std::min(lo, p.first), hi = std::max(hi, p.first);
  }
  if (fixed_x_) lo = x_lo_, hi = x_hi_;
  return {lo, hi};
}

std::string SvgPlot::render(double width, double height) const {
  svg::reset_clip_ids();
  double used = height;
  const std::string panel = render_panel(width, height, 0, &used);
  return svg::svg_root(width, used) + panel + "</svg>\n";
}

std::string SvgPlot::render(const FigureOptions& f, double aspect) const {
  return render(f.width_pt(), aspect * f.width_pt());
}

std::vector<std::string> SvgPlot::title_lines(double width) const {
  return title_.empty() ? std::vector<std::string>{} : svg::wrap_text(title_, svg::kTitleFont, width - 8);
}

svg::Axes SvgPlot::axes(double width, double height, double min_left) const {
  auto tx = [&](double v) { return log_x_ ? (v > 0 ? std::log10(v) : std::nan("")) : v; };
  auto ty = [&](double v) { return log_y_ ? (v > 0 ? std::log10(v) : std::nan("")) : v; };
  // Axis ranges in transformed units over everything that is drawn at a data position.
  double x0 = kInf, x1 = -kInf, y0 = kInf, y1 = -kInf;
  const std::vector<bool> off = off_axis();
  for (size_t i = 0; i < series_.size(); ++i) {
    const Series& s = series_[i];
    if (off[i]) continue;
    for (const auto& p : s.pts) {
      const double X = tx(p.first), Y = ty(p.second);
      const bool use_x = std::isfinite(X) && (std::isfinite(Y) || s.kind == Series::XMarkers || s.kind == Series::VLine);
      const bool use_y = std::isfinite(Y) && (std::isfinite(X) || s.kind == Series::HLine);
      if (use_x) x0 = std::min(x0, X), x1 = std::max(x1, X);
      if (use_y) y0 = std::min(y0, Y), y1 = std::max(y1, Y);
    }
  }
  if (fixed_x_) x0 = tx(x_lo_), x1 = tx(x_hi_);
  const double top = 4 + title_lines(width).size() * (svg::kTitleFont + 2) + 3;
  return svg::make_axes(x0, x1, y0, y1, !fixed_x_ && !log_x_, log_x_, log_y_, width, height, top,
                        show_x_label_ ? x_label_ : "", y_label_, min_left);
}

double SvgPlot::left_margin(double width, double height) const { return axes(width, height, 0).ml; }

namespace {

// Points every `step` [pt] along a segment, for the legend's placement (a sparse curve still keeps the
// legend off itself).
void along(std::vector<Point2>* out, const Point2& a, const Point2& b, double step = 1) {
  const int n = std::max(1, int(std::hypot(b.first - a.first, b.second - a.second) / step));
  for (int k = 0; k < n; ++k)
    out->emplace_back(a.first + (b.first - a.first) * k / n, a.second + (b.second - a.second) * k / n);
  out->push_back(b);
}

}  // namespace

std::string SvgPlot::render_panel(double width, double height, double min_left, double* used_height) const {
  auto tx = [&](double v) { return log_x_ ? (v > 0 ? std::log10(v) : std::nan("")) : v; };
  auto ty = [&](double v) { return log_y_ ? (v > 0 ? std::log10(v) : std::nan("")) : v; };
  const svg::Axes a = axes(width, height, min_left);
  const double ml = a.ml, mt = a.mt, W = a.W, H = a.H;
  auto SX = [&](double X) { return a.sx(X); };
  auto SY = [&](double Y) { return a.sy(Y); };

  std::ostringstream o;
  // The title in lines, the whole of it in the group's data-title (a program finds it unbroken).
  const auto title = title_lines(width);
  if (!title.empty()) o << "<g class=\"title\" data-title=\"" << esc(title_) << "\">\n";
  for (size_t i = 0; i < title.size(); ++i)
    o << "<text x=\"" << px(width / 2) << "\" y=\"" << px(4 + (i + 1) * (svg::kTitleFont + 2) - 2)
      << "\" text-anchor=\"middle\" font-size=\"" << px(svg::kTitleFont) << "\">" << esc(title[i]) << "</text>\n";
  if (!title.empty()) o << "</g>\n";
  svg::write_axes(o, a);

  // Data, clipped to the frame. Positions of everything drawn are kept for the legend placement.
  const std::string clip = svg::next_clip_id();
  o << "<clipPath id=\"" << clip << "\"><rect x=\"" << px(ml) << "\" y=\"" << px(mt) << "\" width=\"" << px(W)
    << "\" height=\"" << px(H) << "\"/></clipPath>\n<g class=\"data\" clip-path=\"url(#" << clip << ")\">\n";
  std::vector<Point2> drawn;
  std::vector<std::vector<Point2>> fill_shapes;
  // Region fills first, as opaque tints (the colour mixed with white by the fill opacity), largest area
  // first: where regions overlap the smaller one's tint shows, never a mix of two colours (translucent fills
  // over each other turn muddy). Every outline is drawn afterwards, on top of all fills.
  struct Fill {
    double area;
    std::string points, tint;
  };
  std::vector<Fill> fills;
  for (const auto& s : series_) {
    if (s.kind != Series::Polygon || !(s.style.opacity > 0)) continue;
    std::ostringstream path;
    std::vector<Point2> px_pts;
    for (const auto& p : s.pts) {
      const double X = SX(tx(p.first)), Y = SY(ty(p.second));
      if (!std::isfinite(X) || !std::isfinite(Y)) continue;
      px_pts.emplace_back(X, Y);
      path << px(X) << "," << px(Y) << " ";
    }
    double area = 0;
    for (size_t i = 0; i < px_pts.size(); ++i) {
      const auto& a1 = px_pts[i];
      const auto& a2 = px_pts[(i + 1) % px_pts.size()];
      area += a1.first * a2.second - a2.first * a1.second;
    }
    if (px_pts.size() >= 3) {
      fills.push_back({std::fabs(area) / 2, path.str(), tint(s.style.color, s.style.opacity)});
      fill_shapes.push_back(px_pts);
    }
  }
  if (!fills_in_order_)
    std::stable_sort(fills.begin(), fills.end(), [](const Fill& a, const Fill& b) { return a.area > b.area; });
  if (!fills.empty()) {
    o << "<g class=\"fills\">\n";
    for (const Fill& f : fills) o << "<polygon points=\"" << f.points << "\" fill=\"" << f.tint << "\" stroke=\"none\"/>\n";
    o << "</g>\n";
  }
  // A reference line beyond the axis is not drawn; its label says so.
  const std::vector<bool> off = off_axis();
  std::vector<std::string> labels;
  for (size_t i = 0; i < series_.size(); ++i) {
    const Series& s = series_[i];
    labels.push_back(s.label.empty() || !off[i] ? s.label
                     : s.label + (s.kind == Series::HLine ? " (beyond the y axis)" : " (beyond the x axis)"));
  }
  for (size_t si = 0; si < series_.size(); ++si) {
    const Series& s = series_[si];
    const Style& st = s.style;
    // Each labelled series in its own group, so a test can match legend entries to series.
    if (!s.label.empty()) o << "<g class=\"series\" data-label=\"" << esc(labels[si]) << "\">\n";
    struct CloseGroup {
      std::ostringstream& o;
      bool on;
      ~CloseGroup() {
        if (on) o << "</g>\n";
      }
    } close_group{o, !s.label.empty()};
    if (s.kind == Series::Note || off[si]) continue;
    if (s.kind == Series::HLine || s.kind == Series::VLine) {
      const bool h = s.kind == Series::HLine;
      const double v = h ? SY(ty(s.pts[0].second)) : SX(tx(s.pts[0].first));
      if (!std::isfinite(v)) continue;
      o << "<line class=\"" << (h ? "ref-h" : "ref-v") << "\" x1=\"" << px(h ? ml : v) << "\" y1=\"" << px(h ? v : mt)
        << "\" x2=\"" << px(h ? ml + W : v) << "\" y2=\"" << px(h ? v : mt + H) << "\" stroke=\"" << st.color
        << "\" stroke-width=\"" << px(st.width) << "\"" << dash_attr(st) << "/>\n";
      along(&drawn, {h ? ml : v, h ? v : mt}, {h ? ml + W : v, h ? v : mt + H});
      continue;
    }
    if (s.kind == Series::XMarkers) {
      o << "<g class=\"x-markers\">";
      for (const auto& p : s.pts) {
        const double X = SX(tx(p.first));
        if (!std::isfinite(X)) continue;
        o << marker_svg(st.marker, X, mt + H - st.width - 2, st.width, st.color, st.opacity) << "\n";
        drawn.emplace_back(X, mt + H - st.width - 2);
      }
      o << "</g>\n";
      continue;
    }
    // Runs of finite points (a gap at every NaN).
    std::vector<std::vector<Point2>> runs(1);
    for (const auto& p : s.pts) {
      const double X = SX(tx(p.first)), Y = SY(ty(p.second));
      if (std::isfinite(X) && std::isfinite(Y)) {
        runs.back().emplace_back(X, Y);
      } else if (!runs.back().empty()) {
        runs.emplace_back();
      }
    }
    for (const auto& run : runs) {
      if (run.empty()) continue;
      if (s.kind == Series::Points) {
        for (const auto& q : run) {
          o << marker_svg(st.marker, q.first, q.second, st.width, st.color, st.opacity) << "\n";
          for (double dx : {-1.0, 0.0, 1.0})
            for (double dy : {-1.0, 0.0, 1.0}) drawn.emplace_back(q.first + dx * st.width, q.second + dy * st.width);
        }
        continue;
      }
      for (size_t i = 0; i + 1 < run.size(); ++i) along(&drawn, run[i], run[i + 1]);
      if (s.kind == Series::Polygon && run.size() > 2) along(&drawn, run.back(), run.front());
      drawn.push_back(run.front());
      std::ostringstream path;
      for (const auto& q : run) path << px(q.first) << "," << px(q.second) << " ";
      if (s.kind == Series::Polygon)  // the outline (its fill is in the fills layer)
        o << "<polygon points=\"" << path.str() << "\" fill=\"none\" stroke=\"" << st.color << "\" stroke-width=\""
          << px(st.width) << "\"" << dash_attr(st) << "/>\n";
      else
        o << "<polyline points=\"" << path.str() << "\" fill=\"none\" stroke=\"" << st.color << "\" stroke-width=\""
          << px(st.width) << "\" stroke-opacity=\"" << st.opacity << "\" stroke-linejoin=\"round\"" << dash_attr(st)
          << "/>\n";
    }
  }
  o << "</g>\n<rect class=\"frame\" x=\"" << px(ml) << "\" y=\"" << px(mt) << "\" width=\"" << px(W) << "\" height=\""
    << px(H) << "\" fill=\"none\" stroke=\"black\" stroke-width=\"0.6\" data-x-label=\"" << esc(x_label_) << "\"/>\n";

  // The legend, then the caption, each where it hides nothing (else below the panel).
  svg::BoxPlacer placer(a, width, height, drawn, fill_shapes);
  std::vector<svg::LegendEntry> entries;
  auto swatch = [](Series::Kind k) {
    switch (k) {
      case Series::Polygon: return svg::Swatch::fill;
      case Series::Points:
      case Series::XMarkers: return svg::Swatch::marker;
      case Series::Note: return svg::Swatch::none;
      case Series::Line:
      case Series::HLine:
      case Series::VLine: break;
    }
    return svg::Swatch::line;
  };
  for (size_t i = 0; i < series_.size(); ++i)
    if (!series_[i].label.empty())
      entries.push_back({off[i] ? svg::Swatch::none : swatch(series_[i].kind), &series_[i].style, &labels[i]});
  svg::write_legend(o, entries, placer);
  svg::write_caption(o, caption_, placer);
  *used_height = placer.bottom();
  return o.str();
}

}  // namespace seahop

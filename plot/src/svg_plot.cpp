// SvgPlot: the series a panel holds, their axis ranges and the drawing of one panel (region fills, then
// lines, points and markers, then the frame, the legend and the caption).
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

std::pair<double, double> SvgPlot::data_x_range() const {
  double lo = kInf, hi = -kInf;
  for (const auto& s : series_)
    for (const auto& p : s.pts)
      if (std::isfinite(p.first) && (std::isfinite(p.second) || s.kind == Series::XMarkers || s.kind == Series::VLine) &&
          (!log_x_ || p.first > 0))
        lo = std::min(lo, p.first), hi = std::max(hi, p.first);
  if (fixed_x_) lo = x_lo_, hi = x_hi_;
  return {lo, hi};
}

std::string SvgPlot::render(double width, double height) const {
  const int base = svg::clip_id_base();
  // Where the legend or caption would hide data, make room above the data for them (at most twice).
  double covered = 0;
  svg::rewind_clip_ids(base);
  std::string best = render_with(width, height, 0.0, &covered);
  for (double headroom : {0.25, 0.6}) {
    if (covered == 0) break;
    double c = 0;
    svg::rewind_clip_ids(base);
    std::string more = render_with(width, height, headroom, &c);
    if (c < covered) best = std::move(more), covered = c;
  }
  svg::rewind_clip_ids(base + 1);
  return best;
}

std::string SvgPlot::render_with(double width, double height, double headroom, double* covered) const {
  *covered = 0;
  auto tx = [&](double v) { return log_x_ ? (v > 0 ? std::log10(v) : std::nan("")) : v; };
  auto ty = [&](double v) { return log_y_ ? (v > 0 ? std::log10(v) : std::nan("")) : v; };
  // Axis ranges in transformed units over everything that is drawn at a data position.
  double x0 = kInf, x1 = -kInf, y0 = kInf, y1 = -kInf;
  for (const auto& s : series_)
    for (const auto& p : s.pts) {
      const double X = tx(p.first), Y = ty(p.second);
      const bool use_x = std::isfinite(X) && (std::isfinite(Y) || s.kind == Series::XMarkers || s.kind == Series::VLine);
      const bool use_y = std::isfinite(Y) && (std::isfinite(X) || s.kind == Series::HLine);
      if (use_x) x0 = std::min(x0, X), x1 = std::max(x1, X);
      if (use_y) y0 = std::min(y0, Y), y1 = std::max(y1, Y);
    }
  if (fixed_x_) x0 = tx(x_lo_), x1 = tx(x_hi_);
  const svg::Axes a = svg::make_axes(x0, x1, y0, y1, !fixed_x_ && !log_x_, log_x_, log_y_, headroom, width, height);
  const double ml = a.ml, mt = a.mt, W = a.W, H = a.H;
  auto SX = [&](double X) { return a.sx(X); };
  auto SY = [&](double Y) { return a.sy(Y); };

  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
    << "\" font-family=\"DejaVu Sans, Arial, sans-serif\" font-size=\"" << svg::kFont << "\">\n";
  o << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  const double title_font = std::min(15.0, 0.95 * width / std::max(1.0, svg::text_width(title_, 1.0)));
  o << "<text x=\"" << px(width / 2) << "\" y=\"21\" text-anchor=\"middle\" font-size=\"" << px(title_font) << "\">"
    << esc(title_) << "</text>\n";
  svg::write_axes(o, a, height, x_label_, y_label_);

  // Data, clipped to the frame. Pixel positions of everything drawn are kept for the legend placement.
  const std::string clip = svg::next_clip_id();
  o << "<clipPath id=\"" << clip << "\"><rect x=\"" << px(ml) << "\" y=\"" << px(mt) << "\" width=\"" << px(W)
    << "\" height=\"" << px(H) << "\"/></clipPath>\n<g clip-path=\"url(#" << clip << ")\">\n";
  std::vector<Point2> drawn;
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
    if (px_pts.size() >= 3) fills.push_back({std::fabs(area) / 2, path.str(), tint(s.style.color, s.style.opacity)});
  }
  std::stable_sort(fills.begin(), fills.end(), [](const Fill& a, const Fill& b) { return a.area > b.area; });
  if (!fills.empty()) {
    o << "<g class=\"fills\">\n";
    for (const Fill& f : fills) o << "<polygon points=\"" << f.points << "\" fill=\"" << f.tint << "\" stroke=\"none\"/>\n";
    o << "</g>\n";
  }
  for (const auto& s : series_) {
    const Style& st = s.style;
    // Each labelled series in its own group, so a test can match legend entries to series.
    if (!s.label.empty()) o << "<g class=\"series\" data-label=\"" << esc(s.label) << "\">\n";
    struct CloseGroup {
      std::ostringstream& o;
      bool on;
      ~CloseGroup() {
        if (on) o << "</g>\n";
      }
    } close_group{o, !s.label.empty()};
    if (s.kind == Series::Note) continue;
    if (s.kind == Series::HLine || s.kind == Series::VLine) {
      const bool h = s.kind == Series::HLine;
      const double v = h ? SY(ty(s.pts[0].second)) : SX(tx(s.pts[0].first));
      if (!std::isfinite(v)) continue;
      o << "<line x1=\"" << px(h ? ml : v) << "\" y1=\"" << px(h ? v : mt) << "\" x2=\"" << px(h ? ml + W : v)
        << "\" y2=\"" << px(h ? v : mt + H) << "\" stroke=\"" << st.color << "\" stroke-width=\"" << px(st.width)
        << "\"" << dash_attr(st) << "/>\n";
      for (int k = 0; k <= 8; ++k) drawn.emplace_back(h ? ml + k * W / 8 : v, h ? v : mt + k * H / 8);
      continue;
    }
    if (s.kind == Series::XMarkers) {
      for (const auto& p : s.pts) {
        const double X = SX(tx(p.first));
        if (!std::isfinite(X)) continue;
        o << marker_svg(st.marker, X, mt + H - st.width - 2, st.width, st.color, st.opacity) << "\n";
        drawn.emplace_back(X, mt + H - st.width - 2);
      }
      continue;
    }
    // Runs of finite points (a gap at every NaN).
    std::vector<std::vector<Point2>> runs(1);
    for (const auto& p : s.pts) {
      const double X = SX(tx(p.first)), Y = SY(ty(p.second));
      if (std::isfinite(X) && std::isfinite(Y)) {
        runs.back().emplace_back(X, Y);
        drawn.emplace_back(X, Y);
      } else if (!runs.back().empty()) {
        runs.emplace_back();
      }
    }
    for (const auto& run : runs) {
      if (run.empty()) continue;
      if (s.kind == Series::Points) {
        for (const auto& q : run) o << marker_svg(st.marker, q.first, q.second, st.width, st.color, st.opacity) << "\n";
        continue;
      }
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
    << px(H) << "\" fill=\"none\" stroke=\"black\"/>\n";

  // The legend, then the caption, each where it covers the fewest drawn points.
  svg::BoxPlacer placer(a, drawn, covered);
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
  for (const auto& s : series_)
    if (!s.label.empty()) entries.push_back({swatch(s.kind), &s.style, &s.label});
  svg::write_legend(o, entries, placer);
  svg::write_caption(o, caption_, placer);
  o << "</svg>\n";
  return o.str();
}

}  // namespace seahop

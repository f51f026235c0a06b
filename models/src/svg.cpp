#include "seahop/models/svg.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace seahop {
namespace {

std::string esc(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else out += c;
  }
  return out;
}

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.6g", v);
  return buf;
}

// "Nice" tick step (1, 2 or 5 times a power of ten) for about `n` ticks over [lo, hi].
double tick_step(double lo, double hi, int n) {
  const double raw = (hi - lo) / n;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (raw <= m * mag) return m * mag;
  return 10 * mag;
}

}  // namespace

SvgPlot::SvgPlot(std::string title, std::string x_label, std::string y_label)
    : title_(std::move(title)), x_label_(std::move(x_label)), y_label_(std::move(y_label)) {}

SvgPlot& SvgPlot::polygon(const std::vector<Point2>& pts, const std::string& color, double fill_opacity,
                          const std::string& label, bool dashed) {
  series_.push_back({Series::Polygon, pts, color, label, 1.2, fill_opacity, dashed});
  return *this;
}
SvgPlot& SvgPlot::line(const std::vector<Point2>& pts, const std::string& color, double width,
                       const std::string& label, bool dashed) {
  series_.push_back({Series::Line, pts, color, label, width, 1.0, dashed});
  return *this;
}
SvgPlot& SvgPlot::points(const std::vector<Point2>& pts, const std::string& color, double radius,
                         const std::string& label) {
  series_.push_back({Series::Points, pts, color, label, radius, 0.8, false});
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

std::string SvgPlot::render(double width, double height) const {
  const double ml = 70, mr = 20, mt = 34, mb = 50;
  auto tx = [&](double v) { return log_x_ ? std::log10(v) : v; };
  auto ty = [&](double v) { return log_y_ ? std::log10(v) : v; };
  auto ok = [&](const Point2& p) {
    return std::isfinite(p.first) && std::isfinite(p.second) && (!log_x_ || p.first > 0) &&
           (!log_y_ || p.second > 0);
  };
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0, y0 = x0, y1 = -x0;
  for (const auto& s : series_)
    for (const auto& p : s.pts)
      if (ok(p)) {
        x0 = std::min(x0, tx(p.first));
        x1 = std::max(x1, tx(p.first));
        y0 = std::min(y0, ty(p.second));
        y1 = std::max(y1, ty(p.second));
      }
  if (!std::isfinite(x0)) x0 = 0, x1 = 1, y0 = 0, y1 = 1;
  if (x1 - x0 < 1e-12) x0 -= 0.5, x1 += 0.5;
  if (y1 - y0 < 1e-12) y0 -= 0.5, y1 += 0.5;
  const double px = 0.04 * (x1 - x0), py = 0.06 * (y1 - y0);
  x0 -= px, x1 += px, y0 -= py, y1 += py;
  const double W = width - ml - mr, H = height - mt - mb;
  auto sx = [&](double v) { return ml + (tx(v) - x0) / (x1 - x0) * W; };
  auto sy = [&](double v) { return mt + (y1 - ty(v)) / (y1 - y0) * H; };

  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  o << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  o << "<text x=\"" << width / 2 << "\" y=\"20\" text-anchor=\"middle\" font-size=\"15\">" << esc(title_)
    << "</text>\n";
  // Axes, grid and ticks (in transformed units; labels back-transformed for log axes).
  o << "<rect x=\"" << ml << "\" y=\"" << mt << "\" width=\"" << W << "\" height=\"" << H
    << "\" fill=\"none\" stroke=\"black\"/>\n";
  const double dx = tick_step(x0, x1, 8), dy = tick_step(y0, y1, 6);
  for (double v = std::ceil(x0 / dx) * dx; v <= x1 + 1e-12; v += dx) {
    const double X = ml + (v - x0) / (x1 - x0) * W;
    o << "<line x1=\"" << X << "\" y1=\"" << mt << "\" x2=\"" << X << "\" y2=\"" << mt + H
      << "\" stroke=\"#ddd\"/><text x=\"" << X << "\" y=\"" << mt + H + 16 << "\" text-anchor=\"middle\">"
      << num(log_x_ ? std::pow(10.0, v) : (std::fabs(v) < 1e-12 ? 0.0 : v)) << "</text>\n";
  }
  for (double v = std::ceil(y0 / dy) * dy; v <= y1 + 1e-12; v += dy) {
    const double Y = mt + (y1 - v) / (y1 - y0) * H;
    o << "<line x1=\"" << ml << "\" y1=\"" << Y << "\" x2=\"" << ml + W << "\" y2=\"" << Y
      << "\" stroke=\"#ddd\"/><text x=\"" << ml - 6 << "\" y=\"" << Y + 4 << "\" text-anchor=\"end\">"
      << num(log_y_ ? std::pow(10.0, v) : (std::fabs(v) < 1e-12 ? 0.0 : v)) << "</text>\n";
  }
  o << "<text x=\"" << ml + W / 2 << "\" y=\"" << height - 10 << "\" text-anchor=\"middle\">" << esc(x_label_)
    << "</text>\n";
  o << "<text transform=\"translate(16," << mt + H / 2 << ") rotate(-90)\" text-anchor=\"middle\">"
    << esc(y_label_) << "</text>\n";
  o << "<g clip-path=\"none\">\n";
  for (const auto& s : series_) {
    std::ostringstream path;
    for (const auto& p : s.pts)
      if (ok(p)) path << num(sx(p.first)) << "," << num(sy(p.second)) << " ";
    const std::string dash = s.dashed ? " stroke-dasharray=\"6,4\"" : "";
    if (s.kind == Series::Polygon)
      o << "<polygon points=\"" << path.str() << "\" fill=\"" << s.color << "\" fill-opacity=\"" << s.opacity
        << "\" stroke=\"" << s.color << "\" stroke-width=\"" << s.size << "\"" << dash << "/>\n";
    else if (s.kind == Series::Line)
      o << "<polyline points=\"" << path.str() << "\" fill=\"none\" stroke=\"" << s.color
        << "\" stroke-width=\"" << s.size << "\"" << dash << "/>\n";
    else
      for (const auto& p : s.pts)
        if (ok(p))
          o << "<circle cx=\"" << num(sx(p.first)) << "\" cy=\"" << num(sy(p.second)) << "\" r=\"" << s.size
            << "\" fill=\"" << s.color << "\" fill-opacity=\"" << s.opacity << "\"/>\n";
  }
  o << "</g>\n";
  // Legend, top right.
  double ly = mt + 14;
  for (const auto& s : series_) {
    if (s.label.empty()) continue;
    o << "<rect x=\"" << ml + W - 190 << "\" y=\"" << ly - 9 << "\" width=\"12\" height=\"10\" fill=\"" << s.color
      << "\"/><text x=\"" << ml + W - 172 << "\" y=\"" << ly << "\">" << esc(s.label) << "</text>\n";
    ly += 16;
  }
  o << "</svg>\n";
  return o.str();
}

std::string svg_document(const std::vector<SvgPlot>& panels, double width, double panel_height) {
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\""
    << panel_height * panels.size() << "\">\n";
  for (size_t i = 0; i < panels.size(); ++i) {
    std::string inner = panels[i].render(width, panel_height);
    o << "<g transform=\"translate(0," << panel_height * i << ")\">\n" << inner << "</g>\n";
  }
  o << "</svg>\n";
  return o.str();
}

}  // namespace seahop

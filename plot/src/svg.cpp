#include "seahop/plot/svg.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

namespace seahop {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kFont = 12, kLegendFont = 11;

std::string esc(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

// Pixel coordinates: one decimal is below what a screen or printer resolves and keeps big figures small.
std::string px(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

// Approximate rendered width of a text in a sans-serif font: the legend box and the title are sized from
// it (wide glyphs are rare in labels; 0.6 em errs on the generous side).
double text_width(const std::string& s, double font) {
  double n = 0;
  for (unsigned char c : s)
    if ((c & 0xC0) != 0x80) n += 1;  // count UTF-8 code points
  return 0.6 * font * n;
}

// "Nice" tick step (1, 2 or 5 times a power of ten) for about `n` ticks over [lo, hi].
double tick_step(double lo, double hi, int n) {
  const double raw = (hi - lo) / std::max(1, n);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (raw <= m * mag * (1 + 1e-9)) return m * mag;
  return 10 * mag;
}

// A tick label with exactly the decimals the step needs (0.1 steps: "0.3", not "0.300000000004").
std::string tick_label(double v, double step) {
  const int decimals = std::max(0, int(-std::floor(std::log10(step) + 1e-9)));
  char buf[40];
  if (std::fabs(v) < 0.5 * step) v = 0.0;
  if (std::fabs(v) >= 1e6 || (std::fabs(v) > 0 && std::fabs(v) < 1e-4))
    std::snprintf(buf, sizeof buf, "%.3g", v);
  else
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string log_tick_label(double v) {
  char buf[40];
  if (v >= 1e-3 && v < 1e5) {
    const int decimals = std::max(0, int(-std::floor(std::log10(v) + 1e-9)));
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  } else {
    std::snprintf(buf, sizeof buf, "%.0e", v);
  }
  return buf;
}

struct Tick {
  double pos;  // transformed axis value
  std::string label;
};

std::vector<Tick> linear_ticks(double lo, double hi, int n) {
  std::vector<Tick> t;
  const double d = tick_step(lo, hi, n);
  for (double k = std::ceil(lo / d - 1e-9); k * d <= hi + 1e-9 * d; k += 1) t.push_back({k * d, tick_label(k * d, d)});
  return t;
}

// lo, hi are log10 values. 1-2-5 per decade over up to four decades, powers of ten (or every other) above.
std::vector<Tick> log_ticks(double lo, double hi) {
  std::vector<Tick> t;
  const double decades = hi - lo;
  const int every = decades > 8 ? 2 : 1;
  const std::vector<double> mantissas = decades <= 1.2 ? std::vector<double>{1, 1.5, 2, 3, 5, 7}
                                        : decades <= 4 ? std::vector<double>{1, 2, 5}
                                                       : std::vector<double>{1};
  for (int e = int(std::floor(lo)); e <= int(std::ceil(hi)); ++e) {
    if (e % every) continue;
    for (double m : mantissas) {
      const double v = m * std::pow(10.0, e), l = std::log10(v);
      if (l >= lo - 1e-9 && l <= hi + 1e-9) t.push_back({l, log_tick_label(v)});
    }
  }
  return t;
}

// "#rrggbb" mixed with white: what the colour at fill opacity `a` looks like over a white page, as an
// opaque colour. Other colour texts are returned as they are.
std::string tint(const std::string& color, double a) {
  unsigned r, g, b;
  if (color.size() != 7 || color[0] != '#' || std::sscanf(color.c_str() + 1, "%2x%2x%2x", &r, &g, &b) != 3) return color;
  a = std::clamp(a, 0.0, 1.0);
  auto mix = [&](unsigned c) { return static_cast<unsigned>(std::lround(255 - a * (255.0 - c))); };
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", mix(r), mix(g), mix(b));
  return buf;
}

std::string marker_svg(Marker m, double x, double y, double r, const std::string& color, double opacity) {
  std::ostringstream o;
  const std::string fill = "fill=\"" + color + "\" fill-opacity=\"" + px(opacity) + "\"";
  switch (m) {
    case Marker::circle:
      o << "<circle cx=\"" << px(x) << "\" cy=\"" << px(y) << "\" r=\"" << px(r) << "\" " << fill << "/>";
      break;
    case Marker::square:
      o << "<rect x=\"" << px(x - r) << "\" y=\"" << px(y - r) << "\" width=\"" << px(2 * r) << "\" height=\""
        << px(2 * r) << "\" " << fill << "/>";
      break;
    case Marker::triangle:
      o << "<polygon points=\"" << px(x) << "," << px(y - 1.2 * r) << " " << px(x - 1.1 * r) << "," << px(y + 0.8 * r)
        << " " << px(x + 1.1 * r) << "," << px(y + 0.8 * r) << "\" " << fill << "/>";
      break;
    case Marker::diamond:
      o << "<polygon points=\"" << px(x) << "," << px(y - 1.3 * r) << " " << px(x + r) << "," << px(y) << " "
        << px(x) << "," << px(y + 1.3 * r) << " " << px(x - r) << "," << px(y) << "\" " << fill << "/>";
      break;
    case Marker::cross:
      o << "<path d=\"M" << px(x - r) << "," << px(y - r) << "L" << px(x + r) << "," << px(y + r) << "M"
        << px(x - r) << "," << px(y + r) << "L" << px(x + r) << "," << px(y - r) << "\" stroke=\"" << color
        << "\" stroke-opacity=\"" << px(opacity) << "\" stroke-width=\"" << px(std::max(1.5, 0.5 * r)) << "\"/>";
      break;
  }
  return o.str();
}

std::string dash_attr(const Style& s) { return s.dash.empty() ? "" : " stroke-dasharray=\"" + s.dash + "\""; }

struct Box {
  double x, y, w, h;
  bool contains(double X, double Y) const { return X >= x && X <= x + w && Y >= y && Y <= y + h; }
  bool overlaps(const Box& b) const { return x < b.x + b.w && b.x < x + w && y < b.y + b.h && b.y < y + h; }
};

}  // namespace

Style series_style(size_t i, double width) {
  // Okabe-Ito colours (distinguishable with colour-vision deficiencies and in grey print), each with its
  // own dash pattern and marker so a series is told apart without colour.
  static const std::array<const char*, 7> colors = {"#0072B2", "#D55E00", "#009E73", "#CC79A7",
                                                    "#E69F00", "#56B4E9", "#000000"};
  static const std::array<const char*, 7> dashes = {"", "7,3", "2,2", "8,3,2,3", "12,4", "4,2,1,2,1,2", "1,3"};
  static const std::array<Marker, 7> markers = {Marker::circle, Marker::square,  Marker::triangle, Marker::diamond,
                                                Marker::cross,  Marker::circle, Marker::square};
  const size_t k = i % colors.size();
  Style s;
  s.color = colors[k];
  s.dash = dashes[k];
  s.width = width;
  s.marker = markers[k];
  return s;
}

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

namespace {
// Clip-path ids are unique within one SVG document and the same for the same figure, however many figures
// this thread drew before (the Python module draws many in one process): numbered from 1 per document.
thread_local int t_clip_counter = 0;
thread_local bool t_in_document = false;
}  // namespace

std::string SvgPlot::render(double width, double height) const {
  const int base = t_in_document ? t_clip_counter : 0;
  // Where the legend or caption would hide data, make room above the data for them (at most twice).
  double covered = 0;
  t_clip_counter = base;
  std::string svg = render_with(width, height, 0.0, &covered);
  for (double headroom : {0.25, 0.6}) {
    if (covered == 0) break;
    double c = 0;
    t_clip_counter = base;
    std::string more = render_with(width, height, headroom, &c);
    if (c < covered) svg = std::move(more), covered = c;
  }
  t_clip_counter = base + 1;
  return svg;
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
  if (!std::isfinite(x0) || !std::isfinite(x1)) x0 = 0, x1 = 1;
  if (!std::isfinite(y0)) y0 = 0, y1 = 1;
  if (x1 - x0 < 1e-12) x0 -= 0.5, x1 += 0.5;
  if (y1 - y0 < 1e-12) y0 -= 0.5, y1 += 0.5;
  if (!fixed_x_ && !log_x_) {
    const double pad = 0.03 * (x1 - x0);
    x0 -= pad, x1 += pad;
  }
  {
    const double pad = 0.06 * (y1 - y0);
    y1 += headroom * (y1 - y0);
    y0 -= pad, y1 += pad;
  }

  const std::vector<Tick> yt = log_y_ ? log_ticks(y0, y1) : linear_ticks(y0, y1, std::max(3, int(height / 70)));
  double ytw = 0;
  for (const auto& t : yt) ytw = std::max(ytw, text_width(t.label, kFont));
  const double ml = std::max(56.0, ytw + 34), mr = 18, mt = 34, mb = 48;
  const double W = width - ml - mr, H = height - mt - mb;
  const std::vector<Tick> xt = log_x_ ? log_ticks(x0, x1) : linear_ticks(x0, x1, std::max(3, int(W / 85)));
  auto SX = [&](double X) { return ml + (X - x0) / (x1 - x0) * W; };  // transformed value -> pixel
  auto SY = [&](double Y) { return mt + (y1 - Y) / (y1 - y0) * H; };

  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\"" << height
    << "\" font-family=\"DejaVu Sans, Arial, sans-serif\" font-size=\"" << kFont << "\">\n";
  o << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  const double title_font = std::min(15.0, 0.95 * width / std::max(1.0, text_width(title_, 1.0)));
  o << "<text x=\"" << px(width / 2) << "\" y=\"21\" text-anchor=\"middle\" font-size=\"" << px(title_font) << "\">"
    << esc(title_) << "</text>\n";
  // Grid and tick labels; a label that would run over its neighbour is left out.
  double last_label_end = -kInf;
  for (const auto& t : xt) {
    const double X = SX(t.pos);
    o << "<line x1=\"" << px(X) << "\" y1=\"" << px(mt) << "\" x2=\"" << px(X) << "\" y2=\"" << px(mt + H)
      << "\" stroke=\"#e4e4e4\"/>";
    const double w = text_width(t.label, kFont);
    if (X - w / 2 > last_label_end + 4) {
      o << "<text x=\"" << px(X) << "\" y=\"" << px(mt + H + 16) << "\" text-anchor=\"middle\">" << t.label << "</text>";
      last_label_end = X + w / 2;
    }
    o << "\n";
  }
  for (const auto& t : yt) {
    const double Y = SY(t.pos);
    o << "<line x1=\"" << px(ml) << "\" y1=\"" << px(Y) << "\" x2=\"" << px(ml + W) << "\" y2=\"" << px(Y)
      << "\" stroke=\"#e4e4e4\"/><text x=\"" << px(ml - 6) << "\" y=\"" << px(Y + 4) << "\" text-anchor=\"end\">"
      << t.label << "</text>\n";
  }
  o << "<text x=\"" << px(ml + W / 2) << "\" y=\"" << px(height - 10) << "\" text-anchor=\"middle\">" << esc(x_label_)
    << "</text>\n";
  o << "<text transform=\"translate(15," << px(mt + H / 2) << ") rotate(-90)\" text-anchor=\"middle\">"
    << esc(y_label_) << "</text>\n";

  // Data, clipped to the frame. Pixel positions of everything drawn are kept for the legend placement.
  const std::string clip = "frame" + std::to_string(++t_clip_counter);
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

  // Boxes inside the frame at the corner that covers the fewest drawn points.
  std::vector<Box> taken;
  auto place = [&](double w, double h) {
    const double m = 8;
    w = std::min(w, W - 2 * m);
    h = std::min(h, H - 2 * m);
    const Box corners[] = {{ml + W - w - m, mt + m, w, h},
                           {ml + m, mt + m, w, h},
                           {ml + W - w - m, mt + H - h - m, w, h},
                           {ml + m, mt + H - h - m, w, h},
                           {ml + (W - w) / 2, mt + m, w, h},
                           {ml + (W - w) / 2, mt + H - h - m, w, h}};
    Box best = corners[0];
    double best_cost = kInf;
    for (const Box& b : corners) {
      double cost = 0;
      for (const auto& q : drawn)
        if (b.contains(q.first, q.second)) cost += 1;
      for (const Box& t : taken)
        if (b.overlaps(t)) cost += 1e9;
      if (cost < best_cost) best_cost = cost, best = b;
    }
    *covered += best_cost;
    taken.push_back(best);
    return best;
  };

  std::vector<const Series*> entries;
  for (const auto& s : series_)
    if (!s.label.empty()) entries.push_back(&s);
  if (!entries.empty()) {
    const double row = kLegendFont + 5, swatch = 26, pad = 6;
    double label_w = 0;
    for (const Series* s : entries) label_w = std::max(label_w, text_width(s->label, kLegendFont));
    const double col_w = swatch + 6 + label_w + pad;
    const int per_col = std::max(1, int((H - 16 - 2 * pad) / row));
    const int cols = std::min<int>(int(entries.size() + per_col - 1) / per_col, std::max(1, int((W - 16) / col_w)));
    const int rows = int(entries.size() + cols - 1) / cols;
    const Box b = place(cols * col_w + pad, rows * row + 2 * pad - 3);
    o << "<g class=\"legend\" font-size=\"" << kLegendFont << "\">\n<rect class=\"legend-box\" x=\"" << px(b.x)
      << "\" y=\"" << px(b.y) << "\" width=\"" << px(b.w) << "\" height=\"" << px(b.h)
      << "\" fill=\"white\" fill-opacity=\"0.9\" stroke=\"#777\" stroke-width=\"0.8\"/>\n";
    for (size_t i = 0; i < entries.size(); ++i) {
      const Series& s = *entries[i];
      const Style& st = s.style;
      const double cx = b.x + pad + double(i / rows) * col_w, cy = b.y + pad + double(i % rows) * row + row / 2 - 1;
      o << "<g class=\"legend-entry\" data-label=\"" << esc(s.label) << "\">";
      switch (s.kind) {
        case Series::Polygon:
          o << "<rect x=\"" << px(cx) << "\" y=\"" << px(cy - 5) << "\" width=\"" << px(swatch - 4)
            << "\" height=\"10\" fill=\"" << (st.opacity > 0 ? tint(st.color, st.opacity) : "none")
            << "\" stroke=\"" << st.color << "\" stroke-width=\"" << px(std::max(1.2, st.width)) << "\""
            << dash_attr(st) << "/>";
          break;
        case Series::Line:
        case Series::HLine:
        case Series::VLine:
          o << "<line x1=\"" << px(cx) << "\" y1=\"" << px(cy) << "\" x2=\"" << px(cx + swatch - 4) << "\" y2=\""
            << px(cy) << "\" stroke=\"" << st.color << "\" stroke-width=\"" << px(std::max(1.5, st.width)) << "\""
            << dash_attr(st) << "/>";
          break;
        case Series::Points:
        case Series::XMarkers:
          o << marker_svg(st.marker, cx + swatch / 2 - 2, cy, std::max(3.0, std::min(5.0, st.width)), st.color, 1.0);
          break;
        case Series::Note:
          break;
      }
      o << "<text x=\"" << px(cx + (s.kind == Series::Note ? 0 : swatch + 2)) << "\" y=\"" << px(cy + 4) << "\">"
        << esc(s.label) << "</text></g>\n";
    }
    o << "</g>\n";
  }
  if (!caption_.empty()) {
    const double row = kLegendFont + 5, pad = 6;
    double w = 0;
    for (const auto& l : caption_) w = std::max(w, text_width(l, kLegendFont));
    const Box b = place(w + 2 * pad, caption_.size() * row + 2 * pad - 3);
    o << "<g class=\"caption\" font-size=\"" << kLegendFont << "\">\n<rect class=\"caption-box\" x=\"" << px(b.x)
      << "\" y=\"" << px(b.y) << "\" width=\"" << px(b.w) << "\" height=\"" << px(b.h)
      << "\" fill=\"white\" fill-opacity=\"0.9\" stroke=\"#777\" stroke-width=\"0.8\"/>\n";
    for (size_t i = 0; i < caption_.size(); ++i)
      o << "<text x=\"" << px(b.x + pad) << "\" y=\"" << px(b.y + pad + i * row + row / 2 + 3) << "\">"
        << esc(caption_[i]) << "</text>\n";
    o << "</g>\n";
  }
  o << "</svg>\n";
  return o.str();
}

std::string svg_document(std::vector<SvgPlot> panels, double width, double panel_height) {
  // Panels with the same x label share the union of their x ranges (computed before any is changed).
  std::vector<std::pair<double, double>> own;
  for (const auto& q : panels) own.push_back(q.data_x_range());
  for (size_t i = 0; i < panels.size(); ++i) {
    double lo = kInf, hi = -kInf;
    int n = 0;
    for (size_t j = 0; j < panels.size(); ++j)
      if (panels[j].x_label() == panels[i].x_label() && own[j].first <= own[j].second)
        lo = std::min(lo, own[j].first), hi = std::max(hi, own[j].second), ++n;
    if (n > 1 && lo < hi) {
      const double pad = panels[i].is_log_x() ? 0.0 : 0.03 * (hi - lo);
      panels[i].x_range(lo - pad, hi + pad);
    }
  }
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\""
    << panel_height * panels.size() << "\">\n";
  t_in_document = true;
  t_clip_counter = 0;
  for (size_t i = 0; i < panels.size(); ++i) {
    std::string inner = panels[i].render(width, panel_height);
    o << "<g transform=\"translate(0," << panel_height * i << ")\">\n" << inner << "</g>\n";
  }
  t_in_document = false;
  o << "</svg>\n";
  return o.str();
}

}  // namespace seahop

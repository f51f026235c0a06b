#pragma once
// Reads back what the plotting layer (seahop/plot/svg.h) writes, for tests of every figure: the figure's size
// on paper, every text's size, and per panel the frame, the legend and caption boxes, the legend entries, the
// labelled series, the drawn data (points and curve vertices) and the reference lines. A plain reader is
// enough: the layer writes one fixed form. paper_checks() holds the rules every figure must keep.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <regex>
#include <string>
#include <vector>

namespace seahop::svgcheck {

struct Rect {
  double x = 0, y = 0, w = 0, h = 0;
  bool inside(const Rect& o) const { return x >= o.x && y >= o.y && x + w <= o.x + o.w && y + h <= o.y + o.h; }
  bool overlaps(const Rect& o) const { return x < o.x + o.w && o.x < x + w && y < o.y + o.h && o.y < y + h; }
  bool contains(double X, double Y) const { return X > x && X < x + w && Y > y && Y < y + h; }
};

struct Vertex {
  double x, y;
};

struct Panel {
  Rect frame;
  std::string x_label;  // the frame's data-x-label
  bool has_legend = false;
  Rect legend;
  std::vector<std::string> entries;  // legend-entry labels, in order
  std::vector<std::string> series;   // labelled series (data-label), in order
  bool has_caption = false;
  Rect caption;
  int polylines = 0;
  // The data drawn in the frame: markers' centres and every vertex of polylines and polygons, each curve as
  // its own run (for the segments); reference lines by their position.
  std::vector<Vertex> points;
  std::vector<std::vector<Vertex>> curves;
  std::vector<double> ref_x, ref_y;
  std::vector<Vertex> axis_marks;  // markers on the x axis (nodes without a value): data along x only
};

// A plain reader (std::regex recurses per character and overflows on a region's long points lists).
// The attribute `name` of a tag ("" when absent).
inline std::string attr(const std::string& tag, const std::string& name) {
  for (size_t at = tag.find(name + "=\""); at != std::string::npos; at = tag.find(name + "=\"", at + 1)) {
    if (at > 0 && tag[at - 1] != ' ') continue;  // "x" inside "cx", "width" inside "stroke-width"
    const size_t start = at + name.size() + 2;
    return tag.substr(start, tag.find('"', start) - start);
  }
  return "";
}

inline double num_attr(const std::string& tag, const char* name, double fallback = 0.0) {
  const std::string v = attr(tag, name);
  return v.empty() ? fallback : std::stod(v);
}

inline Rect rect_attrs(const std::string& tag) {
  return {num_attr(tag, "x"), num_attr(tag, "y"), num_attr(tag, "width"), num_attr(tag, "height")};
}

// Every tag starting with `open` ("<circle ", "<rect class=\"frame\""), whole.
inline std::vector<std::string> tags(const std::string& text, const std::string& open) {
  std::vector<std::string> out;
  for (size_t at = text.find(open); at != std::string::npos; at = text.find(open, at + 1))
    out.push_back(text.substr(at, text.find('>', at) + 1 - at));
  return out;
}

inline std::vector<std::string> all(const std::string& text, const std::regex& re) {
  std::vector<std::string> out;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it)
    out.push_back((*it)[1]);
  return out;
}

// "x1,y1 x2,y2 ..." and path data "M x,y L x,y ...".
inline std::vector<Vertex> vertex_list(const std::string& text) {
  std::vector<Vertex> v;
  const char* c = text.c_str();
  while (*c) {
    while (*c && !(std::isdigit(static_cast<unsigned char>(*c)) || *c == '-' || *c == '.')) ++c;
    if (!*c) break;
    char* end;
    const double x = std::strtod(c, &end);
    if (*end != ',') {
      c = end + (end == c);
      continue;
    }
    const double y = std::strtod(end + 1, &end);
    v.push_back({x, y});
    c = end;
  }
  return v;
}

// The data group of a panel: markers and curves; the x-axis markers (drawn on the frame's edge) are left out.
// Without the groups that start with `open` (up to their </g>; they hold no group of their own).
inline std::string without_groups(std::string d, const std::string& open) {
  size_t at;
  while ((at = d.find(open)) != std::string::npos) {
    const size_t end = d.find("</g>", at);
    d.erase(at, end == std::string::npos ? std::string::npos : end + 4 - at);
  }
  return d;
}

// Marker centres of a data fragment.
inline std::vector<Vertex> markers(const std::string& d) {
  std::vector<Vertex> out;
  for (const auto& tag : tags(d, "<circle ")) out.push_back({num_attr(tag, "cx"), num_attr(tag, "cy")});
  for (const auto& tag : tags(d, "<rect ")) {
    const Rect r = rect_attrs(tag);
    out.push_back({r.x + r.w / 2, r.y + r.h / 2});
  }
  for (const auto& tag : tags(d, "<path ")) {  // crosses: the mean of their strokes' ends
    const auto v = vertex_list(attr(tag, "d"));
    double x = 0, y = 0;
    for (const Vertex& q : v) x += q.x / v.size(), y += q.y / v.size();
    if (!v.empty()) out.push_back({x, y});
  }
  return out;
}

inline void read_data(const std::string& data, Panel* p) {
  for (size_t at = data.find("<g class=\"x-markers\">"); at != std::string::npos;
       at = data.find("<g class=\"x-markers\">", at + 1)) {
    const std::string group = data.substr(at, data.find("</g>", at) - at);
    for (const Vertex& v : markers(group)) p->axis_marks.push_back(v);
    for (const auto& tag : tags(group, "<polygon ")) {
      const auto v = vertex_list(attr(tag, "points"));
      double x = 0, y = 0;
      for (const Vertex& q : v) x += q.x / v.size(), y += q.y / v.size();
      if (!v.empty()) p->axis_marks.push_back({x, y});
    }
  }
  std::string d = without_groups(data, "<g class=\"x-markers\">");
  d = without_groups(d, "<g class=\"fills\">");  // the outlines repeat the fills' vertices
  for (const Vertex& v : markers(d)) p->points.push_back(v);
  for (const char* open : {"<polyline ", "<polygon "})
    for (const auto& tag : tags(d, open)) {
      auto v = vertex_list(attr(tag, "points"));
      if (std::string(open) == "<polygon " && v.size() > 2) v.push_back(v.front());  // a polygon closes
      for (const Vertex& q : v) p->points.push_back(q);
      p->curves.push_back(std::move(v));
    }
  for (const auto& tag : tags(d, "<line class=\"ref-v\"")) p->ref_x.push_back(num_attr(tag, "x1"));
  for (const auto& tag : tags(d, "<line class=\"ref-h\"")) p->ref_y.push_back(num_attr(tag, "y1"));
}

// One Panel per <rect class="frame"> (each panel's SVG runs from its clip path to the next one's).
inline std::vector<Panel> panels(const std::string& svg) {
  std::vector<Panel> out;
  size_t pos = 0;
  std::vector<size_t> starts;
  while ((pos = svg.find("<clipPath id=\"frame", pos)) != std::string::npos) starts.push_back(pos++);
  for (size_t i = 0; i < starts.size(); ++i) {
    const std::string part = svg.substr(starts[i], (i + 1 < starts.size() ? starts[i + 1] : svg.size()) - starts[i]);
    Panel p;
    for (const auto& tag : tags(part, "<rect class=\"frame\"")) p.frame = rect_attrs(tag), p.x_label = attr(tag, "data-x-label");
    for (const auto& tag : tags(part, "<rect class=\"legend-box\"")) p.has_legend = true, p.legend = rect_attrs(tag);
    for (const auto& tag : tags(part, "<rect class=\"caption-box\"")) p.has_caption = true, p.caption = rect_attrs(tag);
    for (const auto& tag : tags(part, "<g class=\"legend-entry\"")) p.entries.push_back(attr(tag, "data-label"));
    for (const auto& tag : tags(part, "<g class=\"series\"")) p.series.push_back(attr(tag, "data-label"));
    p.polylines = int(tags(part, "<polyline ").size());
    const size_t data = part.find("<g class=\"data\""), frame = part.find("<rect class=\"frame\"");
    if (data != std::string::npos && frame != std::string::npos && frame > data) read_data(part.substr(data, frame - data), &p);
    out.push_back(std::move(p));
  }
  return out;
}

// The figure's size: its width and height attributes [in] and the viewBox they map.
struct Page {
  double width_in = 0, height_in = 0, view_w = 0, view_h = 0;
  double pt_per_unit() const { return view_w > 0 ? 72 * width_in / view_w : 0; }
};
inline Page page(const std::string& svg) {
  Page pg;
  const auto root = tags(svg, "<svg ");
  if (root.empty()) return pg;
  const std::string w = attr(root[0], "width"), h = attr(root[0], "height"), vb = attr(root[0], "viewBox");
  if (w.size() < 3 || w.substr(w.size() - 2) != "in" || h.size() < 3 || h.substr(h.size() - 2) != "in") return pg;
  double x0 = 1, y0 = 1;
  if (std::sscanf(vb.c_str(), "%lf %lf %lf %lf", &x0, &y0, &pg.view_w, &pg.view_h) != 4 || x0 != 0 || y0 != 0) return pg;
  pg.width_in = std::stod(w), pg.height_in = std::stod(h);
  return pg;
}

// The font size of every <text> [user units]; -1 for one without its own font-size.
inline std::vector<double> text_sizes(const std::string& svg) {
  std::vector<double> out;
  for (const auto& tag : tags(svg, "<text")) out.push_back(num_attr(tag, "font-size", -1));
  return out;
}

// Does the segment a-b pass through the inside of r (Liang-Barsky clipping)?
inline bool crosses(const Rect& r, const Vertex& a, const Vertex& b) {
  double t0 = 0, t1 = 1;
  const double dx = b.x - a.x, dy = b.y - a.y;
  const double p[4] = {-dx, dx, -dy, dy}, q[4] = {a.x - r.x, r.x + r.w - a.x, a.y - r.y, r.y + r.h - a.y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0) {
      if (q[i] <= 0) return false;
    } else {
      const double t = q[i] / p[i];
      if (p[i] < 0) t0 = std::max(t0, t);
      else t1 = std::min(t1, t);
    }
  }
  return t0 < t1;
}

// What hides under a box: drawn points inside it, curve segments through it, reference lines across it.
inline int hidden_under(const Panel& p, const Rect& box) {
  const Rect in{box.x + 0.5, box.y + 0.5, box.w - 1, box.h - 1};  // a stroke touching the edge is not hidden
  int n = 0;
  for (const Vertex& v : p.points) n += in.contains(v.x, v.y);
  for (const Vertex& v : p.axis_marks) n += in.contains(v.x, v.y);
  for (const auto& c : p.curves)
    for (size_t i = 0; i + 1 < c.size(); ++i) n += crosses(in, c[i], c[i + 1]);
  for (double x : p.ref_x) n += x > in.x && x < in.x + in.w && in.overlaps(p.frame);
  for (double y : p.ref_y) n += y > in.y && y < in.y + in.h && in.overlaps(p.frame);
  return n;
}

// The extent [lo, hi] of the data along one axis (x: 0, y: 1), reference lines included; lo > hi if none.
inline std::pair<double, double> data_extent(const Panel& p, int axis) {
  double lo = 1e300, hi = -1e300;
  for (const Vertex& v : p.points) {
    const double c = axis == 0 ? v.x : v.y;
    lo = std::min(lo, c), hi = std::max(hi, c);
  }
  for (double c : axis == 0 ? p.ref_x : p.ref_y) lo = std::min(lo, c), hi = std::max(hi, c);
  if (axis == 0)
    for (const Vertex& v : p.axis_marks) lo = std::min(lo, v.x), hi = std::max(hi, v.x);
  return {lo, hi};
}

// The rules of a figure fit for a paper, as messages (empty: all kept):
//  - the size is in inches with a viewBox, every text has its size, and that size is >= 7 pt on paper;
//  - each panel's legend and caption box lies inside its frame, or wholly below it (where no place inside
//    was free), and hides no data: no point, curve segment or reference line under it;
//  - each axis runs at most 15 % of the data's span beyond the data (reference lines count as data: a drawn
//    limit is what the axis must show), and no data lies outside the frame. Stacked panels with the same
//    x label share the x range: their x extents are compared as one.
inline std::vector<std::string> paper_checks(const std::string& svg, double min_pt = 7.0, double slack = 0.15) {
  std::vector<std::string> bad;
  const Page pg = page(svg);
  if (pg.width_in <= 0 || pg.view_w <= 0) return {"no width in inches and viewBox on the root <svg>"};
  for (double s : text_sizes(svg)) {
    if (s < 0) bad.push_back("a <text> without its own font-size");
    else if (s * pg.pt_per_unit() < min_pt - 1e-9) bad.push_back("text of " + std::to_string(s * pg.pt_per_unit()) + " pt");
  }
  const std::vector<Panel> ps = panels(svg);
  for (size_t i = 0; i < ps.size(); ++i) {
    const Panel& p = ps[i];
    const std::string at = "panel " + std::to_string(i) + ": ";
    for (int k = 0; k < 2; ++k) {
      if (!(k == 0 ? p.has_legend : p.has_caption)) continue;
      const Rect& b = k == 0 ? p.legend : p.caption;
      const char* what = k == 0 ? "legend" : "caption";
      const bool below = b.y >= p.frame.y + p.frame.h;
      if (!b.inside(p.frame) && !below) bad.push_back(at + what + " neither inside the frame nor below it");
      if (b.x < 0 || b.x + b.w > pg.view_w + 0.05) bad.push_back(at + what + " wider than the figure");
      if (const int n = hidden_under(p, b)) bad.push_back(at + what + " hides " + std::to_string(n) + " drawn points or segments");
    }
    for (int axis = 0; axis < 2; ++axis) {
      auto [lo, hi] = data_extent(p, axis);
      if (axis == 0)  // the shared x range of stacked panels
        for (const Panel& q : ps)
          if (q.x_label == p.x_label && std::fabs(q.frame.x - p.frame.x) < 0.05 && std::fabs(q.frame.w - p.frame.w) < 0.05) {
            const auto e = data_extent(q, 0);
            lo = std::min(lo, e.first), hi = std::max(hi, e.second);
          }
      if (!(lo < hi)) continue;
      const double f0 = axis == 0 ? p.frame.x : p.frame.y, f1 = f0 + (axis == 0 ? p.frame.w : p.frame.h);
      const double span = hi - lo, tol = 0.3;  // [pt]: coordinates carry one decimal, markers their radius
      const char* name = axis == 0 ? "x" : "y";
      if (lo < f0 - tol || hi > f1 + tol) bad.push_back(at + name + ": data outside the frame");
      if (lo - f0 > slack * span + tol || f1 - hi > slack * span + tol)
        bad.push_back(at + name + " axis runs " + std::to_string(std::max(lo - f0, f1 - hi) / span * 100) +
                      " % of the data's span beyond it");
    }
  }
  return bad;
}

}  // namespace seahop::svgcheck

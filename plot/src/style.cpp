// Markers and styles: the palette of series_style, opaque tints for region fills, marker shapes, dashes.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "svg_shared.h"

namespace seahop {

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

namespace svg {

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

}  // namespace svg
}  // namespace seahop

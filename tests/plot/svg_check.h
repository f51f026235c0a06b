#pragma once
// Reads back what the plotting layer (seahop/plot/svg.h) writes, for tests of every figure: per panel the frame,
// the legend box, the legend entries and the labelled series. A regex reader is enough: the layer writes one
// fixed form.
#include <regex>
#include <string>
#include <vector>

namespace seahop::svgcheck {

struct Rect {
  double x = 0, y = 0, w = 0, h = 0;
  bool inside(const Rect& o) const { return x >= o.x && y >= o.y && x + w <= o.x + o.w && y + h <= o.y + o.h; }
};

struct Panel {
  Rect frame;
  bool has_legend = false;
  Rect legend;
  std::vector<std::string> entries;  // legend-entry labels, in order
  std::vector<std::string> series;   // labelled series (data-label), in order
  bool has_caption = false;
  Rect caption;
  int polylines = 0;
};

inline Rect rect_attrs(const std::string& tag) {
  auto num = [&](const char* name) {
    std::smatch m;
    const std::regex re(std::string(" ") + name + "=\"([-0-9.eE+]+)\"");
    return std::regex_search(tag, m, re) ? std::stod(m[1]) : 0.0;
  };
  return {num("x"), num("y"), num("width"), num("height")};
}

inline std::vector<std::string> all(const std::string& text, const std::regex& re) {
  std::vector<std::string> out;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), re); it != std::sregex_iterator(); ++it)
    out.push_back((*it)[1]);
  return out;
}

// One Panel per <rect class="frame"> (each panel's SVG runs from its opening to the next one's).
inline std::vector<Panel> panels(const std::string& svg) {
  std::vector<Panel> out;
  size_t pos = 0;
  std::vector<size_t> starts;
  while ((pos = svg.find("<clipPath id=\"frame", pos)) != std::string::npos) starts.push_back(pos++);
  for (size_t i = 0; i < starts.size(); ++i) {
    const std::string part = svg.substr(starts[i], (i + 1 < starts.size() ? starts[i + 1] : svg.size()) - starts[i]);
    Panel p;
    std::smatch m;
    if (std::regex_search(part, m, std::regex("<rect class=\"frame\"[^>]*>"))) p.frame = rect_attrs(m[0]);
    if (std::regex_search(part, m, std::regex("<rect class=\"legend-box\"[^>]*>"))) {
      p.has_legend = true;
      p.legend = rect_attrs(m[0]);
    }
    if (std::regex_search(part, m, std::regex("<rect class=\"caption-box\"[^>]*>"))) {
      p.has_caption = true;
      p.caption = rect_attrs(m[0]);
    }
    p.entries = all(part, std::regex("<g class=\"legend-entry\" data-label=\"([^\"]*)\""));
    p.series = all(part, std::regex("<g class=\"series\" data-label=\"([^\"]*)\""));
    p.polylines = int(all(part, std::regex("(<polyline )")).size());
    out.push_back(p);
  }
  return out;
}

}  // namespace seahop::svgcheck

#include "seahop/reach/plots.h"

#include <algorithm>
#include <cstdio>

namespace seahop {

std::string family_color(MotionClass c) {
  // The plotting layer's palette (seahop/plot/svg.h): distinguishable in colour-vision deficiency and grey print.
  switch (c) {
    case MotionClass::unit: return series_style(0).color;
    case MotionClass::ramp: return series_style(2).color;
    case MotionClass::accel: return series_style(1).color;
    case MotionClass::none: return "#555555";
  }
  return "#000000";
}

SvgPlot apex_plot(const std::string& title) { return SvgPlot(title, "apex speed xdot [m/s]", "apex height y [m]"); }

void draw_region(SvgPlot& plot, const Region& r, const std::string& color, double fill_opacity,
                 const std::string& label, bool dashed) {
  if (r.empty()) {
    if (!label.empty()) plot.note(label + ": empty");
    return;
  }
  Style s;
  s.color = color;
  s.opacity = fill_opacity;
  s.width = dashed ? 0.9 : 1.1;  // [pt]
  if (dashed) s.dash = "6,4";
  bool first = true;
  for (const auto& piece : r.pieces()) {
    plot.polygon(piece.outer, s, first ? label : "");
    first = false;
  }
}

void draw_family(SvgPlot& plot, const FamilyRegions& f, const std::string& color, const std::string& label,
                 bool no_limit, bool limit, bool points) {
  if (points) {
    // At most a few thousand dots: they show where the samples landed, not each one (a 161x161 grid
    // would otherwise write megabytes of circles).
    const std::vector<Point2> all = admitted_apexes(f.points, false);
    const size_t every = std::max<size_t>(1, all.size() / 3000);
    std::vector<Point2> shown;
    for (size_t i = 0; i < all.size(); i += every) shown.push_back(all[i]);
    Style s;
    s.color = color;
    // Small and half opaque, so that a dense cloud shows where it is dense; the legend draws them alike.
    s.width = 0.6;
    s.opacity = 0.55;
    plot.points(shown, s, label + " samples");
  }
  // Without the limit: dashed outline, no fill; with it: a light fill under a solid outline (light enough
  // that overlapping families stay readable).
  // Each class its own dash pattern, so the outlines differ in style as well as colour.
  if (no_limit) {
    const Region& r = f.concave[0];
    if (r.empty()) {
      plot.note(label + " (no spring limit): empty");
    } else {
      Style s;
      s.color = color;
      s.opacity = 0.0;
      s.width = 0.9;
      s.dash = f.motion == MotionClass::unit ? "7,3" : f.motion == MotionClass::ramp ? "3,2" : "10,3,2,3";
      bool first = true;
      for (const auto& piece : r.pieces()) {
        plot.polygon(piece.outer, s, first ? label + " (no spring limit)" : "");
        first = false;
      }
    }
  }
  if (limit) draw_region(plot, f.concave[1], color, 0.16, label + " (spring limit)", false);
}

std::string precompression_label(double precompression) {
  char name[48];
  std::snprintf(name, sizeof name, "p = %.3g cm", 100 * precompression);  // 0.02 m: "p = 2 cm"
  return name;
}

void draw_precompression(SvgPlot& plot, size_t index, double precompression, const Region& no_limit,
                         const Region& limit) {
  const std::string name = precompression_label(precompression);
  const std::string color = series_style(index).color;
  draw_region(plot, no_limit, color, 0.0, std::string(name) + ", no spring limit", true);
  draw_region(plot, limit, color, 0.12, std::string(name) + ", spring limit", false);
}

}  // namespace seahop

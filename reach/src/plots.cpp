#include "seahop/reach/plots.h"

namespace seahop {

std::string family_color(MotionClass c) {
  switch (c) {
    case MotionClass::unit: return "#1f5fbf";
    case MotionClass::ramp: return "#2e9e44";
    case MotionClass::accel: return "#d62728";
    case MotionClass::none: return "#555555";
  }
  return "#000000";
}

SvgPlot apex_plot(const std::string& title) { return SvgPlot(title, "apex speed xdot [m/s]", "apex height y [m]"); }

void draw_region(SvgPlot& plot, const Region& r, const std::string& color, double fill_opacity,
                 const std::string& label, bool dashed) {
  bool first = true;
  for (const auto& piece : r.pieces()) {
    plot.polygon(piece.outer, color, fill_opacity, first ? label : "", dashed);
    first = false;
  }
}

void draw_family(SvgPlot& plot, const FamilyRegions& f, const std::string& color, const std::string& label,
                 bool no_limit, bool limit, bool points) {
  if (points) plot.points(admitted_apexes(f.points, false), color, 1.0);
  if (no_limit) draw_region(plot, f.concave[0], color, 0.06, label + " (no spring limit)", true);
  if (limit) draw_region(plot, f.concave[1], color, 0.35, label + " (spring limit)", false);
}

}  // namespace seahop

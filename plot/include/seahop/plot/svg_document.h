#pragma once
// Stacked panels: several plots one above the other in one SVG document.
#include <string>
#include <vector>

#include "seahop/plot/svg_plot.h"

namespace seahop {

// Panels with the same x-axis label share the union of their x ranges (unless a panel fixed its own).
std::string svg_document(std::vector<SvgPlot> panels, double width = 720, double panel_height = 420);

}  // namespace seahop

#pragma once
// Stacked panels: several plots one above the other in one SVG document.
#include <string>
#include <vector>

#include "seahop/plot/figure.h"
#include "seahop/plot/svg_plot.h"

namespace seahop {

// Panels with the same x-axis label share the union of their x ranges (unless a panel fixed its own); every
// frame starts at the same left edge. Sizes in points; a panel is taller where its legend went below it.
std::string svg_document(std::vector<SvgPlot> panels, double width, double panel_height);
// At the figure's width, each panel `panel_aspect` times as high.
std::string svg_document(std::vector<SvgPlot> panels, const FigureOptions& f = {}, double panel_aspect = 0.6);

}  // namespace seahop

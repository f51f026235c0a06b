#pragma once
// Pictures of reachable apex sets in the style of the paper's Figs. 4-6: apex speed on x, apex height on
// y, one colour per motion class (unit blue, ramp green, accelerated red).
#include <string>

#include "seahop/models/svg.h"
#include "seahop/reach/families.h"

namespace seahop {

std::string family_color(MotionClass c);
// An empty apex-state plot with the axes labelled.
SvgPlot apex_plot(const std::string& title);
// Draws a family: admitted points (no limit) as dots, the concave hull without the limit as a dashed
// outline, the hull with the spring limit filled. Either setting may be skipped.
void draw_family(SvgPlot& plot, const FamilyRegions& f, const std::string& color, const std::string& label,
                 bool no_limit = true, bool limit = true, bool points = true);
// Draws one region (all pieces) as a polygon.
void draw_region(SvgPlot& plot, const Region& r, const std::string& color, double fill_opacity,
                 const std::string& label, bool dashed);

}  // namespace seahop

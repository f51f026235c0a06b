#pragma once
// Pictures of reachable apex sets in the style of the paper's Figs. 4-6: apex speed on x, apex height on
// y, one colour per motion class (unit blue, ramp green, accelerated orange-red; seahop/plot/svg.h palette).
#include <string>

#include "seahop/plot/svg.h"
#include "seahop/reach/families.h"

namespace seahop {

std::string family_color(MotionClass c);
// An empty apex-state plot with the axes labelled.
SvgPlot apex_plot(const std::string& title);
// Draws a family: admitted points (no limit) as dots, the concave hull without the limit as a dashed
// outline, the hull with the spring limit filled. Either setting may be skipped.
void draw_family(SvgPlot& plot, const FamilyRegions& f, const std::string& color, const std::string& label,
                 bool no_limit = true, bool limit = true, bool points = true);
// Draws one region (all pieces) as a polygon; an empty region with a label becomes a legend note
// "LABEL: empty", so a figure says what it could not draw.
void draw_region(SvgPlot& plot, const Region& r, const std::string& color, double fill_opacity,
                 const std::string& label, bool dashed);
// "p = 2 cm": a precompression [m] as the figures name it.
std::string precompression_label(double precompression);
// One precompression of Figs. 5-6 in its own colour (series_style(index)): the region without the spring
// limit as a dashed outline, with it filled; both labelled with the value in cm.
void draw_precompression(SvgPlot& plot, size_t index, double precompression, const Region& no_limit,
                         const Region& limit);

}  // namespace seahop

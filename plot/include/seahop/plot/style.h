#pragma once
// Styles of the plotting layer: marker shapes, the style of a series, the palette every figure draws its
// series from, and the colours that carry one meaning across figures.
#include <cstddef>
#include <string>

namespace seahop {

enum class Marker { circle, square, triangle, diamond, cross };

struct Style {
  std::string color = "#000000";
  std::string dash;   // SVG stroke-dasharray ("" solid)
  double width = 1.5;  // line width, outline width of polygons, or marker radius of points [px]
  double opacity = 1.0;  // stroke/marker opacity; fill opacity of polygons
  Marker marker = Marker::circle;
};

// The i-th style of the palette: distinct colour, dash pattern and marker shape for i = 0..6, repeating
// after that (a figure with more series than that says which is which in its legend).
Style series_style(size_t i, double width = 1.5);

// Colours used for meaning across figures.
inline const char* kFailColor = "#c00000";  // failed nodes / infeasible
inline const char* kLimitColor = "#444444";  // reference limit lines

}  // namespace seahop

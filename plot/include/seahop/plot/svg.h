#pragma once
// The one plotting layer of seahop: a small, dependency-free SVG plotter used by every figure the library,
// the command and the examples write, so no plotting program has to be installed to look at a result.
//
// What every figure gets from it:
// - a legend entry for each labelled series, in a boxed legend on a white background, placed inside the
//   frame in the corner that hides the fewest data points (the box is sized from its text, so it never
//   clips; many entries flow into columns); where every corner hides data, the y axis gets headroom above
//   the data for the boxes;
// - series that differ in colour AND line style (series_style(i): a colour-blind-safe palette with one dash
//   pattern per colour), marker shapes for point series;
// - gaps: a non-finite point (NaN) ends a polyline and the next finite point starts a new one, so a curve
//   with no solution over an interval is not bridged by a straight line;
// - markers on the x axis for failed nodes (x_markers), horizontal/vertical reference lines across the
//   frame (hline/vline), a caption box of text lines (caption);
// - readable ticks: linear ticks at 1-2-5 steps with as many decimals as the step needs; logarithmic axes
//   with ticks at 1, 2 and 5 times a power of ten (only powers of ten over wide ranges);
// - stacked panels (svg_document) whose x-axis labels are the same share one x range.
//
// The SVG carries classes a test can read: the frame is <rect class="frame">, the legend
// <g class="legend"> with a <rect class="legend-box"> and one <g class="legend-entry"> per labelled series.
#include <string>
#include <utility>
#include <vector>

#include "seahop/base/geometry.h"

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

class SvgPlot {
 public:
  SvgPlot(std::string title, std::string x_label, std::string y_label);

  // Filled polygon (closed automatically). The legend swatch shows its fill and outline style.
  SvgPlot& polygon(const std::vector<Point2>& pts, const std::string& color, double fill_opacity = 0.25,
                   const std::string& label = "", bool dashed = false);
  SvgPlot& polygon(const std::vector<Point2>& pts, const Style& s, const std::string& label = "");
  // Polyline; NaN points make gaps.
  SvgPlot& line(const std::vector<Point2>& pts, const std::string& color, double width = 1.5,
                const std::string& label = "", bool dashed = false);
  SvgPlot& line(const std::vector<Point2>& pts, const Style& s, const std::string& label = "");
  // Markers (Style::marker; width is the radius).
  SvgPlot& points(const std::vector<Point2>& pts, const std::string& color, double radius = 1.5,
                  const std::string& label = "");
  SvgPlot& points(const std::vector<Point2>& pts, const Style& s, const std::string& label = "");
  // Markers on the bottom edge of the frame at the given x values (nodes where nothing was computed).
  SvgPlot& x_markers(const std::vector<double>& xs, const Style& s, const std::string& label = "");
  // Reference lines across the whole frame; their value is kept inside the axis range.
  SvgPlot& hline(double y, const Style& s, const std::string& label = "");
  SvgPlot& vline(double x, const Style& s, const std::string& label = "");
  // A legend entry with no series (e.g. "accel with limit: empty").
  SvgPlot& note(const std::string& text);
  // A boxed block of text lines (fitted values, settings), placed in a free corner.
  SvgPlot& caption(std::vector<std::string> lines);
  // Logarithmic axes (for Bode plots); non-positive values make gaps.
  SvgPlot& log_x(bool on = true);
  SvgPlot& log_y(bool on = true);
  // Fixes the x range (in data units) instead of fitting it to the data.
  SvgPlot& x_range(double lo, double hi);
  // The x range of the data (finite points, reference lines), lo > hi when empty.
  std::pair<double, double> data_x_range() const;
  const std::string& x_label() const { return x_label_; }
  bool is_log_x() const { return log_x_; }

  // The plot as an <svg> element of the given size in pixels.
  std::string render(double width = 720, double height = 540) const;

 private:
  // One rendering with `headroom` (a fraction of the data's y range) added above the data; *covered: how
  // many drawn points the legend and caption boxes hide.
  std::string render_with(double width, double height, double headroom, double* covered) const;
  struct Series {
    enum Kind { Polygon, Line, Points, XMarkers, HLine, VLine, Note } kind;
    std::vector<Point2> pts;
    Style style;
    std::string label;
  };
  std::string title_, x_label_, y_label_;
  std::vector<Series> series_;
  std::vector<std::string> caption_;
  bool log_x_ = false, log_y_ = false;
  bool fixed_x_ = false;
  double x_lo_ = 0, x_hi_ = 1;
};

// Several plots stacked vertically into one SVG document; panels with the same x-axis label share the
// union of their x ranges (unless a panel fixed its own).
std::string svg_document(std::vector<SvgPlot> panels, double width = 720, double panel_height = 420);

}  // namespace seahop

#pragma once
// SvgPlot: one panel of a figure, the series it draws and its axes (the behaviour every figure shares is
// described in seahop/plot/svg.h).
#include <string>
#include <utility>
#include <vector>

#include "seahop/base/geometry.h"
#include "seahop/plot/figure.h"
#include "seahop/plot/style.h"

namespace seahop {
namespace svg {
struct Axes;
}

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
  // Reference lines across the whole frame; their value is kept inside the axis range, unless it lies more
  // than a quarter of the data's span beyond the data: then the line is left out and its legend entry says
  // that it lies beyond the axis (a far limit would squeeze the data into a corner).
  SvgPlot& hline(double y, const Style& s, const std::string& label = "");
  SvgPlot& vline(double x, const Style& s, const std::string& label = "");
  // A legend entry with no series (e.g. "accel with limit: empty").
  SvgPlot& note(const std::string& text);
  // A boxed block of text lines (fitted values, settings), placed in a free corner.
  SvgPlot& caption(std::vector<std::string> lines);
  // Logarithmic axes (for Bode plots); non-positive values make gaps.
  SvgPlot& log_x(bool on = true);
  SvgPlot& log_y(bool on = true);
  // Region fills in the order they were added (the last on top) instead of largest first: for families the
  // caller orders, where one region's lobes lie inside another region that is smaller in all (largest
  // first would cover the lobes with the other's tint).
  SvgPlot& fills_in_order(bool on = true);
  // Leaves the x-axis label out (its ticks stay): stacked panels name a shared x axis once, at the bottom.
  SvgPlot& show_x_label(bool on);
  // Fixes the x range (in data units) instead of fitting it to the data.
  SvgPlot& x_range(double lo, double hi);
  // The x range of the data (finite points, reference lines), lo > hi when empty.
  std::pair<double, double> data_x_range() const;
  const std::string& x_label() const { return x_label_; }
  bool is_log_x() const { return log_x_; }

  // The plot as a whole figure: an <svg> of width x height points (its width and height attributes in
  // inches, one user unit a point), taller where the legend or caption went below the frame.
  std::string render(double width, double height) const;
  // At the figure's width, the height `aspect` times that.
  std::string render(const FigureOptions& f = {}, double aspect = 0.75) const;

  // For stacked documents: the panel's elements (no <svg> root) in a width x height box [pt], the frame's
  // left edge at least `min_left`; *used_height: the height with what went below the frame.
  std::string render_panel(double width, double height, double min_left, double* used_height) const;
  // The left margin this panel needs at that size (the document aligns its panels' frames).
  double left_margin(double width, double height) const;

 private:
  svg::Axes axes(double width, double height, double min_left) const;
  std::vector<bool> off_axis() const;  // per series: a reference line too far beyond the data to draw
  std::vector<std::string> title_lines(double width) const;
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
  bool show_x_label_ = true;
  bool fills_in_order_ = false;
  double x_lo_ = 0, x_hi_ = 1;
};

}  // namespace seahop

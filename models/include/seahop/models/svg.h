#pragma once
// A small, dependency-free SVG plotter: enough for the figures seahop writes (regions, trajectories,
// Bode magnitudes), so no plotting program has to be installed to look at a result.
#include <string>
#include <utility>
#include <vector>

namespace seahop {

using Point2 = std::pair<double, double>;

class SvgPlot {
 public:
  SvgPlot(std::string title, std::string x_label, std::string y_label);

  // Filled polygon (closed automatically).
  SvgPlot& polygon(const std::vector<Point2>& pts, const std::string& color, double fill_opacity = 0.25,
                   const std::string& label = "", bool dashed = false);
  SvgPlot& line(const std::vector<Point2>& pts, const std::string& color, double width = 1.5,
                const std::string& label = "", bool dashed = false);
  SvgPlot& points(const std::vector<Point2>& pts, const std::string& color, double radius = 1.5,
                  const std::string& label = "");
  // Logarithmic axes (for Bode plots); non-positive values are skipped.
  SvgPlot& log_x(bool on = true);
  SvgPlot& log_y(bool on = true);

  // The plot as an <svg> element of the given size in pixels.
  std::string render(double width = 720, double height = 540) const;

 private:
  struct Series {
    enum Kind { Polygon, Line, Points } kind;
    std::vector<Point2> pts;
    std::string color, label;
    double size, opacity;
    bool dashed;
  };
  std::string title_, x_label_, y_label_;
  std::vector<Series> series_;
  bool log_x_ = false, log_y_ = false;
};

// Several plots stacked vertically into one SVG document.
std::string svg_document(const std::vector<SvgPlot>& panels, double width = 720, double panel_height = 420);

}  // namespace seahop

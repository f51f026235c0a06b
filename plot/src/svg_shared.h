#pragma once
// What the files of the SVG layer share (private to plot/src): text and number formatting (svg_text.cpp),
// ticks and the axes of a panel (axes.cpp), markers and colours (style.cpp), the placement of the legend
// and caption boxes (legend.cpp) and the clip-path numbering of a document (svg_document.cpp).
#include <iosfwd>
#include <limits>
#include <string>
#include <vector>

#include "seahop/base/geometry.h"
#include "seahop/plot/style.h"

namespace seahop::svg {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Text sizes in points: a figure's user unit is 1 pt (its width and height attributes are in inches, its
// viewBox in points), so these are the sizes on paper at any --figure-width.
constexpr double kTitleFont = 9, kLabelFont = 8, kTickFont = 7.5, kLegendFont = 7.5;

// --- text (svg_text.cpp)
std::string esc(const std::string& s);  // XML escaping of text and attribute values
std::string px(double v);               // a coordinate [pt], one decimal
// Approximate rendered width of a text in a sans-serif font [pt].
double text_width(const std::string& s, double font);
// The words of `s` in lines of at most `width` [pt] at `font` (a word longer than that gets a line of its own).
std::vector<std::string> wrap_text(const std::string& s, double font, double width);
// The opening <svg> of a whole figure: width and height attributes in inches, a viewBox in points.
std::string svg_root(double width_pt, double height_pt);

// --- ticks and axes (axes.cpp)
struct Tick {
  double pos;  // transformed axis value
  std::string label;
};
std::vector<Tick> linear_ticks(double lo, double hi, int n);
std::vector<Tick> log_ticks(double lo, double hi);  // lo, hi are log10 values

// One panel's axes: ranges in transformed units (log10 on a log axis), the frame in pixels, the ticks.
struct Axes {
  double x0, x1, y0, y1;
  double ml, mt, W, H;  // frame: left and top margin, width and height [pt]
  std::vector<Tick> xt, yt;
  std::vector<std::string> x_label, y_label;  // the axis labels in lines (a long one wraps along the frame)
  double sx(double X) const { return ml + (X - x0) / (x1 - x0) * W; }  // transformed value -> pixel
  double sy(double Y) const { return mt + (y1 - Y) / (y1 - y0) * H; }
};
// From the range of the data (lo > hi where there is none): fallbacks for empty and zero-width ranges, a
// margin around the data (on x only where pad_x), then the ticks and the margins they need in a width x
// height panel whose title takes `top` [pt]; the left margin is at least `min_left` (stacked panels align
// their frames).
Axes make_axes(double x0, double x1, double y0, double y1, bool pad_x, bool log_x, bool log_y, double width,
               double height, double top, const std::string& x_label, const std::string& y_label,
               double min_left = 0);
// Grid lines, tick labels and the two axis labels.
void write_axes(std::ostream& o, const Axes& a);

// --- markers and colours (style.cpp)
// "#rrggbb" at fill opacity `a` over a white page, as an opaque colour; other colour texts as they are.
std::string tint(const std::string& color, double a);
std::string marker_svg(Marker m, double x, double y, double r, const std::string& color, double opacity);
std::string dash_attr(const Style& s);  // the stroke-dasharray attribute, "" for a solid line

// --- legend and caption boxes (legend.cpp)
struct Box {
  double x, y, w, h;
  bool contains(double X, double Y) const { return X >= x && X <= x + w && Y >= y && Y <= y + h; }
  bool overlaps(const Box& b) const { return x < b.x + b.w && b.x < x + w && y < b.y + b.h && b.y < y + h; }
};

// Puts boxes inside the frame at a corner (or edge centre) where they hide nothing drawn (no point, no
// curve, no region's inside) and no box placed before; where every such place hides something, below the
// panel, under the x-axis label, where the panel grows to hold it (the axes never stretch to make room).
class BoxPlacer {
 public:
  // drawn: points along everything drawn in the frame [pt]; fills: the filled polygons [pt].
  BoxPlacer(const Axes& frame, double panel_width, double panel_height, const std::vector<Point2>& drawn,
            const std::vector<std::vector<Point2>>& fills)
      : a_(frame), width_(panel_width), bottom_(panel_height), drawn_(drawn), fills_(fills) {}
  // A box of w x h inside the frame, or false where every place hides something.
  bool place_inside(double w, double h, Box* b);
  // A box of w x h below everything placed so far.
  Box place_below(double w, double h);
  const Axes& frame() const { return a_; }
  double panel_width() const { return width_; }
  double bottom() const { return bottom_; }  // the panel's height with the boxes below it

 private:
  bool hides_something(const Box& b) const;
  const Axes& a_;
  double width_, bottom_;
  const std::vector<Point2>& drawn_;
  const std::vector<std::vector<Point2>>& fills_;
  std::vector<Box> taken_;
};

// What a legend entry shows left of its label.
enum class Swatch { fill, line, marker, none };
struct LegendEntry {
  Swatch swatch;
  const Style* style;
  const std::string* label;
};
void write_legend(std::ostream& o, const std::vector<LegendEntry>& entries, BoxPlacer& placer);
void write_caption(std::ostream& o, const std::vector<std::string>& lines, BoxPlacer& placer);

// --- clip paths (svg_document.cpp)
// Clip-path ids are unique within one SVG document and the same for the same figure, however many figures
// this thread drew before (the Python module draws many in one process): numbered from 1 per document.
void reset_clip_ids();  // at the start of a document
std::string next_clip_id();

}  // namespace seahop::svg

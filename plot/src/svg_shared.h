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
constexpr double kFont = 12, kLegendFont = 11;

// --- text (svg_text.cpp)
std::string esc(const std::string& s);  // XML escaping of text and attribute values
std::string px(double v);               // a pixel coordinate, one decimal
// Approximate rendered width of a text in a sans-serif font [px].
double text_width(const std::string& s, double font);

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
  double ml, mt, W, H;  // frame: left and top margin, width and height [px]
  std::vector<Tick> xt, yt;
  double sx(double X) const { return ml + (X - x0) / (x1 - x0) * W; }  // transformed value -> pixel
  double sy(double Y) const { return mt + (y1 - Y) / (y1 - y0) * H; }
};
// From the range of the data (lo > hi where there is none): fallbacks for empty and zero-width ranges, a
// margin around the data (on x only where pad_x), `headroom` (a fraction of the y range) above the data,
// then the ticks and the margins they need in a width x height panel.
Axes make_axes(double x0, double x1, double y0, double y1, bool pad_x, bool log_x, bool log_y, double headroom,
               double width, double height);
// Grid lines, tick labels and the two axis labels.
void write_axes(std::ostream& o, const Axes& a, double height, const std::string& x_label,
                const std::string& y_label);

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

// Puts boxes inside the frame, each at the corner (or edge centre) that covers the fewest drawn points and
// no box placed before; adds the points each one covers to *covered.
class BoxPlacer {
 public:
  BoxPlacer(const Axes& frame, const std::vector<Point2>& drawn, double* covered)
      : a_(frame), drawn_(drawn), covered_(covered) {}
  Box place(double w, double h);
  const Axes& frame() const { return a_; }

 private:
  const Axes& a_;
  const std::vector<Point2>& drawn_;
  double* covered_;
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
int clip_id_base();              // the first id of the next figure, less one
void rewind_clip_ids(int base);  // every rendering attempt of one figure numbers from the same base
std::string next_clip_id();

}  // namespace seahop::svg

#pragma once
// A figure's size on paper and the file formats it is written in. Every figure is drawn in points (1/72 in)
// at its width in inches, so that text sizes are the sizes on paper: 9 pt titles, 8 pt axis labels, 7.5 pt
// tick labels and legends, at any width. PDF and PNG are rendered from the SVG by librsvg and cairo.
#include <string>
#include <utility>
#include <vector>

namespace seahop {

enum class FigureFormat { svg, pdf, png };

struct FigureOptions {
  double width_in = 3.5;  // a journal column
  std::vector<FigureFormat> formats{FigureFormat::svg};
  double dpi = 300;  // PNG pixels per inch
  double width_pt() const { return 72.0 * width_in; }
};

// The widest figure accepted [in] (a page is at most about 17 in wide).
constexpr double kMaxFigureWidthIn = 20;

// "svg", "pdf", "png".
const char* to_string(FigureFormat f);
// false for another text.
bool parse_figure_format(const std::string& text, FigureFormat* f);

// An SVG figure rendered by librsvg into a cairo PDF surface of its size in points, or into an image of
// its width in inches times `dpi` pixels (PNG). Throws std::runtime_error where librsvg cannot read it.
std::string svg_to_pdf(const std::string& svg);
std::string svg_to_png(const std::string& svg, double dpi);

// The files of one figure: for the name "region.svg", ("region.svg", svg), ("region.pdf", ...), ... in the
// formats of `f`, in its order.
std::vector<std::pair<std::string, std::string>> figure_files(const std::string& svg_name, const std::string& svg,
                                                              const FigureOptions& f);

}  // namespace seahop

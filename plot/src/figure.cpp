// Figure formats: their names and the files of one figure in each requested format.
#include "seahop/plot/figure.h"

namespace seahop {

const char* to_string(FigureFormat f) {
  switch (f) {
    case FigureFormat::svg: return "svg";
    case FigureFormat::pdf: return "pdf";
    case FigureFormat::png: return "png";
  }
  return "svg";
}

bool parse_figure_format(const std::string& text, FigureFormat* f) {
  for (FigureFormat g : {FigureFormat::svg, FigureFormat::pdf, FigureFormat::png})
    if (text == to_string(g)) {
      *f = g;
      return true;
    }
  return false;
}

std::vector<std::pair<std::string, std::string>> figure_files(const std::string& svg_name, const std::string& svg,
                                                              const FigureOptions& f) {
  const size_t dot = svg_name.rfind('.');
  const std::string stem = dot == std::string::npos ? svg_name : svg_name.substr(0, dot);
  std::vector<std::pair<std::string, std::string>> out;
  for (FigureFormat g : f.formats) {
    const std::string name = stem + "." + to_string(g);
    if (g == FigureFormat::svg) out.emplace_back(name, svg);
    else if (g == FigureFormat::pdf) out.emplace_back(name, svg_to_pdf(svg));
    else out.emplace_back(name, svg_to_png(svg, f.dpi));
  }
  return out;
}

}  // namespace seahop

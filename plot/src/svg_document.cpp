// The stacked document: panels one above the other in one SVG, sharing x ranges, with clip-path ids
// numbered through the document.
#include "seahop/plot/svg_document.h"

#include <algorithm>
#include <sstream>

#include "svg_shared.h"

namespace seahop {
namespace svg {
namespace {

thread_local int t_clip_counter = 0;
thread_local bool t_in_document = false;

}  // namespace

int clip_id_base() { return t_in_document ? t_clip_counter : 0; }
void rewind_clip_ids(int base) { t_clip_counter = base; }
std::string next_clip_id() { return "frame" + std::to_string(++t_clip_counter); }

}  // namespace svg

std::string svg_document(std::vector<SvgPlot> panels, double width, double panel_height) {
  // Panels with the same x label share the union of their x ranges (computed before any is changed).
  std::vector<std::pair<double, double>> own;
  for (const auto& q : panels) own.push_back(q.data_x_range());
  for (size_t i = 0; i < panels.size(); ++i) {
    double lo = svg::kInf, hi = -svg::kInf;
    int n = 0;
    for (size_t j = 0; j < panels.size(); ++j)
      if (panels[j].x_label() == panels[i].x_label() && own[j].first <= own[j].second)
        lo = std::min(lo, own[j].first), hi = std::max(hi, own[j].second), ++n;
    if (n > 1 && lo < hi) {
      const double pad = panels[i].is_log_x() ? 0.0 : 0.03 * (hi - lo);
      panels[i].x_range(lo - pad, hi + pad);
    }
  }
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << width << "\" height=\""
    << panel_height * panels.size() << "\">\n";
  svg::t_in_document = true;
  svg::t_clip_counter = 0;
  for (size_t i = 0; i < panels.size(); ++i) {
    std::string inner = panels[i].render(width, panel_height);
    o << "<g transform=\"translate(0," << panel_height * i << ")\">\n" << inner << "</g>\n";
  }
  svg::t_in_document = false;
  o << "</svg>\n";
  return o.str();
}

}  // namespace seahop

// The stacked document: panels one above the other in one SVG, sharing x ranges and the left edge of their
// frames, with clip-path ids numbered through the document.
#include "seahop/plot/svg_document.h"

#include <algorithm>
#include <sstream>

#include "svg_shared.h"

namespace seahop {
namespace svg {
namespace {

thread_local int t_clip_counter = 0;

}  // namespace

void reset_clip_ids() { t_clip_counter = 0; }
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
  // A shared x axis is named once, under the lowest of consecutive panels that share it.
  for (size_t i = 0; i + 1 < panels.size(); ++i)
    if (panels[i + 1].x_label() == panels[i].x_label()) panels[i].show_x_label(false);
  // One left edge for every frame, so that shared x axes line up.
  double left = 0;
  for (const auto& q : panels) left = std::max(left, q.left_margin(width, panel_height));
  std::ostringstream body;
  svg::reset_clip_ids();
  double y = 0;
  for (const auto& q : panels) {
    double used = panel_height;
    const std::string inner = q.render_panel(width, panel_height, left, &used);
    body << "<g class=\"panel\" transform=\"translate(0," << svg::px(y) << ")\">\n" << inner << "</g>\n";
    y += used;
  }
  return svg::svg_root(width, y) + body.str() + "</svg>\n";
}

std::string svg_document(std::vector<SvgPlot> panels, const FigureOptions& f, double panel_aspect) {
  return svg_document(std::move(panels), f.width_pt(), panel_aspect * f.width_pt());
}

}  // namespace seahop

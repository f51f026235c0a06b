// Legend placement: the legend and the caption are boxes inside the frame, each in the corner that hides
// the fewest data points, sized from their text (never clipped), the legend flowing into columns.
#include <algorithm>
#include <ostream>

#include "svg_shared.h"

namespace seahop::svg {

Box BoxPlacer::place(double w, double h) {
  const double ml = a_.ml, mt = a_.mt, W = a_.W, H = a_.H;
  const double m = 8;
  w = std::min(w, W - 2 * m);
  h = std::min(h, H - 2 * m);
  const Box corners[] = {{ml + W - w - m, mt + m, w, h},
                         {ml + m, mt + m, w, h},
                         {ml + W - w - m, mt + H - h - m, w, h},
                         {ml + m, mt + H - h - m, w, h},
                         {ml + (W - w) / 2, mt + m, w, h},
                         {ml + (W - w) / 2, mt + H - h - m, w, h}};
  Box best = corners[0];
  double best_cost = kInf;
  for (const Box& b : corners) {
    double cost = 0;
    for (const auto& q : drawn_)
      if (b.contains(q.first, q.second)) cost += 1;
    for (const Box& t : taken_)
      if (b.overlaps(t)) cost += 1e9;
    if (cost < best_cost) best_cost = cost, best = b;
  }
  *covered_ += best_cost;
  taken_.push_back(best);
  return best;
}

void write_legend(std::ostream& o, const std::vector<LegendEntry>& entries, BoxPlacer& placer) {
  if (entries.empty()) return;
  const double W = placer.frame().W, H = placer.frame().H;
  const double row = kLegendFont + 5, swatch = 26, pad = 6;
  double label_w = 0;
  for (const LegendEntry& e : entries) label_w = std::max(label_w, text_width(*e.label, kLegendFont));
  const double col_w = swatch + 6 + label_w + pad;
  const int per_col = std::max(1, int((H - 16 - 2 * pad) / row));
  const int cols = std::min<int>(int(entries.size() + per_col - 1) / per_col, std::max(1, int((W - 16) / col_w)));
  const int rows = int(entries.size() + cols - 1) / cols;
  const Box b = placer.place(cols * col_w + pad, rows * row + 2 * pad - 3);
  o << "<g class=\"legend\" font-size=\"" << kLegendFont << "\">\n<rect class=\"legend-box\" x=\"" << px(b.x)
    << "\" y=\"" << px(b.y) << "\" width=\"" << px(b.w) << "\" height=\"" << px(b.h)
    << "\" fill=\"white\" fill-opacity=\"0.9\" stroke=\"#777\" stroke-width=\"0.8\"/>\n";
  for (size_t i = 0; i < entries.size(); ++i) {
    const LegendEntry& e = entries[i];
    const Style& st = *e.style;
    const double cx = b.x + pad + double(i / rows) * col_w, cy = b.y + pad + double(i % rows) * row + row / 2 - 1;
    o << "<g class=\"legend-entry\" data-label=\"" << esc(*e.label) << "\">";
    switch (e.swatch) {
      case Swatch::fill:
        o << "<rect x=\"" << px(cx) << "\" y=\"" << px(cy - 5) << "\" width=\"" << px(swatch - 4)
          << "\" height=\"10\" fill=\"" << (st.opacity > 0 ? tint(st.color, st.opacity) : "none")
          << "\" stroke=\"" << st.color << "\" stroke-width=\"" << px(std::max(1.2, st.width)) << "\""
          << dash_attr(st) << "/>";
        break;
      case Swatch::line:
        o << "<line x1=\"" << px(cx) << "\" y1=\"" << px(cy) << "\" x2=\"" << px(cx + swatch - 4) << "\" y2=\""
          << px(cy) << "\" stroke=\"" << st.color << "\" stroke-width=\"" << px(std::max(1.5, st.width)) << "\""
          << dash_attr(st) << "/>";
        break;
      case Swatch::marker:
        o << marker_svg(st.marker, cx + swatch / 2 - 2, cy, std::max(3.0, std::min(5.0, st.width)), st.color, 1.0);
        break;
      case Swatch::none:
        break;
    }
    o << "<text x=\"" << px(cx + (e.swatch == Swatch::none ? 0 : swatch + 2)) << "\" y=\"" << px(cy + 4) << "\">"
      << esc(*e.label) << "</text></g>\n";
  }
  o << "</g>\n";
}

void write_caption(std::ostream& o, const std::vector<std::string>& lines, BoxPlacer& placer) {
  if (lines.empty()) return;
  const double row = kLegendFont + 5, pad = 6;
  double w = 0;
  for (const auto& l : lines) w = std::max(w, text_width(l, kLegendFont));
  const Box b = placer.place(w + 2 * pad, lines.size() * row + 2 * pad - 3);
  o << "<g class=\"caption\" font-size=\"" << kLegendFont << "\">\n<rect class=\"caption-box\" x=\"" << px(b.x)
    << "\" y=\"" << px(b.y) << "\" width=\"" << px(b.w) << "\" height=\"" << px(b.h)
    << "\" fill=\"white\" fill-opacity=\"0.9\" stroke=\"#777\" stroke-width=\"0.8\"/>\n";
  for (size_t i = 0; i < lines.size(); ++i)
    o << "<text x=\"" << px(b.x + pad) << "\" y=\"" << px(b.y + pad + i * row + row / 2 + 3) << "\">" << esc(lines[i])
      << "</text>\n";
  o << "</g>\n";
}

}  // namespace seahop::svg

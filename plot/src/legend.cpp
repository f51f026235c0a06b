// Legend placement: the legend and the caption are boxes sized from their text (never clipped), each
// inside the frame where it hides nothing that is drawn, else below the panel; the legend flows into
// columns.
#include <algorithm>
#include <ostream>

#include "svg_shared.h"

namespace seahop::svg {
namespace {

constexpr double kMargin = 3;  // between a box and the frame [pt]

// Even-odd point-in-polygon test.
bool inside_polygon(const std::vector<Point2>& poly, double x, double y) {
  bool in = false;
  for (size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const auto& a = poly[i];
    const auto& b = poly[j];
    if ((a.second > y) != (b.second > y) && x < (b.first - a.first) * (y - a.second) / (b.second - a.second) + a.first)
      in = !in;
  }
  return in;
}

}  // namespace

bool BoxPlacer::hides_something(const Box& b) const {
  for (const Box& t : taken_)
    if (b.overlaps(t)) return true;
  const Box grown{b.x - 1.5, b.y - 1.5, b.w + 3, b.h + 3};
  for (const auto& q : drawn_)
    if (grown.contains(q.first, q.second)) return true;
  // A region's inside shows no points of its own: sample the box over it.
  for (const auto& f : fills_)
    for (int i = 0; i <= 4; ++i)
      for (int j = 0; j <= 4; ++j)
        if (inside_polygon(f, b.x + b.w * i / 4, b.y + b.h * j / 4)) return true;
  return false;
}

bool BoxPlacer::place_inside(double w, double h, Box* out) {
  const double ml = a_.ml, mt = a_.mt, W = a_.W, H = a_.H, m = kMargin;
  if (w > W - 2 * m || h > H - 2 * m) return false;
  const Box places[] = {{ml + W - w - m, mt + m, w, h},           {ml + m, mt + m, w, h},
                        {ml + W - w - m, mt + H - h - m, w, h},   {ml + m, mt + H - h - m, w, h},
                        {ml + (W - w) / 2, mt + m, w, h},         {ml + (W - w) / 2, mt + H - h - m, w, h},
                        {ml + W - w - m, mt + (H - h) / 2, w, h}, {ml + m, mt + (H - h) / 2, w, h}};
  for (const Box& b : places)
    if (!hides_something(b)) {
      taken_.push_back(b);
      *out = b;
      return true;
    }
  return false;
}

Box BoxPlacer::place_below(double w, double h) {
  const Box b{std::max(kMargin, (width_ - w) / 2), bottom_ + 1, w, h};
  bottom_ = b.y + h + 4;
  taken_.push_back(b);
  return b;
}

namespace {

// The box of a legend and where its entries go: entry i at column col[i], first line at row[i].
struct Layout {
  Box box;
  std::vector<int> col, row;
};
constexpr double kRow = kLegendFont + 2.5, kSwatch = 13, kPad = 4;

// Entries of `lines[i]` lines each, column by column in their order, about the same lines in each column.
int fill_columns(const std::vector<size_t>& lines, int cols, Layout* l) {
  size_t total = 0;
  for (size_t n : lines) total += n;
  const size_t per_col = (total + cols - 1) / cols;
  l->col.assign(lines.size(), 0), l->row.assign(lines.size(), 0);
  int c = 0, r = 0, rows = 0;
  for (size_t i = 0; i < lines.size(); ++i) {
    if (r > 0 && size_t(r) + lines[i] > per_col && c + 1 < cols) ++c, r = 0;
    l->col[i] = c, l->row[i] = r;
    r += int(lines[i]);
    rows = std::max(rows, r);
  }
  return rows;
}

// Inside the frame in one column (or two where one is too tall), else below the panel in as many columns as
// its width holds.
Layout layout(BoxPlacer& placer, const std::vector<size_t>& lines, double col_w) {
  Layout l;
  const int max_cols = std::max(1, int((placer.frame().W - 2 * kMargin - kPad) / col_w));
  for (int cols = 1; cols <= std::min(2, max_cols); ++cols) {
    const int rows = fill_columns(lines, cols, &l);
    if (placer.place_inside(cols * col_w + kPad, rows * kRow + 2 * kPad - 2, &l.box)) return l;
  }
  const int cols = std::max(1, std::min<int>(int(lines.size()), int((placer.panel_width() - 2 * kMargin - kPad) / col_w)));
  const int rows = fill_columns(lines, cols, &l);
  int used = 0;
  for (int c : l.col) used = std::max(used, c + 1);
  l.box = placer.place_below(used * col_w + kPad, rows * kRow + 2 * kPad - 2);
  return l;
}

void write_box(std::ostream& o, const char* cls, const Box& b) {
  o << "<rect class=\"" << cls << "\" x=\"" << px(b.x) << "\" y=\"" << px(b.y) << "\" width=\"" << px(b.w)
    << "\" height=\"" << px(b.h) << "\" fill=\"white\" fill-opacity=\"0.9\" stroke=\"#777\" stroke-width=\"0.5\"/>\n";
}

}  // namespace

void write_legend(std::ostream& o, const std::vector<LegendEntry>& entries, BoxPlacer& placer) {
  if (entries.empty()) return;
  // A label wider than the figure leaves room for wraps onto more lines.
  const double max_label = placer.panel_width() - 2 * kMargin - 2 * kPad - kSwatch - 2;
  std::vector<std::vector<std::string>> text;
  std::vector<size_t> lines;
  double label_w = 0;
  for (const LegendEntry& e : entries) {
    text.push_back(wrap_text(*e.label, kLegendFont, max_label));
    lines.push_back(text.back().size());
    for (const auto& t : text.back()) label_w = std::max(label_w, text_width(t, kLegendFont));
  }
  const double col_w = kSwatch + 2 + label_w + kPad;
  const Layout l = layout(placer, lines, col_w);
  const Box& b = l.box;
  o << "<g class=\"legend\">\n";
  write_box(o, "legend-box", b);
  for (size_t i = 0; i < entries.size(); ++i) {
    const LegendEntry& e = entries[i];
    const Style& st = *e.style;
    const double cx = b.x + kPad + l.col[i] * col_w, cy = b.y + kPad + l.row[i] * kRow + kRow / 2 - 1;
    o << "<g class=\"legend-entry\" data-label=\"" << esc(*e.label) << "\">";
    switch (e.swatch) {
      case Swatch::fill:
        if (!(st.opacity > 0)) {  // an outline only: its dash pattern reads on a line, not round a small box
          o << "<line x1=\"" << px(cx) << "\" y1=\"" << px(cy) << "\" x2=\"" << px(cx + kSwatch - 2) << "\" y2=\""
            << px(cy) << "\" stroke=\"" << st.color << "\" stroke-width=\"" << px(std::max(0.8, st.width)) << "\""
            << dash_attr(st) << "/>";
          break;
        }
        o << "<rect x=\"" << px(cx) << "\" y=\"" << px(cy - 3) << "\" width=\"" << px(kSwatch - 2)
          << "\" height=\"6\" fill=\"" << (st.opacity > 0 ? tint(st.color, st.opacity) : "none") << "\" stroke=\""
          << st.color << "\" stroke-width=\"" << px(std::max(0.8, st.width)) << "\"" << dash_attr(st) << "/>";
        break;
      case Swatch::line:
        o << "<line x1=\"" << px(cx) << "\" y1=\"" << px(cy) << "\" x2=\"" << px(cx + kSwatch - 2) << "\" y2=\""
          << px(cy) << "\" stroke=\"" << st.color << "\" stroke-width=\"" << px(std::max(0.8, st.width)) << "\""
          << dash_attr(st) << "/>";
        break;
      case Swatch::marker:
        // Drawn like the series' markers (their size and opacity); small ones as a little cloud of three.
        if (st.width < 2 && st.marker == Marker::circle)
          for (double dx : {0.2, 0.5, 0.8})
            o << marker_svg(st.marker, cx + dx * (kSwatch - 2), cy + (dx == 0.5 ? -1.2 : 1.0), st.width, st.color,
                            st.opacity);
        else
          o << marker_svg(st.marker, cx + kSwatch / 2 - 1, cy, st.width, st.color, st.opacity);
        break;
      case Swatch::none:
        break;
    }
    for (size_t k = 0; k < text[i].size(); ++k)
      o << "<text x=\"" << px(cx + kSwatch + 1) << "\" y=\""
        << px(cy + k * kRow + 0.35 * kLegendFont) << "\" font-size=\"" << px(kLegendFont) << "\">" << esc(text[i][k])
        << "</text>";
    o << "</g>\n";
  }
  o << "</g>\n";
}

void write_caption(std::ostream& o, const std::vector<std::string>& lines, BoxPlacer& placer) {
  if (lines.empty()) return;
  double w = 0;
  for (const auto& l : lines) w = std::max(w, text_width(l, kLegendFont));
  Box b;
  const double bw = w + 2 * kPad, bh = lines.size() * kRow + 2 * kPad - 2;
  if (!placer.place_inside(bw, bh, &b)) b = placer.place_below(bw, bh);
  o << "<g class=\"caption\">\n";
  write_box(o, "caption-box", b);
  for (size_t i = 0; i < lines.size(); ++i)
    o << "<text x=\"" << px(b.x + kPad) << "\" y=\"" << px(b.y + kPad + i * kRow + kRow / 2 + 0.35 * kLegendFont - 1)
      << "\" font-size=\"" << px(kLegendFont) << "\">" << esc(lines[i]) << "</text>\n";
  o << "</g>\n";
}

}  // namespace seahop::svg

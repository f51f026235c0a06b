// Ticks and axes of a panel: 1-2-5 linear ticks with the decimals their step needs, 1-2-5 log ticks, the
// axis ranges with their margins, and the frame the tick labels leave.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <ostream>

#include "svg_shared.h"

namespace seahop::svg {
namespace {

// "Nice" tick step (1, 2 or 5 times a power of ten) for about `n` ticks over [lo, hi]: the one nearest to
// span / n on a log scale (rounding up only would halve the ticks of a small panel).
double tick_step(double lo, double hi, int n) {
  const double raw = (hi - lo) / std::max(1, n);
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  double best = mag;
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (std::fabs(std::log(m * mag / raw)) < std::fabs(std::log(best / raw))) best = m * mag;
  return best;
}

// A tick label with exactly the decimals the step needs (0.1 steps: "0.3", not "0.300000000004").
std::string tick_label(double v, double step) {
  const int decimals = std::max(0, int(-std::floor(std::log10(step) + 1e-9)));
  char buf[40];
  if (std::fabs(v) < 0.5 * step) v = 0.0;
  if (std::fabs(v) >= 1e6 || (std::fabs(v) > 0 && std::fabs(v) < 1e-4))
    std::snprintf(buf, sizeof buf, "%.3g", v);
  else
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

std::string log_tick_label(double v) {
  char buf[40];
  if (v >= 1e-3 && v < 1e5) {
    const int decimals = std::max(0, int(-std::floor(std::log10(v) + 1e-9)));
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  } else {
    std::snprintf(buf, sizeof buf, "%.0e", v);
  }
  return buf;
}

}  // namespace

std::vector<Tick> linear_ticks(double lo, double hi, int n) {
  std::vector<Tick> t;
  const double d = tick_step(lo, hi, n);
  for (double k = std::ceil(lo / d - 1e-9); k * d <= hi + 1e-9 * d; k += 1) t.push_back({k * d, tick_label(k * d, d)});
  return t;
}

// 1-2-5 per decade over up to four decades, powers of ten (or every other) above.
std::vector<Tick> log_ticks(double lo, double hi) {
  std::vector<Tick> t;
  const double decades = hi - lo;
  const int every = decades > 8 ? 2 : 1;
  const std::vector<double> mantissas = decades <= 1.2 ? std::vector<double>{1, 1.5, 2, 3, 5, 7}
                                        : decades <= 4 ? std::vector<double>{1, 2, 5}
                                                       : std::vector<double>{1};
  for (int e = int(std::floor(lo)); e <= int(std::ceil(hi)); ++e) {
    if (e % every) continue;
    for (double m : mantissas) {
      const double v = m * std::pow(10.0, e), l = std::log10(v);
      if (l >= lo - 1e-9 && l <= hi + 1e-9) t.push_back({l, log_tick_label(v)});
    }
  }
  return t;
}

Axes make_axes(double x0, double x1, double y0, double y1, bool pad_x, bool log_x, bool log_y, double width,
               double height, double top, const std::string& x_label, const std::string& y_label, double min_left) {
  if (!std::isfinite(x0) || !std::isfinite(x1)) x0 = 0, x1 = 1;
  if (!std::isfinite(y0)) y0 = 0, y1 = 1;
  if (x1 - x0 < 1e-12) x0 -= 0.5, x1 += 0.5;
  if (y1 - y0 < 1e-12) y0 -= 0.5, y1 += 0.5;
  // Margins of a few per cent of the data's span, so no point sits on the frame; the axes never stretch
  // further (a legend that finds no free place goes below the panel instead).
  if (pad_x) {
    const double pad = 0.03 * (x1 - x0);
    x0 -= pad, x1 += pad;
  }
  {
    const double pad = 0.05 * (y1 - y0);
    y0 -= pad, y1 += pad;
  }
  Axes a;
  a.x0 = x0, a.x1 = x1, a.y0 = y0, a.y1 = y1;
  a.mt = top;
  // The x label wraps at the frame's width (estimated before the left margin is known).
  a.x_label = x_label.empty() ? std::vector<std::string>{} : wrap_text(x_label, kLabelFont, width - 50);
  const double mr = 10, mb = kTickFont + a.x_label.size() * (kLabelFont + 2) + 9;
  a.H = height - a.mt - mb;
  a.yt = log_y ? log_ticks(y0, y1) : linear_ticks(y0, y1, std::max(4, int(a.H / 22)));
  // The left margin fits the widest y tick label and the rotated axis label, in lines along the frame.
  double ytw = 0;
  for (const auto& t : a.yt) ytw = std::max(ytw, text_width(t.label, kTickFont));
  a.y_label = wrap_text(y_label, kLabelFont, a.H);
  a.ml = std::max({min_left, 24.0, ytw + a.y_label.size() * (kLabelFont + 1.5) + 8});
  a.W = width - a.ml - mr;
  a.xt = log_x ? log_ticks(x0, x1) : linear_ticks(x0, x1, std::max(3, int(a.W / 40)));
  return a;
}

void write_axes(std::ostream& o, const Axes& a) {
  const double ml = a.ml, mt = a.mt, W = a.W, H = a.H;
  const std::string tick_font = " font-size=\"" + px(kTickFont) + "\"";
  // A tick label that would run over its neighbour is left out.
  double last_label_end = -kInf;
  for (const auto& t : a.xt) {
    const double X = a.sx(t.pos);
    o << "<line x1=\"" << px(X) << "\" y1=\"" << px(mt) << "\" x2=\"" << px(X) << "\" y2=\"" << px(mt + H)
      << "\" stroke=\"#e4e4e4\" stroke-width=\"0.5\"/>";
    const double w = text_width(t.label, kTickFont);
    if (X - w / 2 > last_label_end + 3) {
      o << "<text x=\"" << px(X) << "\" y=\"" << px(mt + H + kTickFont + 3) << "\" text-anchor=\"middle\""
        << tick_font << ">" << t.label << "</text>";
      last_label_end = X + w / 2;
    }
    o << "\n";
  }
  for (const auto& t : a.yt) {
    const double Y = a.sy(t.pos);
    o << "<line x1=\"" << px(ml) << "\" y1=\"" << px(Y) << "\" x2=\"" << px(ml + W) << "\" y2=\"" << px(Y)
      << "\" stroke=\"#e4e4e4\" stroke-width=\"0.5\"/><text x=\"" << px(ml - 3) << "\" y=\"" << px(Y + 0.35 * kTickFont)
      << "\" text-anchor=\"end\"" << tick_font << ">" << t.label << "</text>\n";
  }
  const std::string label_font = " font-size=\"" + px(kLabelFont) + "\"";
  for (size_t i = 0; i < a.x_label.size(); ++i)
    o << "<text x=\"" << px(ml + W / 2) << "\" y=\"" << px(mt + H + kTickFont + kLabelFont + 7 + i * (kLabelFont + 2))
      << "\" text-anchor=\"middle\"" << label_font << ">" << esc(a.x_label[i]) << "</text>\n";
  for (size_t i = 0; i < a.y_label.size(); ++i)
    o << "<text transform=\"translate(" << px(kLabelFont + 1 + i * (kLabelFont + 1.5)) << "," << px(mt + H / 2)
      << ") rotate(-90)\" text-anchor=\"middle\"" << label_font << ">" << esc(a.y_label[i]) << "</text>\n";
}

}  // namespace seahop::svg

// Text in the SVG: escaping, coordinates, the width a label takes, wrapped titles and the figure's root.
#include <cmath>
#include <cstdio>

#include "svg_shared.h"

namespace seahop::svg {

std::string esc(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

// Coordinates in points: one decimal (0.035 mm) is below what a printer resolves and keeps big figures small.
std::string px(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

// The legend box and the title are sized from this: 0.58 em a code point is above DejaVu Sans' mean over
// the letters, digits and spaces of labels (digits alone are 0.64 em, hence the few per cent of slack the
// boxes carry).
double text_width(const std::string& s, double font) {
  double n = 0;
  for (unsigned char c : s)
    if ((c & 0xC0) != 0x80) n += 1;  // count UTF-8 code points
  return 0.58 * font * n;
}

std::vector<std::string> wrap_text(const std::string& s, double font, double width) {
  std::vector<std::string> lines;
  std::string line, word;
  auto flush_word = [&] {
    if (word.empty()) return;
    if (!line.empty() && text_width(line + " " + word, font) > width) lines.push_back(line), line.clear();
    line += (line.empty() ? "" : " ") + word;
    word.clear();
  };
  for (char c : s) {
    if (c == ' ') flush_word();
    else word += c;
  }
  flush_word();
  if (!line.empty() || lines.empty()) lines.push_back(line);
  return lines;
}

std::string svg_root(double width_pt, double height_pt) {
  // The viewBox is written with one decimal; the size in inches is that same extent.
  width_pt = std::round(width_pt * 10) / 10, height_pt = std::round(height_pt * 10) / 10;
  char buf[400];
  std::snprintf(buf, sizeof buf,
                "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"%.6gin\" height=\"%.6gin\" viewBox=\"0 0 %s %s\" "
                "font-family=\"DejaVu Sans, Arial, sans-serif\" font-size=\"%g\">\n",
                width_pt / 72, height_pt / 72, px(width_pt).c_str(), px(height_pt).c_str(), kLabelFont);
  return std::string(buf) + "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
}

}  // namespace seahop::svg

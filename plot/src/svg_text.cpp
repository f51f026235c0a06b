// Text in the SVG: escaping, pixel numbers and the width a label takes.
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

// Pixel coordinates: one decimal is below what a screen or printer resolves and keeps big figures small.
std::string px(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", v);
  return buf;
}

// The legend box and the title are sized from this (wide glyphs are rare in labels; 0.6 em errs on the
// generous side).
double text_width(const std::string& s, double font) {
  double n = 0;
  for (unsigned char c : s)
    if ((c & 0xC0) != 0x80) n += 1;  // count UTF-8 code points
  return 0.6 * font * n;
}

}  // namespace seahop::svg

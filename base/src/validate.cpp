#include "seahop/base/validate.h"

#include <cmath>
#include <cstdio>

#include "seahop/base/input_file.h"
#include "seahop/base/errors.h"

namespace seahop {

bool Range::contains(double v) const {
  if (!std::isfinite(v)) return false;
  const bool above = lo_open ? v > lo : v >= lo;
  const bool below = hi_open ? v < hi : v <= hi;
  return above && below;
}

std::string Range::text() const {
  std::string s = std::string(lo_open ? "(" : "[") + format_value(lo) + ", " + format_value(hi) + (hi_open ? ")" : "]");
  return *unit ? s + " " + unit : s;
}

std::string printable(const std::string& text, std::size_t max) {
  std::string out;
  std::size_t used = 0;
  for (; used < text.size() && out.size() < max; ++used) {
    const unsigned char c = static_cast<unsigned char>(text[used]);
    if (c >= 0x20 && c < 0x7f) {
      out += char(c);
    } else {
      char b[8];
      std::snprintf(b, sizeof b, "\\x%02x", c);
      out += b;
    }
  }
  if (used < text.size()) out += "... (" + std::to_string(text.size()) + " bytes)";
  return out;
}

std::string format_value(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

double check_range(double v, const std::string& name, const Range& r) {
  if (!r.contains(v)) throw InputError(name + " = " + format_value(v) + ": expected a value in " + r.text());
  return v;
}

double parse_in_range(const std::string& text, const std::string& name, const Range& r) {
  return check_range(parse_number(text, name), name, r);
}

long parse_count(const std::string& text, const std::string& name, long lo, long hi) {
  const std::string expected = ": expected a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  bool digits = !text.empty() && text.size() <= 12;
  for (char c : text) digits = digits && c >= '0' && c <= '9';
  if (!digits) throw InputError(name + " '" + printable(text) + "'" + expected);
  const long v = std::stol(text);
  if (v < lo || v > hi) throw InputError(name + " = " + text + expected);
  return v;
}

}  // namespace seahop

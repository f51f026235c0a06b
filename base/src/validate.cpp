#include "seahop/base/validate.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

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
  for (int digits = 6; digits <= 17; ++digits) {
    std::snprintf(b, sizeof b, "%.*g", digits, v);
    if (!std::isfinite(v) || std::strtod(b, nullptr) == v) break;  // 17 digits always read back
  }
  return b;
}

double check_range(double v, const std::string& name, const Range& r) {
  if (!r.contains(v)) throw InputError(name + " = " + format_value(v) + ": expected a value in " + r.text());
  return v;
}

std::string touchdown_angle_problem(double deg) {
  const Range& r = ranges::touchdown_angle;
  if (r.contains(deg)) return "";
  std::string hint;
  const double as_deg = deg * 180 / 3.14159265358979323846;
  if (std::isfinite(deg) && r.contains(as_deg))
    hint = " (" + format_value(deg) + " looks like radians: " + format_value(std::round(as_deg * 10) / 10) + " deg)";
  return "expected degrees in [" + format_value(r.lo) + ", " + format_value(r.hi) + "]" + hint;
}

double check_touchdown_deg(double deg, const std::string& name) {
  const std::string problem = touchdown_angle_problem(deg);
  if (!problem.empty()) throw InputError(name + " = " + format_value(deg) + ": " + problem);
  return deg;
}

double parse_in_range(const std::string& text, const std::string& name, const Range& r) {
  return check_range(parse_number(text, name), name, r);
}

std::uint64_t parse_whole(const std::string& text, const std::string& name, std::uint64_t lo, std::uint64_t hi) {
  const std::string expected = ": expected a whole number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
  bool digits = !text.empty();
  for (char c : text) digits = digits && c >= '0' && c <= '9';
  if (!digits) throw InputError(name + " '" + printable(text) + "'" + expected);
  std::uint64_t v = 0;
  bool overflow = false;
  for (char c : text) {
    const std::uint64_t d = std::uint64_t(c - '0');
    overflow = overflow || v > (UINT64_MAX - d) / 10;
    if (!overflow) v = v * 10 + d;
  }
  if (overflow || v < lo || v > hi) throw InputError(name + " = " + printable(text) + expected);
  return v;
}

long parse_count(const std::string& text, const std::string& name, long lo, long hi) {
  return static_cast<long>(parse_whole(text, name, std::uint64_t(std::max(lo, 0L)), std::uint64_t(std::max(hi, 0L))));
}

std::pair<long, long> parse_grid_size(const std::string& text, const std::string& name, const std::string& first,
                                      const std::string& second, long hi) {
  const auto x = text.find('x');
  if (x == std::string::npos) throw InputError(name + " '" + printable(text) + "': expected " + first + "x" + second + ", e.g. 41x41");
  return {parse_count(text.substr(0, x), name + " " + first, 1, hi), parse_count(text.substr(x + 1), name + " " + second, 1, hi)};
}

}  // namespace seahop

#pragma once
// The one validation layer for numbers that enter seahop (command-line options, config keys, manifest
// fields, log and terrain cells): finite, inside a physically meaningful range, else an InputError that
// names the input, shows the value (escaped and shortened) and states the range. Ranges are deliberately
// wide (a toy robot to a large walking machine) but bounded, so that no finite extreme such as 1e308 ever
// reaches an integrator, and work sizes are bounded before any work starts.
#include <cstddef>
#include <string>

namespace seahop {

// A closed interval [lo, hi] with its unit for messages and help texts. `lo_open`/`hi_open` make an end
// exclusive (a mass must be > 0, not >= 0).
struct Range {
  double lo, hi;
  const char* unit = "";
  bool lo_open = false, hi_open = false;
  bool contains(double v) const;
  std::string text() const;  // "(0, 1e+04] kg"
};

// Text fit for one line of a message: control bytes and non-ASCII bytes as \xNN escapes, at most `max`
// characters (longer ones end in "... (N bytes)").
std::string printable(const std::string& text, std::size_t max = 60);
// %.6g, for values in messages.
std::string format_value(double v);

// Throws InputError("<name> = <v>: expected a value in <range>") unless v is finite and inside `r`.
double check_range(double v, const std::string& name, const Range& r);
// parse_number (config.h) followed by check_range.
double parse_in_range(const std::string& text, const std::string& name, const Range& r);
// A whole number written in digits only (no exponent, sign, fraction or blanks) in [lo, hi].
long parse_count(const std::string& text, const std::string& name, long lo, long hi);

// Ranges shared by several commands (the per-parameter ones live with their parameter tables).
namespace ranges {
inline const Range apex_speed{-20.0, 20.0, "m/s"};     // apex COM speed xdot
inline const Range apex_height{0.0, 20.0, "m", true};  // apex COM height y above the foothold
inline const Range time_span{0.0, 100.0, "s"};         // a time inside one stance or hop
inline const Range terrain_height{-100.0, 100.0, "m"}; // a foothold height
}  // namespace ranges

// Work-size caps, checked before any work starts.
namespace limits {
constexpr long kMaxGridNodes = 100000;        // reach / precompression sampled grids (N_T0 x N_A), ~1 GB
constexpr long kMaxSamples = 2000000;         // samples one simulation records (duration x rate)
constexpr long kMaxBodePoints = 100000;       // frequencies of a Bode sweep
constexpr long kMaxDrops = 2000;              // synthetic drop logs per run
constexpr long kMaxLogSamples = 10000000;     // rows of one drop log
constexpr std::size_t kMaxInputBytes = 256u << 20;  // one input file
}  // namespace limits

}  // namespace seahop

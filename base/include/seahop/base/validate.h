#pragma once
// The one validation layer for numbers that enter seahop (command-line options, config keys, manifest
// fields, log and terrain cells): finite, inside a physically meaningful range, else an InputError that
// names the input, shows the value (escaped and shortened) and states the range. Ranges are deliberately
// wide (a toy robot to a large walking machine) but bounded, so that no finite extreme such as 1e308 ever
// reaches an integrator, and work sizes are bounded before any work starts.
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>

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
// A value for a message or a help text: %.6g where that reads back as the same double (every range and
// most values), else the fewest significant digits up to 17 that do, so that -1000001 is not shown as the
// -1e+06 it falls outside of, and 1e308 is "1e+308", never 309 digits.
std::string format_value(double v);

// Throws InputError("<name> = <v>: expected a value in <range>") unless v is finite and inside `r`.
double check_range(double v, const std::string& name, const Range& r);
// parse_number (config.h) followed by check_range.
double parse_in_range(const std::string& text, const std::string& name, const Range& r);
// The one parser of whole numbers (every count, size and seed of options, config keys and spec files):
// decimal digits only, not empty (no sign, blank, exponent, fraction, or 0x/0 prefix read as hex or octal:
// leading zeros are decimal), and in [lo, hi]. Throws InputError "<name> '<text>': expected a whole number
// in [lo, hi]" (or "<name> = <text>: ..." for digits outside the range), so a seed of -1 or 1e20 is an
// error, not 2^64-1.
std::uint64_t parse_whole(const std::string& text, const std::string& name, std::uint64_t lo, std::uint64_t hi);
// parse_whole for counts that fit a long (0 <= lo <= hi).
long parse_count(const std::string& text, const std::string& name, long lo, long hi);
// A grid size "NxM" (e.g. 41x41): both sides parse_count'ed in [1, hi], named "<name> <first>" and
// "<name> <second>" in messages ("--grid N_T0 '1e3': expected a whole number in [1, 100000]").
std::pair<long, long> parse_grid_size(const std::string& text, const std::string& name, const std::string& first,
                                      const std::string& second, long hi);

// Ranges shared by several commands (the per-parameter ones live with their parameter tables).
namespace ranges {
inline const Range apex_speed{-20.0, 20.0, "m/s"};     // apex COM speed xdot
inline const Range apex_height{0.0, 20.0, "m", true};  // apex COM height y above the foothold
inline const Range time_span{0.0, 100.0, "s"};         // a time inside one stance or hop
inline const Range terrain_height{-100.0, 100.0, "m"}; // a foothold height
// A touchdown angle [deg, counter-clockwise from +x]: a leg within 45 deg of vertical. Outside it the foot
// lands (or misses the ground) as no running gait does, so a value there is a slip (radians, the angle
// from vertical), not a design.
inline const Range touchdown_angle{45.0, 135.0, "deg"};
}  // namespace ranges

// "" for a touchdown angle in ranges::touchdown_angle, else "expected degrees in [45, 135]", with the
// conversion of a value that reads as radians ("(1.75 looks like radians: 100.3 deg)").
std::string touchdown_angle_problem(double deg);
// Throws InputError("<name> = <deg>: " + touchdown_angle_problem(deg)) for a problem; returns `deg`.
double check_touchdown_deg(double deg, const std::string& name);

// Work-size caps, checked before any work starts.
namespace limits {
constexpr long kMaxGridNodes = 100000;        // reach / precompression sampled grids (N_T0 x N_A), ~1 GB
constexpr long kMaxSamples = 2000000;         // samples one simulation records (duration x rate)
constexpr long kMaxBodePoints = 100000;       // frequencies of a Bode sweep
constexpr long kMaxDrops = 2000;              // synthetic drop logs per run
constexpr long kMaxLogSamples = 10000000;     // rows of one drop log
constexpr std::size_t kMaxInputBytes = 256u << 20;  // one input file (a drop log of 1e7 rows is ~250 MiB)
constexpr std::size_t kMaxYamlBytes = 16u << 20;    // one YAML file (configs, truths, manifests, sweep specs)
}  // namespace limits

}  // namespace seahop

#pragma once
// CLI11 checks built on the one validation layer (seahop/base/validate.h): the range shows in --help and
// a value outside it is a parse error (exit 2) naming the option, the value and the range.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdint>
#include <filesystem>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>

#include "common.h"
#include "seahop/base/errors.h"
#include "seahop/base/input_file.h"
#include "seahop/base/validate.h"

namespace seahop::cli {

// A finite number in `r` (parse_number's reading: a subnormal or an overflowing value says so).
inline CLI::Validator in_range(const Range& r) {
  return CLI::Validator(
      [r](std::string& text) -> std::string {
        double v = 0;
        std::string why;
        if (!read_number(text, &v, &why) || !r.contains(v))
          return "'" + printable(text) + "': expected a finite number in " + r.text() + why;
        return "";
      },
      r.text());
}

// A touchdown angle in degrees (validate.h: ranges::touchdown_angle, with the conversion of radians).
inline CLI::Validator touchdown_angle_deg() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double v = 0;
        std::string why;
        if (!read_number(text, &v, &why)) return "'" + printable(text) + "': expected a finite number" + why;
        const std::string problem = touchdown_angle_problem(v);
        return problem.empty() ? "" : "'" + printable(text) + "': " + problem;
      },
      ranges::touchdown_angle.text());
}

// A finite number, for options whose range the command checks itself (it depends on other options, or is
// a set such as 2 or 5): '' and "1e-320" are errors here rather than CLI11's 0 and a subnormal.
inline CLI::Validator finite_number() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double v = 0;
        std::string why;
        if (!read_number(text, &v, &why)) return "'" + printable(text) + "': expected a finite number" + why;
        return "";
      },
      "");
}

// One rule for every --threads (and the Python module's threads=): 0 is every core of this machine.
inline int threads_or_every_core(int threads) {
  return threads > 0 ? threads : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

// A whole number in [lo, hi] read by parse_whole (validate.h): every count and seed of the command line.
// The text is handed on in canonical decimal, since CLI11 itself would read "010" as octal 8; so add it with
// ->transform(count_in(...)): ->check() gives a validator a copy, and CLI11 would convert the text as given.
inline CLI::Validator count_in(std::uint64_t lo, std::uint64_t hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        try {
          text = std::to_string(parse_whole(text, "value", lo, hi));
        } catch (const InputError&) {
          return "'" + printable(text) + "': expected a whole number in [" + std::to_string(lo) + ", " +
                 std::to_string(hi) + "]";
        }
        return "";
      },
      "[" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

// A seed of the random draws: any whole number a 64-bit seed holds.
inline CLI::Validator seed_value() { return count_in(0, UINT64_MAX); }

// An output file path given by the user (e.g. --trajectory): not a folder, and its folder exists. Checked
// before any work, so a typo costs no computation and is exit 2.
inline void check_output_file(const std::string& path, const std::string& option) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const std::string shown = option + " " + printable(path, 200);
  if (path.empty() || path.back() == '/' || fs::is_directory(path, ec))
    throw InputError(shown + ": is a folder (expected a file path)");
  const fs::path dir = fs::path(path).parent_path();
  if (!dir.empty() && !fs::is_directory(dir, ec))
    throw InputError(shown + ": folder '" + printable(dir.string(), 200) + "' does not exist or is not a folder");
}

// A sampled reach grid of `nodes` nodes: at most limits::kMaxGridNodes, with the memory it would take in
// the message (each node keeps its apex result per family and feeds the alpha-shape triangulation).
inline void check_grid_size(long nodes, const std::string& what) {
  // Peak RSS per node with all three families: (115 MB - 37 MB) between 50x50 and 100x100 grids, one thread.
  constexpr double kBytesPerNode = 10.4e3;
  if (nodes > limits::kMaxGridNodes)
    throw InputError(what + ": " + std::to_string(nodes) + " nodes (about " +
                     std::to_string(long(nodes * kBytesPerNode / 1e6)) + " MB and as many simulations) exceeds the cap of " +
                     std::to_string(limits::kMaxGridNodes) + " nodes");
}

// A start time [s] of the actuator motion after touchdown: inside the longest stance `t_max`, and before
// `stance_end`, the end of the passive stance (the stance is passive up to the start, so a later start never
// happens; NaN: not known, not checked). A value that fits a thousandth of it reads as milliseconds and
// the message says so.
inline double check_motion_start(double t0, const std::string& name, double stance_end, double t_max) {
  const bool past_stance = std::isfinite(stance_end) && t0 >= stance_end;
  if (t0 <= t_max && !past_stance) return t0;
  const double ms = t0 / 1000;  // a whole number of milliseconds, typically
  const bool ms_fits = t0 >= 1 && ms <= t_max && !(std::isfinite(stance_end) && ms >= stance_end);
  char end[32];
  std::snprintf(end, sizeof end, "%.3g", stance_end);  // a bound to read, not to copy to the last digit
  const std::string hint = ms_fits ? " (" + format_value(t0) + " looks like milliseconds: " + format_value(ms) + " s)" : "";
  if (t0 > t_max)
    throw InputError(name + " = " + format_value(t0) + ": after the longest stance t_max = " + format_value(t_max) +
                     " s: expected seconds in [0, " + format_value(t_max) + "]" + hint);
  throw InputError(name + " = " + format_value(t0) + ": the stance ends first (the passive stance lasts " + end +
                   " s), so the motion never starts: expected seconds in [0, " + end + ")" + hint);
}

// A length [m] at most `bound` (`what` says what the bound is: "the leg length L0"); beyond it, a value that
// fits as centimetres is named so (a whole number of them, typically).
inline double check_length_within(double v, const std::string& name, double bound, const std::string& what) {
  if (v <= bound) return v;
  const bool cm = v >= 1 && v / 100 <= bound;
  throw InputError(name + " = " + format_value(v) + ": beyond " + what + " = " + format_value(bound) +
                   " m: expected metres, at most " + format_value(bound) +
                   (cm ? " (" + format_value(v) + " looks like centimetres: " + format_value(v / 100) + " m)" : ""));
}

// parse_list (common.h) with every number checked against `r`: "--dh-range = 1e+308: expected ...".
inline std::vector<double> parse_list_in(const std::string& text, const std::string& option, std::size_t expected,
                                         const Range& r) {
  std::vector<double> v = parse_list(text, option, expected);
  for (double x : v) check_range(x, option, r);
  return v;
}

// An apex state XDOT_MPS,Y_M: speed and height in their ranges (validate.h).
inline std::vector<double> parse_apex(const std::string& text, const std::string& option) {
  std::vector<double> v = parse_list(text, option, 2);
  check_range(v[0], option + " speed", ranges::apex_speed);
  check_range(v[1], option + " height", ranges::apex_height);
  return v;
}

}  // namespace seahop::cli

#pragma once
// Checks of bad input through the real binary: the exit code, the one-line message naming the input, and
// nothing non-finite in what was written. Include after <gtest/gtest.h> and cli_run.h.
#include <algorithm>
#include <initializer_list>
#include <regex>
#include <string>

// run_seahop under a wall-clock limit, so that a command that blocks (on a FIFO, say) fails its test with
// exit code 124 instead of hanging the suite. A guard against hangs, not a timing assertion.
inline CliResult run_bounded(const std::string& args, int seconds = 60) {
  return run_seahop_with_prefix("timeout " + std::to_string(seconds) + " ", args);
}

// Exit 2 and one line on stderr that holds every one of `names` (the option, key or file, the value, the range).
inline void expect_rejected(const std::string& args, std::initializer_list<std::string> names) {
  const CliResult r = run_bounded(args);
  EXPECT_EQ(r.code, 2) << args << "\nstderr: " << r.err;
  for (const auto& n : names) EXPECT_NE(r.err.find(n), std::string::npos) << args << ": '" << n << "' not in: " << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
}

// No NaN, inf or null anywhere in a text output (CSV or JSON).
inline void expect_all_finite(const std::string& text, const std::string& what) {
  static const std::regex bad(R"((^|[^A-Za-z_])(-?nan|-?inf|null)([^A-Za-z_]|$))", std::regex::icase);
  EXPECT_FALSE(std::regex_search(text, bad)) << what << " holds NaN/inf/null:\n" << text.substr(0, 2000);
}

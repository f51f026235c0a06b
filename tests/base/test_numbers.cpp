// Numbers entering seahop: one parser of whole numbers (counts and seeds), finite doubles with the reason a
// text is none (a subnormal, an overflow), and one format of values in messages.
#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "seahop/base/errors.h"
#include "seahop/base/input_file.h"
#include "seahop/base/validate.h"
#include "../support/input_error_message.h"

using namespace seahop;
using test_support::message_of;

TEST(WholeNumbers, DecimalDigitsOnly) {
  EXPECT_EQ(parse_whole("41", "--grid", 1, 100), 41u);
  EXPECT_EQ(parse_whole("010", "--points", 1, 100), 10u);  // decimal, not CLI11's octal 8
  EXPECT_EQ(parse_whole("0", "--seed", 0, UINT64_MAX), 0u);
  for (const char* bad : {"1e3", "-1", "+4", " 4", "4 ", "4.0", "", "0x10", "0b1", "0o7", "1,000", "\xd9\xa3"}) {
    const std::string m = message_of([&] { parse_whole(bad, "--dh-count", 0, 2001); });
    EXPECT_EQ(m, "--dh-count '" + printable(bad) + "': expected a whole number in [0, 2001]") << bad;
  }
}

// A seed takes every value of 64 bits and nothing beyond: -1 is not 2^64 - 1, 1e20 is not clamped to it.
TEST(WholeNumbers, SeedsUseTheFull64BitsAndNoMore) {
  EXPECT_EQ(parse_whole("18446744073709551615", "--seed", 0, UINT64_MAX), UINT64_MAX);
  const std::string range = ": expected a whole number in [0, 18446744073709551615]";
  EXPECT_EQ(message_of([] { parse_whole("18446744073709551616", "--seed", 0, UINT64_MAX); }),
            "--seed = 18446744073709551616" + range);
  EXPECT_EQ(message_of([] { parse_whole("99999999999999999999", "--seed", 0, UINT64_MAX); }),
            "--seed = 99999999999999999999" + range);
  EXPECT_EQ(message_of([] { parse_whole("-1", "--seed", 0, UINT64_MAX); }), "--seed '-1'" + range);
  EXPECT_EQ(message_of([] { parse_whole("", "--seed", 0, UINT64_MAX); }), "--seed ''" + range);
}

TEST(WholeNumbers, RangeEndsAreInclusiveAndInTheMessage) {
  EXPECT_EQ(parse_count("1", "--drops", 1, 2000), 1);
  EXPECT_EQ(parse_count("2000", "--drops", 1, 2000), 2000);
  EXPECT_EQ(message_of([] { parse_count("2001", "--drops", 1, 2000); }), "--drops = 2001: expected a whole number in [1, 2000]");
  EXPECT_EQ(message_of([] { parse_count("0", "--drops", 1, 2000); }), "--drops = 0: expected a whole number in [1, 2000]");
}

TEST(WholeNumbers, GridSizes) {
  EXPECT_EQ(parse_grid_size("41x9", "--grid", "N_T0", "N_A", 100000), (std::pair<long, long>{41, 9}));
  EXPECT_EQ(message_of([] { parse_grid_size("1e3x1e3", "--compare-grid", "N_T0", "N_A", 1000000); }),
            "--compare-grid N_T0 '1e3': expected a whole number in [1, 1000000]");
  EXPECT_EQ(message_of([] { parse_grid_size("4x0x10", "--grid", "N", "M", 2000); }),
            "--grid M '0x10': expected a whole number in [1, 2000]");
  EXPECT_EQ(message_of([] { parse_grid_size("41", "--grid", "N", "M", 2000); }), "--grid '41': expected NxM, e.g. 41x41");
}

// strtod reads "1e-320" as a subnormal (and sets ERANGE): no measured value; the message says what it is
// rather than "not a finite number".
TEST(FiniteNumbers, SubnormalsAndOverflowsAreNamed) {
  for (const char* tiny : {"1e-320", "-4.9e-324", "2e-308", "1e-400"}) {
    const std::string m = message_of([&] { parse_number(tiny, "--quantization"); });
    EXPECT_EQ(m.rfind(std::string("--quantization: expected a finite number, got '") + tiny + "' (a subnormal number", 0), 0u)
        << m;
  }
  EXPECT_EQ(parse_number("2.2250738585072014e-308", "x"), DBL_MIN);  // the smallest normal double reads
  EXPECT_EQ(parse_number("0", "x"), 0.0);
  EXPECT_EQ(parse_number("-0", "x"), 0.0);
  EXPECT_NE(message_of([] { parse_number("1e400", "k"); }).find("beyond the largest double"), std::string::npos);
  EXPECT_EQ(message_of([] { parse_number("nan", "k"); }), "k: expected a finite number, got 'nan'");
  EXPECT_EQ(message_of([] { parse_number("", "k"); }), "k: expected a finite number, got ''");
  EXPECT_EQ(message_of([] { parse_number("1.0x", "k"); }), "k: expected a finite number, got '1.0x'");
}

// Values in messages read back as the same double, so a value just outside a range never prints as its end.
TEST(MessageValues, ReadBackExactlyAndStayShort) {
  EXPECT_EQ(format_value(-1000001), "-1000001");
  EXPECT_EQ(format_value(-1e6), "-1e+06");
  EXPECT_EQ(format_value(1e308), "1e+308");
  EXPECT_EQ(format_value(0.1), "0.1");
  EXPECT_EQ(format_value(10000), "10000");
  EXPECT_EQ(format_value(2.0), "2");
  EXPECT_EQ(format_value(0.0), "0");
  for (double v : {1.0 / 3, -1000001.0, 1e308, DBL_MAX, DBL_MIN, 5e-324, 0.1 + 0.2, 123456.7, 1e-7, M_PI}) {
    const std::string s = format_value(v);
    EXPECT_EQ(std::strtod(s.c_str(), nullptr), v) << s;
    EXPECT_LE(s.size(), 24u) << s;
  }
  // A range shows both ends so: [-1e+06, 1e+06] and a value beyond it differ on the page.
  const Range r{-1e6, 1e6, ""};
  EXPECT_EQ(message_of([&] { check_range(-1000001, "x", r); }), "x = -1000001: expected a value in [-1e+06, 1e+06]");
}

// A touchdown angle in radians by mistake is named so, with its conversion; degrees outside the leg's
// 45 deg either side of vertical are refused without one.
TEST(Numbers, TouchdownAngleInRadiansIsNamedWithItsConversion) {
  EXPECT_EQ(check_touchdown_deg(100, "--alpha-td"), 100);
  EXPECT_EQ(check_touchdown_deg(45, "--alpha-td"), 45);  // both ends belong to the range
  EXPECT_EQ(check_touchdown_deg(135, "--alpha-td"), 135);
  EXPECT_EQ(message_of([] { check_touchdown_deg(1.75, "--alpha-td"); }),
            "--alpha-td = 1.75: expected degrees in [45, 135] (1.75 looks like radians: 100.3 deg)");  // 1.75 * 180 / pi
  EXPECT_EQ(message_of([] { check_touchdown_deg(30, "--alpha-td"); }), "--alpha-td = 30: expected degrees in [45, 135]");
  EXPECT_EQ(message_of([] { check_touchdown_deg(0.5, "a"); }), "a = 0.5: expected degrees in [45, 135]");  // 28.6 deg: no hint
  EXPECT_NE(message_of([] { check_touchdown_deg(NAN, "a"); }), "");
}

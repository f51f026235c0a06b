#pragma once
// Angles in test code: one definition for every test file (the files of a test executable may be compiled
// together as one unity translation unit).
#include <cmath>

namespace seahop_test {

const double kPi = std::acos(-1.0);
inline double deg(double d) { return d * kPi / 180; }

}  // namespace seahop_test

#pragma once
// The sanitizer pass (a SEAHOP_SANITIZE build, scripts/sanitize.sh) runs the module tests and the command's
// tests of its own code (tests/cli/CMakeLists.txt lists them) but a few tests whose cost is the size of their
// problem, not code of their own: under AddressSanitizer a boundary solve is 10-12x slower (Ipopt and MUMPS
// allocate afresh every iteration), and CI has 25 minutes on 2 cores for both passes. Such a test says here
// why, and names the lighter tests that run its code under the sanitizers; the Release pass runs it in full.
#include <gtest/gtest.h>

#ifdef SEAHOP_SANITIZER_PASS
#define SEAHOP_SKIP_IN_SANITIZER_PASS(why) GTEST_SKIP() << "sanitizer pass: " << why
#else
#define SEAHOP_SKIP_IN_SANITIZER_PASS(why) static_cast<void>(0)
#endif

// apex_batch allocates nothing per map: the count of heap allocations of a batch does not grow with its
// length (its five output arrays are allocated once). Counted by replacing the global operator new of this
// test program, on the calling thread only (a batch on one worker runs there). Not in the sanitizer pass,
// whose runtime owns operator new.
#include <atomic>
#include <cstdlib>
#include <new>
#include <vector>

#include <gtest/gtest.h>

#include "seahop/reach/apex_batch.h"
#include "../support/sanitizer_pass.h"

#ifndef SEAHOP_SANITIZER_PASS
namespace {
thread_local bool g_counting = false;
thread_local long g_allocations = 0;
}  // namespace

// Out of line, so that the compiler does not see free() meet a pointer from operator new (a false
// -Wmismatched-new-delete: here both ends are malloc and free).
__attribute__((noinline)) void* operator new(std::size_t n) {
  if (g_counting) ++g_allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
__attribute__((noinline)) void* operator new[](std::size_t n) { return ::operator new(n); }
__attribute__((noinline)) void operator delete(void* p) noexcept { std::free(p); }
__attribute__((noinline)) void operator delete[](void* p) noexcept { std::free(p); }
__attribute__((noinline)) void operator delete(void* p, std::size_t) noexcept { std::free(p); }
__attribute__((noinline)) void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
#endif

namespace seahop {
namespace {

#ifndef SEAHOP_SANITIZER_PASS
long allocations_of_batch(const Params& p, MotionClass motion, int n) {
  std::vector<double> t0(n), amp(n);
  for (int i = 0; i < n; ++i) {  // stances of every kind: early and late starts, both signs, a passive one
    t0[i] = 0.01 * (i % 13);
    amp[i] = 0.1 * ((i % 9) - 4) / 4.0;
  }
  StepOptions opt;
  g_allocations = 0;
  g_counting = true;
  const ApexBatchResult r = apex_batch(p, 1.0, 0.7, 100.0 * M_PI / 180, motion, t0.data(), amp.data(), n, opt, 1);
  g_counting = false;
  EXPECT_EQ(r.status.size(), static_cast<size_t>(n));
  return g_allocations;
}
#endif

TEST(ApexBatch, AllocatesNothingPerMap) {
#ifdef SEAHOP_SANITIZER_PASS
  GTEST_SKIP() << "sanitizer pass: its runtime replaces operator new";
#else
  const Params p = preset("initial");
  for (MotionClass m : {MotionClass::unit, MotionClass::ramp, MotionClass::accel}) {
    const long few = allocations_of_batch(p, m, 16), many = allocations_of_batch(p, m, 400);
    EXPECT_GT(few, 0) << to_string(m) << ": the counter sees the batch's own arrays";
    EXPECT_EQ(many, few) << to_string(m) << ": allocations grow with the number of maps";
  }
#endif
}

}  // namespace
}  // namespace seahop

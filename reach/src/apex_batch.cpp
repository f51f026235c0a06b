// Apex steps over arrays (apex_batch.h).
#include "seahop/reach/apex_batch.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <string>

#include "seahop/base/errors.h"
#include "seahop/parallel/batch.h"

namespace seahop {

namespace {

// "--OPTION[i]: 'v': expected a finite number in RANGE", the command-line check's words for one element.
void check_element(double v, const char* option, std::size_t i, const Range& r) {
  if (!r.contains(v))
    throw InputError(std::string(option) + "[" + std::to_string(i) + "]: '" + format_value(v) +
                     "': expected a finite number in " + r.text());
}

}  // namespace

void check_apex_batch_inputs(const Params& p, const double* t0, const double* amp, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    const std::string at = "[" + std::to_string(i) + "]";
    if (!std::isfinite(t0[i]) || t0[i] < 0) throw InputError("--t0" + at + ": expected a time >= 0 [s]");
    check_element(t0[i], "--t0", i, ranges::time_span);
    if (!std::isfinite(amp[i])) throw InputError("--amp" + at + ": expected a finite amplitude [m]");
    check_element(amp[i], "--amp", i, kApexAmplitudeRange);
    if (amp[i] < p.La_min || amp[i] > p.La_max)
      throw InputError("--amp" + at + " " + std::to_string(amp[i]) + ": outside the actuator travel [La_min, La_max] = [" +
                       std::to_string(p.La_min) + ", " + std::to_string(p.La_max) + "] m");
  }
}

ApexBatchResult apex_batch(const Params& p, double xdot, double y, double alpha_td, MotionClass motion,
                           const double* t0, const double* amp, std::size_t n, const StepOptions& opt, int threads,
                           const std::function<void(int, int)>& on_done) {
  check_apex_batch_inputs(p, t0, amp, n);
  constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  ApexBatchResult out;
  out.x.assign(n, kNaN);
  out.xdot.assign(n, kNaN);
  out.y.assign(n, kNaN);
  out.min_spring_length.assign(n, kNaN);
  out.status.assign(n, StepStatus::ok);
  // Dynamic scheduling (a shared counter): steps with no touchdown are much cheaper than full stances. A task
  // is a chunk of consecutive elements, not one: a map takes microseconds, and threads writing neighbouring
  // elements would share cache lines.
  constexpr std::size_t kChunk = 16;
  const int chunks = static_cast<int>((n + kChunk - 1) / kChunk);
  std::atomic<int> finished{0};
  parallel::run_on_threads(
      chunks, threads,
      [&](int c) {
        const std::size_t end = std::min(n, (c + 1) * kChunk);
        for (std::size_t i = c * kChunk; i < end; ++i) {
          const StepResult r =
              apex_step(p, xdot, y, alpha_td, ActuatorProfile::step(motion, t0[i], amp[i], p.v_max, p.a_max), opt);
          // What to_json(StepResult) prints: the next apex only when ok, the spring length only with a stance
          // and when finite (null there; NaN here).
          out.status[i] = r.status;
          if (r.status == StepStatus::ok) {
            out.x[i] = r.x;
            out.xdot[i] = r.xdot;
            out.y[i] = r.y;
          }
          if (r.status != StepStatus::no_touchdown && std::isfinite(r.min_spring_length))
            out.min_spring_length[i] = r.min_spring_length;
        }
        finished += static_cast<int>(end - c * kChunk);
      },
      on_done ? parallel::OnDone([&](int, int) { on_done(finished.load(), static_cast<int>(n)); }) : parallel::OnDone());
  return out;
}

}  // namespace seahop

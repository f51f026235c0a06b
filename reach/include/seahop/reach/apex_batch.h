#pragma once
// Apex steps over arrays: the step of `seahop apex` for n pairs (motion start t0[i], amplitude amp[i]) from
// one apex start and touchdown angle, on parallel::run_on_threads (each element written by its own task, so
// the result does not depend on the number of threads). The values are those `seahop apex --json` prints,
// NaN where it prints null; no JSON document and no allocation per map beyond the step's own.
#include <cstddef>
#include <functional>
#include <vector>

#include "seahop/base/validate.h"
#include "seahop/models/simulator.h"

namespace seahop {

// The amplitudes `seahop apex --amp` accepts before the actuator travel is checked.
inline const Range kApexAmplitudeRange{-10.0, 10.0, "m"};

struct ApexBatchResult {
  std::vector<double> x, xdot, y;       // the next apex; NaN unless status[i] == ok
  std::vector<double> min_spring_length;  // NaN without a stance or when not finite
  std::vector<StepStatus> status;        // to_string(status[i]) is `seahop apex`'s "status"
};

// Checks element i of t0 and amp as `seahop apex` checks --t0 and --amp (a time in ranges::time_span, an
// amplitude in kApexAmplitudeRange and in the actuator travel [La_min, La_max]). Throws InputError naming
// the element ("--t0[3]: ...").
void check_apex_batch_inputs(const Params& p, const double* t0, const double* amp, std::size_t n);

// The steps from apex (xdot, y) at touchdown angle alpha_td [rad] with motion ActuatorProfile::step(motion,
// t0[i], amp[i], p.v_max, p.a_max), on `threads` threads (1: this one). Checks the inputs first.
// on_done(done, n) is called on the calling thread, done rising to n.
ApexBatchResult apex_batch(const Params& p, double xdot, double y, double alpha_td, MotionClass motion,
                           const double* t0, const double* amp, std::size_t n, const StepOptions& opt, int threads,
                           const std::function<void(int done, int n)>& on_done = {});

}  // namespace seahop

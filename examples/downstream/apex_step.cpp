// One apex-to-apex step of the actuated lossy SLIP, from a project that found seahop with
// find_package(seahop): the initial parameter set, apex 1 m/s at 0.7 m, the neutral touchdown angle and an
// accelerated actuator step of 0.08 m starting 0.05 s after touchdown (as `seahop apex --preset initial
// --motion accel --t0 0.05 --amp 0.08`). Prints the result as JSON.
#include <iostream>

#include <nlohmann/json.hpp>

#include "seahop/base/io.h"
#include "seahop/models/simulator.h"

int main() {
  const seahop::Params p = seahop::preset("initial");
  const double xdot = 1.0, y = 0.7;
  const seahop::NeutralResult neutral = seahop::neutral_touchdown_angle(p, xdot, y);
  if (!neutral.ok) {
    std::cerr << "no neutral touchdown angle: " << neutral.message << "\n";
    return 1;
  }
  const auto motion = seahop::ActuatorProfile::step(seahop::MotionClass::accel, 0.05, 0.08, p.v_max, p.a_max);
  const seahop::StepResult r = seahop::apex_step(p, xdot, y, neutral.alpha_td, motion);
  std::cout << seahop::dump_json(seahop::to_json(r));
  return r.status == seahop::StepStatus::ok ? 0 : 1;
}

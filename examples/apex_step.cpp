// One apex-to-apex step of the actuated lossy SLIP with the library API (paper Sec. II-A, Fig. 1):
// the neutral touchdown angle, then an accelerated actuator step, the next apex and the energy budget.
// Usage: example_apex_step [OUT_DIR]   writes OUT_DIR/apex_step.json and OUT_DIR/stance.svg
#include <cmath>
#include <iostream>

#include <nlohmann/json.hpp>

#include "seahop/base/io.h"
#include "seahop/models/simulator.h"
#include "seahop/plot/svg.h"

int main(int argc, char** argv) {
  const std::string out = argc > 1 ? argv[1] : ".";
  const seahop::Params p = seahop::preset("initial");
  const seahop::NeutralResult neutral = seahop::neutral_touchdown_angle(p, 1.0, 0.7);
  if (!neutral.ok) {
    std::cerr << neutral.message << "\n";
    return 1;
  }
  seahop::StepOptions opt;
  opt.record_trajectory = true;
  const auto motion = seahop::ActuatorProfile::accelerated_step(0.05, 0.08, p.v_max, p.a_max);
  const seahop::StepResult r = seahop::apex_step(p, 1.0, 0.7, neutral.alpha_td, motion, opt);
  std::cout << "status " << seahop::to_string(r.status) << ", next apex xdot = " << r.xdot << " m/s, y = " << r.y
            << " m, actuator work " << r.actuator_work << " J\n";

  std::vector<seahop::Point2> La, Lk;
  for (const auto& s : r.trajectory) {
    La.emplace_back(s.t, s.La);
    Lk.emplace_back(s.t, s.Lk);
  }
  seahop::SvgPlot plot("Stance: actuator and spring length", "time since touchdown [s]", "length [m]");
  plot.line(La, "#c0392b", 2, "L_a").line(Lk, "#2471a3", 2, "L_k");
  seahop::ensure_directory(out);
  seahop::write_file_atomic(out + "/stance.svg", plot.render());
  seahop::write_file_atomic(out + "/apex_step.json", seahop::dump_json(seahop::to_json(r)));
  return r.status == seahop::StepStatus::ok ? 0 : 1;
}

// Enforced symmetry of the stance phase (paper Sec. II-C, Figs. 7-8): over the apex grid of Table III the
// closed-form law alpha' = a sin(alpha) + b gives the actuator motion L_a(t) (eq. 7); starts whose actuator
// speed stays within 2 m/s are feasible. One feasible start is replayed through the ALSLIP simulator.
// Usage: example_enforced_symmetry [OUT_DIR]   writes OUT_DIR/symmetry.json, symmetry_fig7.svg, symmetry_fig8.svg
#include <cmath>
#include <iostream>

#include <nlohmann/json.hpp>

#include "seahop/base/io.h"
#include "seahop/models/simulator.h"
#include "seahop/symmetry/symmetry.h"

int main(int argc, char** argv) {
  using namespace seahop;
  const std::string out = argc > 1 ? argv[1] : ".";
  const Params p = preset("symmetry");
  SymmetryGrid grid;  // 35 x 29 starts, xdot in [0.5, 1.2] m/s, y in [0.53, 0.70] m, alpha_TD = 100 deg
  grid.point.v_max = 2.0;
  const SymmetryOptions& opt = grid.point;
  const SymmetrySummary s = symmetry_grid(p, grid);
  std::cout << "feasible starts " << s.feasible_count << " of " << s.total << "; L_a in [" << s.La_min << ", "
            << s.La_max << "] m, L_k in [" << s.Lk_min << ", " << s.Lk_max << "] m over the feasible set\n";

  // Replay one start: the TD jump is the first sample (t = 0), the mirror retraction at TO one extra sample.
  const SymmetryPoint pt = enforced_symmetry(p, 1.0, 0.6, grid.alpha_td, opt);
  SymmetrySamples smp = symmetry_samples(pt, p, 400);
  smp.t.push_back(smp.t.back() + 1e-9);
  smp.La.push_back(0.0);
  smp.dLa.push_back(0.0);
  const StepResult r = apex_step(p, 1.0, 0.6, grid.alpha_td, ActuatorProfile::hermite(smp.t, smp.La, smp.dLa));
  std::cout << "replay of (1.0 m/s, 0.6 m): alpha_TO = " << r.to_state[kAlpha] * 180 / M_PI
            << " deg (mirror: " << 180 - grid.alpha_td * 180 / M_PI << "), next apex " << r.xdot << " m/s, " << r.y
            << " m\n";

  ensure_directory(out);
  write_file_atomic(out + "/symmetry_fig7.svg", symmetry_fig7_svg(s, opt));
  write_file_atomic(out + "/symmetry_fig8.svg", symmetry_fig8_svg(s, p));
  write_file_atomic(out + "/symmetry.json", dump_json(to_json(s, grid)));
  const bool mirrored = r.status == StepStatus::ok && std::fabs(r.to_state[kAlpha] - (M_PI - grid.alpha_td)) < 1e-6;
  return mirrored ? 0 : 1;
}

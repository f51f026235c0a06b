// Use case: Hopper B current-step response from standing (paper Fig. 14) for two load masses, written as
// CSV and one SVG into the folder given as argv[1] (default ".").
// Usage: example_hopper_b_step [OUT_DIR]   writes OUT_DIR/hopper_b_step.csv and OUT_DIR/hopper_b_step.svg
#include <cstdio>
#include <string>

#include "seahop/models/hopper_b/step.h"
#include "seahop/base/io.h"
#include "seahop/plot/svg.h"

int main(int argc, char** argv) {
  using namespace seahop;
  const std::string out = argc > 1 ? argv[1] : ".";
  ensure_directory(out);
  SvgPlot body("Hopper B: 5 A for 0.2 s (5 mm pitch)", "t [s]", "body y_M [mm]");
  SvgPlot vel("Actuator velocity", "t [s]", "L_a' [m/s]");
  const char* colors[] = {"#1f77b4", "#d62728"};
  std::string csv = "added_mass_kg,t_s,body_m,La_dot_m_per_s,foot_m\n";
  int c = 0;
  for (double added : {0.0, 1.5}) {
    HopperBParams p = hopper_b_preset(5.0);
    p.added_mass = added;
    const HopperBStepResult r = hopper_b_step(p, HopperBStepOptions{});
    std::vector<Point2> b, v;
    for (const auto& s : r.samples) {
      b.push_back({s.t, 1e3 * s.body});
      v.push_back({s.t, s.La_dot});
      char line[128];
      std::snprintf(line, sizeof line, "%g,%.6g,%.9g,%.9g,%.9g\n", added, s.t, s.body, s.La_dot, s.foot);
      csv += line;
    }
    const std::string label = "+" + std::to_string(added).substr(0, 3) + " kg";
    body.line(b, colors[c], 1.5, label);
    vel.line(v, colors[c], 1.5, label);
    std::printf("added %.1f kg: %s, airborne %.3f s, peak L_a' %.3f m/s\n", added, to_string(r.status),
                r.airborne_time, r.peak_La_dot);
    ++c;
  }
  write_file_atomic(out + "/hopper_b_step.csv", csv);
  write_file_atomic(out + "/hopper_b_step.svg", svg_document({body, vel}));
  return 0;
}

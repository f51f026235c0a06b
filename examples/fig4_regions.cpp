// Paper Fig. 4 with the library API: reachable next apex states of the unit, ramp and accelerated actuator
// steps for the initial parameter set, from apex (1 m/s, 0.7 m) at the neutral touchdown angle.
// Usage: example_fig4_regions [OUT_DIR]   writes OUT_DIR/fig4.svg and OUT_DIR/fig4_areas.json
#include <cmath>
#include <iostream>

#include <nlohmann/json.hpp>

#include "seahop/base/io.h"
#include "seahop/reach/families.h"
#include "seahop/reach/plots.h"

int main(int argc, char** argv) {
  using namespace seahop;
  const std::string out = argc > 1 ? argv[1] : ".";
  const Params p = preset("initial");
  const NeutralResult n = neutral_touchdown_angle(p, 1.0, 0.7);
  if (!n.ok) return 1;
  const ApexStart start{1.0, 0.7, n.alpha_td};
  FamilyGrid grid;  // 41 x 41 over t0 in [TD, passive take-off] and A in [-0.1, 0.1] m
  grid.workers = 2;

  SvgPlot plot = apex_plot("Fig. 4: reachable apex states, initial set");
  nlohmann::json areas;
  for (MotionClass m : {MotionClass::unit, MotionClass::ramp, MotionClass::accel}) {
    const FamilyRegions f = family_regions(p, start, m, grid);
    draw_family(plot, f, family_color(m), to_string(m), true, false);
    areas[to_string(m)] = {{"concave_hull_area", f.concave[0].area()}, {"convex_hull_area", f.convex[0].area()}};
    std::cout << to_string(m) << ": concave hull area " << f.concave[0].area() << " m^2/s\n";
  }
  ensure_directory(out);
  write_file_atomic(out + "/fig4.svg", plot.render(FigureOptions{}, 0.75));
  write_file_atomic(out + "/fig4_areas.json", dump_json(areas));
  return 0;
}

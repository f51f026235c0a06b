// Paper Figs. 5 and 6 with the library API: how spring precompression trades reachable area against the
// spring-travel limit (accelerated step), and the smallest precompression for a passive jump that does not
// bottom out the spring.
// Usage: example_fig5_precompression [OUT_DIR]   writes OUT_DIR/fig5.svg, OUT_DIR/fig6.svg, OUT_DIR/fig5_6.json
#include <iostream>

#include <nlohmann/json.hpp>

#include "seahop/base/io.h"
#include "seahop/reach/families.h"
#include "seahop/reach/plots.h"
#include "seahop/reach/precompression.h"

int main(int argc, char** argv) {
  using namespace seahop;
  const std::string out = argc > 1 ? argv[1] : ".";
  ensure_directory(out);
  nlohmann::json result;
  FamilyGrid grid;
  grid.n_t0 = grid.n_A = 21;
  grid.workers = 2;
  // Fig. 5: the initial set at five precompressions.
  PrecompressionOptions o;
  o.values = {0.0, 0.02, 0.04, 0.06, 0.08};
  o.motions = {MotionClass::accel};
  o.grid = grid;
  const PrecompressionResult fig5_regions = precompression_regions(preset("initial"), o);
  const SvgPlot fig5 = precompression_figure(fig5_regions, MotionClass::accel,
                                             "Fig. 5: accelerated step, initial set, precompression p = 0..8 cm");
  for (const PrecompressionValue& v : fig5_regions.values)
    if (v.status == PrecompressionStatus::ok)
      result["fig5"].push_back({{"precompression", v.precompression},
                                {"area_no_limit", v.families[0].concave[0].area()},
                                {"area_limit", v.families[0].concave[1].area()}});
  const double pc_min = fig5_regions.min_precompression_passive;
  result["min_precompression_passive"] = finite_or_null(pc_min);
  std::cout << "smallest precompression for a passive jump without bottoming out: " << pc_min << " m\n";
  write_file_atomic(out + "/fig5.svg", fig5.render(FigureOptions{}, 0.75));

  // Fig. 6: the new set (faster actuator, 3.7 cm precompression).
  const Params p = preset("new");
  const NeutralResult n = neutral_touchdown_angle(p, 1.0, 0.7);
  if (!n.ok) return 1;
  const FamilyRegions f = family_regions(p, {1.0, 0.7, n.alpha_td}, MotionClass::accel, grid);
  SvgPlot fig6 = apex_plot("Fig. 6: accelerated step, new set (p = 3.7 cm)");
  draw_family(fig6, f, family_color(MotionClass::accel), "accel");
  result["fig6"] = {{"area_no_limit", f.concave[0].area()}, {"area_limit", f.concave[1].area()}};
  write_file_atomic(out + "/fig6.svg", fig6.render(FigureOptions{}, 0.75));
  write_file_atomic(out + "/fig5_6.json", dump_json(result));
  return 0;
}

// The true reachable next-apex set of the initial parameter set under the accelerated limits (docs/model.md §2),
// traced by optimal control (ray shooting, cross-checked by the epsilon-constraint sweep), against the sampled
// accelerated family of the paper's Fig. 4.
// Usage: example_true_boundary [OUT_DIR]   writes OUT_DIR/true_boundary.json and OUT_DIR/true_boundary.svg
#include <iostream>

#include <nlohmann/json.hpp>

#include "seahop/base/io.h"
#include "seahop/reach/boundary.h"
#include "seahop/reach/boundary_compare.h"
#include "seahop/reach/families.h"
#include "seahop/reach/plots.h"

int main(int argc, char** argv) {
  using namespace seahop;
  const std::string out = argc > 1 ? argv[1] : ".";
  const Params p = preset("initial");
  BoundaryOptions o;  // apex in (1.0 m/s, 0.7 m), neutral touchdown angle, accelerated limits, no spring limit
  o.points = 16;      // a coarse boundary: a few seconds
  o.ocp.intervals = 24;
  o.probe = false;
  o.accuracy.tol = 1e-4;  // every vertex refined until its estimated error is below 0.1 mm, mm/s
  o.workers = 2;          // worker processes (the vertices do not depend on it)
  const BoundaryResult b = trace_boundary(p, o);
  if (b.status != BoundaryStatus::ok) {
    std::cerr << "boundary: " << to_string(b.status) << "\n";
    return 1;
  }
  // The second tracer: the lowest and highest apex at 8 speeds; the two polygons must agree.
  const BoundaryResult sweep = slice_boundary(p, o, 8);
  const RegionComparison agree = compare_regions(b.region, sweep.region);
  const ApexStart start{o.xdot, o.y, b.alpha_td};
  FamilyGrid grid;
  grid.n_t0 = grid.n_A = 21;
  const FamilyRegions f = family_regions(p, start, MotionClass::accel, grid);
  const FamilyComparison c = compare_with_family(b, f.points, false, f.concave[0], "accel");

  nlohmann::json j = to_json(b);
  j["inclusion"] = {{"accel", finite_or_null(c.inclusion)}};
  j["area_ratio"] = {{"accel", finite_or_null(c.area_ratio)}};
  j["sweep"] = to_json(sweep);
  j["cross_check"] = {{"area_sweep", finite_or_null(sweep.area)}, {"hausdorff", finite_or_null(agree.hausdorff_distance)}};
  ensure_directory(out);
  write_file_atomic(out + "/true_boundary.json", dump_json(j));
  SvgPlot plot = apex_plot("True accelerated-limits boundary vs the accelerated family (initial set)");
  draw_family(plot, f, family_color(MotionClass::accel), "accel family", true, false, true);
  std::vector<Point2> ring = b.vertices;
  ring.push_back(ring.front());
  plot.line(ring, "#000000", 2.0, "OCP boundary (rays)");
  std::vector<Point2> sring = sweep.vertices;
  if (!sring.empty()) sring.push_back(sring.front());
  plot.line(sring, "#ff7f0e", 1.5, "OCP boundary (sweep)", true);
  write_file_atomic(out + "/true_boundary.svg", plot.render(FigureOptions{}, 0.75));
  std::cout << "true boundary: " << b.vertices.size() << " vertices, area " << b.area << " (family hull "
            << c.family_area << ", ratio " << c.area_ratio << "), " << 100 * c.inclusion
            << "% of the family inside, max apex error " << b.max_apex_error << ", " << b.time_s << " s; sweep area "
            << sweep.area << ", Hausdorff distance to it " << agree.hausdorff_distance << "\n";
  return 0;
}

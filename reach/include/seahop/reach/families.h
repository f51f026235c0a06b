#pragma once
// Sampled reachable apex sets of the paper's actuator-motion classes (Sec. II-B, Figs. 4-6): a grid over
// the start time t0 and amplitude A of a unit, ramp or accelerated step, each node one apex-to-apex step,
// and the regions (convex and concave hulls) of the resulting next apex states, with and without the
// spring-travel limit.
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "seahop/models/actuator.h"
#include "seahop/models/params.h"
#include "seahop/base/progress.h"
#include "seahop/models/simulator.h"
#include "seahop/region/region.h"

namespace seahop {

struct ApexStart {
  double xdot = 1.0;     // [m/s]
  double y = 0.7;        // [m]
  double alpha_td = 0;   // [rad]
};

struct FamilyGrid {
  int n_t0 = 41, n_A = 41;
  // t0 range [s]; t0_max < 0 means "the passive stance end" (the default range is TD .. passive take-off).
  double t0_min = 0, t0_max = -1;
  double A_min = -0.1, A_max = 0.1;  // amplitude range [m]
  int workers = 1;                   // worker threads: grid nodes are independent (same result for any)
  Progress progress;                 // optional: "sampling" nodes done of total, then "hulls"
};

struct FamilyPoint {
  double t0 = 0, A = 0;
  StepStatus status = StepStatus::ok;
  double x = 0, xdot = 0, y = 0, min_spring_length = 0;
  bool bottomed_out = false;
};

// The next apex for every (t0, A) node, in row-major order (t0 outer). Deterministic for any thread count.
std::vector<FamilyPoint> sample_family(const Params& p, const ApexStart& start, MotionClass motion,
                                       const FamilyGrid& grid);

// The passive stance duration (the default end of the t0 range); NaN if the passive step fails.
double passive_stance_time(const Params& p, const ApexStart& start);

// Points of a family that a spring-limit setting admits: status ok, and (with the limit) L_k >= Lk_min.
std::vector<Point2> admitted_apexes(const std::vector<FamilyPoint>& pts, bool spring_limit);

struct FamilyRegions {
  MotionClass motion;
  std::vector<FamilyPoint> points;
  Region convex[2], concave[2];  // index: 0 = no_limit, 1 = limit
};

FamilyRegions family_regions(const Params& p, const ApexStart& start, MotionClass motion, const FamilyGrid& grid);
// Several classes at once (sampling and hulls spread over grid.workers), in the order given.
std::vector<FamilyRegions> family_regions(const Params& p, const ApexStart& start,
                                          const std::vector<MotionClass>& motions, const FamilyGrid& grid);

// JSON of one family, the region.json layout: {no_limit|limit: {points, convex_hull, concave_hull}}; with the
// limit, nodes that bottom out carry status "bottomed_out". write_no_limit / write_limit select the keys.
nlohmann::json to_json(const FamilyRegions& f, const Params& p, bool write_no_limit = true, bool write_limit = true);

// region.csv: one row per sampled node and one per hull vertex of each family (family, limit, kind =
// point | convex_hull | concave_hull, piece, ring (0: outer), index, t0_s, A_m, xdot_mps, y_m, status), for a
// spreadsheet or a plotting script without a JSON reader; no_limit / limit select the settings.
std::string family_regions_csv(const std::vector<FamilyRegions>& fams, bool no_limit, bool limit);

// Smallest precompression [m] for which the passive jump (L_a = 0, neutral TD angle) keeps L_k >= Lk_min,
// by bisection to `tol` in [0, p_hi]; NaN if even p_hi bottoms out or no neutral angle exists.
double min_precompression_passive(const Params& p, double xdot, double y, double tol = 1e-5, double p_hi = 0.3);

}  // namespace seahop

#pragma once
// Viability of the actuated lossy SLIP over unsensed rough terrain: from which apex states can the hopper
// keep running forever, whatever sequence of ground-height changes |dh| <= D it meets, with the touchdown
// angle committed at the apex and the stance motion chosen once touchdown has revealed the ground?
//
// The states are a grid over the apex state, either (apex speed xdot [m/s], apex height y [m]) or (apex
// energy E [J], normalised height s = m g y / E); E alone fixed gives a slice of s values. The apex height
// is measured from the ground of the last stance. One step: the angle alpha_td (a grid), the ground dh in
// [-D, D] above the one the step left (a grid, both ends included), the stance motion (a step of the class,
// the (t0, A) grid of the family, or none), then apex_step from the apex at height y - dh above the new
// ground. A step fails on any status other than ok, on bottoming out with the spring limit, on a next apex
// speed <= 0 (unless reversal is allowed), and when the next apex leaves the grid's box (unless the edges
// clamp). kernel.h computes the kernels; this header sets up the SLIP's transition map and reports.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "seahop/base/progress.h"
#include "seahop/models/actuator.h"
#include "seahop/models/params.h"
#include "seahop/models/simulator.h"
#include "seahop/plot/figure.h"
#include "seahop/viability/kernel.h"

namespace seahop::viability {

enum class Coords { apex, energy };
std::string to_string(Coords c);

struct ViabilityOptions {
  Coords coords = Coords::apex;
  std::vector<double> axis0, axis1;  // apex: xdot [m/s], y [m]; energy: E [J] (one value: a slice), s [-]
  EdgeRule edges = EdgeRule::fail;
  std::vector<double> alpha_td;      // touchdown angles [rad], chosen at the apex
  MotionClass motion = MotionClass::accel;  // none: the passive stance
  int n_t0 = 11, n_A = 11;           // the family's grid of (t0, A) (a class other than none)
  double t0_min = 0, t0_max = -1;    // [s]; t0_max < 0: the passive stance time at the reference apex
  double A_min = -0.1, A_max = 0.1;  // [m]
  double xdot_ref = 1.0, y_ref = 0.7;  // the reference apex of the default t0 range [m/s, m]
  double terrain = 0;                // D [m]: every step lands on ground within +-D of the one it left
  int terrain_grid = 9;              // dh values in [-D, D], both ends (1 when D = 0)
  bool sensed = false;               // the angle may depend on dh (terrain seen ahead)
  bool allow_reversal = false;       // a next apex speed <= 0 is not a failure
  bool spring_limit = true;          // L_k >= Lk_min in every stance
  StepOptions step;                  // the simulator's tolerances
  std::optional<std::array<double, 4>> target;  // [lo0, hi0, lo1, hi1] in the grid's coordinates
  int capture_max_steps = 50;
  // Capture basins aim at the target box; a target smaller than a cell (a point) is widened to the nodes
  // within this many cells of it, since no finite family of motions hits one cell for every dh.
  int capture_cells = 2;
  // The policy checked at this many times finer terrain (dh between the grid's values): a node that fails is
  // removed and the kernel computed again without it, until every node passes; 1: no check.
  int verify_factor = 4;
  bool full_report = true;           // false: the conservative kernel alone (max_terrain's bisection)
  int workers = 1;
  Progress progress;
};

// One viable state's policy: the angle with the largest margin (the most viable neighbours in the angle
// grid on both sides), and per dh the first motion of the family that lands inside the kernel.
struct PolicyMotion {
  double dh = 0, t0 = 0, A = 0;  // [m], [s], [m]
};
struct PolicyEntry {
  int node = 0;
  double alpha_td = 0;  // [rad]
  std::vector<uint8_t> viable;  // per angle of the grid: it keeps the node in the kernel
  std::vector<PolicyMotion> motions;
};

struct ViabilityResult {
  ViabilityOptions options;
  StateGrid grid;
  std::vector<double> dh;                    // the terrain grid [m]
  std::vector<std::array<double, 2>> controls;  // (t0, A) of each control, in search order
  KernelResult conservative, optimistic;
  std::vector<double> measure;               // per node: fraction of the angles that keep it viable (conservative)
  std::vector<PolicyEntry> policy;           // per conservative-kernel node
  std::vector<int> capture;                  // per node (with a target): fewest steps to the target, -1 none
  std::vector<uint8_t> target_nodes;         // the nodes the target covers (a point: its cell's corners)
  std::vector<uint8_t> capture_nodes;        // the nodes capture basins aim at
  double area_conservative = 0;              // area of the cells whose corners are all in the kernel
  double area_optimistic = 0;                // ... any of whose corners is in the optimistic kernel
  struct Verification {
    int factor = 1;          // the finer terrain grid's factor (1: not checked)
    int dh_values = 0;       // its dh values
    int removed = 0;         // nodes removed from the kernel because their policy failed there
    int iterations = 0;      // kernels computed again
    long transitions = 0;    // apex maps of the checks
  } verification;
  long transitions = 0;                      // apex maps evaluated
  double time_s = 0;
};

// The apex (xdot, y) of a node, from whichever coordinates the grid has.
std::array<double, 2> apex_of(const Params& p, Coords c, double v0, double v1);
// The grid coordinates of an apex.
std::array<double, 2> coords_of(const Params& p, Coords c, double xdot, double y);

// What `seahop viability` computes without options: apex states xdot in [0.2, 2] m/s by y in [L0, 2 L0] (41
// x 41), 31 angles from 90 to 120 deg, accelerated steps on an 11 x 11 family, D = 0.05 m on 9 dh values, the
// target apex (1.0 m/s, 0.7 m).
ViabilityOptions default_viability_options(const Params& p);

ViabilityResult viability(const Params& p, const ViabilityOptions& o);

// The hopper's transition map for a set of options: the grid, the terrain grid, the controls and next().
// Every process of a farm builds the same one from the same options, so a transition evaluated by any of
// them is the one the others would evaluate.
class ViabilityProblem {
 public:
  ViabilityProblem(const Params& p, const ViabilityOptions& o);
  ViabilityProblem(const ViabilityProblem&) = delete;
  ViabilityProblem& operator=(const ViabilityProblem&) = delete;
  const Params& params() const { return p_; }
  const ViabilityOptions& options() const { return o_; }
  const StateGrid& grid() const { return grid_; }
  const std::vector<double>& dh() const { return dh_; }
  const std::vector<std::array<double, 2>>& controls() const { return controls_; }
  const TransitionMap& map() const { return map_; }
  // The options of the kernel's first round (the conservative kernel of every node).
  KernelOptions first_round_options() const;

 private:
  Params p_;
  ViabilityOptions o_;
  StateGrid grid_;
  std::vector<double> dh_;
  std::vector<std::array<double, 2>> controls_;
  std::vector<ActuatorProfile> profiles_;  // built once: a profile allocates, an apex map must not
  std::vector<std::array<double, 2>> apex_;  // of every node
  TransitionMap map_;
};

// viability() on a problem whose cache may hold transitions already (preloaded from a farm's first round):
// the same result, since next() is deterministic and the cache's rows are its cells in control order.
// `workers` replaces the options' (the problem is shared by the processes, the threads are this one's).
ViabilityResult viability(const ViabilityProblem& problem, TransitionCache& cache, int workers);

// Does the conservative kernel contain every target node? (false without a target)
bool contains_target(const ViabilityResult& r);

// The largest D (to `tol` by bisection on [0, hi]) for which the kernel of o (with its terrain grid and
// target) still contains the target; NaN when it does not at D = 0.
struct MaxTerrain {
  double D = 0;        // [m]
  double bracket = 0;  // the next D tried failed: D + bracket [m]
  int kernels = 0;     // kernels computed
};
MaxTerrain max_terrain(const Params& p, ViabilityOptions o, double hi, double tol = 1e-3);

// viability.json (docs/viability.md): axes, the kernels, measure, policy, capture steps, areas, counts.
nlohmann::json to_json(const ViabilityResult& r);
// One row per node: coordinates, kernel flags, measure, policy angle, capture steps.
std::string viability_csv(const ViabilityResult& r);
// The picture: the kernel over the grid, the measure as shading, capture basins as contours, the target.
std::string viability_svg(const ViabilityResult& r, const std::string& title, const FigureOptions& fig = {});

}  // namespace seahop::viability

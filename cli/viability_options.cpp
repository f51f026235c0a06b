// The options of `seahop viability` (viability_options.h).
#include "viability_options.h"

#include <cmath>

#include "option_checks.h"
#include "seahop/base/errors.h"
#include "seahop/base/input_file.h"
#include "seahop/base/io.h"
#include "seahop/base/validate.h"
#include "seahop/models/simulator.h"

namespace seahop::cli {
namespace {

// "NAME=LO:HI,NAME=LO:HI" for the two axes of `coords`, in that order; with `only_second`, the second alone.
std::array<std::array<double, 2>, 2> parse_range(const std::string& text, const std::array<const char*, 2>& names,
                                                 bool only_second = false) {
  std::array<std::array<double, 2>, 2> r{};
  std::array<bool, 2> seen{false, false};
  size_t at = 0;
  while (at <= text.size()) {
    const size_t comma = text.find(',', at);
    const std::string item = trim(text.substr(at, comma == std::string::npos ? std::string::npos : comma - at));
    const size_t eq = item.find('='), colon = item.find(':');
    if (eq == std::string::npos || colon == std::string::npos || colon < eq)
      throw InputError("--range '" + printable(text) + "': expected " + names[0] + "=LO:HI," + names[1] + "=LO:HI");
    const std::string name = item.substr(0, eq);
    int k = name == names[0] ? 0 : name == names[1] ? 1 : -1;
    if (k < 0 || seen[k])
      throw InputError("--range: '" + printable(name) + "': expected " + names[0] + " and " + names[1] + " once each");
    seen[k] = true;
    r[k][0] = parse_number(item.substr(eq + 1, colon - eq - 1), "--range " + name);
    r[k][1] = parse_number(item.substr(colon + 1), "--range " + name);
    if (!(r[k][0] < r[k][1])) throw InputError("--range " + name + ": expected LO < HI");
    if (comma == std::string::npos) break;
    at = comma + 1;
  }
  if (only_second && seen[0]) throw InputError("--range " + std::string(names[0]) + ": fixed by --energy; give " + names[1] + "=LO:HI");
  if ((!seen[0] && !only_second) || !seen[1])
    throw InputError("--range '" + printable(text) + "': expected " + names[0] + "=LO:HI," + names[1] + "=LO:HI");
  return r;
}

std::pair<int, int> parse_pair_grid(const std::string& text, const std::string& option, long hi) {
  const auto n = parse_grid_size(text, option, "N", "M", hi);
  return {static_cast<int>(n.first), static_cast<int>(n.second)};
}

}  // namespace

void add_viability_options(CLI::App* cmd, ViabilityArgs& args) {
  args.params.add_to(cmd);
  cmd->add_option("--coords", args.coords, "state coordinates: apex (xdot [m/s], y [m]) or energy (E [J], s = m g y / E)")
      ->capture_default_str();
  cmd->add_option("--range", args.range,
                  "state box NAME=LO:HI,NAME=LO:HI (default apex: xdot=0.2:2,y=L0:2*L0; energy: E over the "
                  "box of apex speeds 0.2..2 m/s at heights L0..2 L0, s=0.1:1)");
  cmd->add_option("--grid", args.grid, "state nodes NxM (first axis, second axis; with --energy: M, the s values)")
      ->capture_default_str();
  cmd->add_option("--energy", args.energy, "[energy] a single apex energy [J]: the states are s values at it")
      ->check(finite_number());  // 'nan' is no "not given", '' no 0
  cmd->add_option("--alpha", args.alpha, "touchdown angles LO:HI:N [deg] (counter-clockwise from the ground)")
      ->capture_default_str();
  cmd->add_option("--motion", args.motion, "stance motion: none (passive), unit, ramp or accel (that family's grid)")
      ->capture_default_str();
  cmd->add_option("--family-grid", args.family_grid, "the family's (t0, A) grid N_T0xN_A")->capture_default_str();
  cmd->add_option("--t0-range", args.t0_range, "family start times A,B [s] (default: TD .. the passive stance end "
                                                "at the target apex)");
  cmd->add_option("--amp-range", args.amp_range, "family amplitudes A_MIN,A_MAX [m]")->capture_default_str();
  cmd->add_option("--terrain", args.terrain, "D [m]: each step's ground within +-D of the ground it left, unsensed")
      ->check(in_range({0.0, 5.0, "m"}))
      ->capture_default_str();
  cmd->add_option("--terrain-grid", args.terrain_grid, "dh values in [-D, D], both ends")
      ->transform(count_in(1, 1001))
      ->capture_default_str();
  cmd->add_flag("--sensed", args.sensed, "the angle may depend on dh (terrain seen ahead), for comparison");
  cmd->add_flag("--allow-reversal", args.allow_reversal, "a next apex speed <= 0 is not a failure");
  cmd->add_option("--spring-limit", args.spring_limit, "on|off: bottoming out the spring is a failure")
      ->capture_default_str();
  cmd->add_option("--edges", args.edges,
                  "fail (a next apex outside the grid's box is a failure) or clamp (it counts as the edge node)")
      ->capture_default_str();
  cmd->add_option("--target", args.target,
                  "target apex XDOT,Y or box X0:X1,Y0:Y1 in the grid's coordinates (default: the target apex "
                  "1.0,0.7): capture basins, and the set --max-terrain must keep");
  cmd->add_flag("--max-terrain", args.max_terrain, "also the largest D (bisection to 1 mm) whose kernel contains the target");
  cmd->add_option("--max-terrain-hi", args.max_terrain_hi, "upper end of the --max-terrain search [m]")
      ->check(in_range({1e-3, 5.0, "m"}))
      ->capture_default_str();
  cmd->add_option("--threads", args.farm.threads,
                  "worker threads per process (default: all cores; under MPI the cores of a node shared among its "
                  "ranks); the result does not depend on them")
      ->transform(count_in(0, 1024));  // 0: all cores, as the default
  cmd->add_option("--engine", args.farm.engine,
                  "auto (MPI when started by mpirun/srun, else threads), threads or mpi: where the first round's "
                  "transition maps run; the rest runs on rank 0")
      ->capture_default_str();
  cmd->add_option("--worker-timeout", args.farm.worker_timeout_s,
                  "[mpi] seconds without a heartbeat after which a worker's chunks are handed out again")
      ->capture_default_str();
  cmd->add_flag("--resume", args.resume,
                "continue from the journal in the output folder: evaluate only the first round's missing chunks");
  cmd->add_option("--out", args.out, "output folder: viability.json, viability.csv, viability.svg and the first round's journal.jsonl")->capture_default_str();
  cmd->add_flag("--json", args.json, "also print viability.json on stdout");
  add_progress_option(cmd, &args.progress);
}

viability::ViabilityOptions viability_options(const ViabilityArgs& args, const CLI::App& cmd, const Params& p) {
  viability::ViabilityOptions o;
  if (args.coords != "apex" && args.coords != "energy")
    throw InputError("--coords '" + printable(args.coords) + "': expected apex or energy");
  o.coords = args.coords == "apex" ? viability::Coords::apex : viability::Coords::energy;
  const bool slice = !std::isnan(args.energy);
  if (slice && o.coords != viability::Coords::energy) throw InputError("--energy belongs to --coords energy");
  if (slice && !(args.energy > 0 && std::isfinite(args.energy))) throw InputError("--energy: expected a positive energy [J]");
  // The default box: apex speeds 0.2..2 m/s at heights from one to two leg lengths.
  const std::array<double, 2> xd{0.2, 2.0}, yy{p.L0, 2 * p.L0};
  std::array<std::array<double, 2>, 2> box;
  const std::array<const char*, 2> names = o.coords == viability::Coords::apex ? std::array<const char*, 2>{"xdot", "y"}
                                                                                 : std::array<const char*, 2>{"E", "s"};
  if (!args.range.empty()) {
    box = parse_range(args.range, names, slice);
  } else if (o.coords == viability::Coords::apex) {
    box = {xd, yy};
  } else {
    box = {std::array<double, 2>{apex_energy(p, xd[0], yy[0]), apex_energy(p, xd[1], yy[1])}, std::array<double, 2>{0.1, 1.0}};
  }
  if (o.coords == viability::Coords::energy && (box[1][0] <= 0 || box[1][1] > 1))
    throw InputError("--range s: expected 0 < LO < HI <= 1");
  if (slice) {
    const long n = parse_count(args.grid, "--grid (with --energy: the number of s values)", 1, 100000);
    o.axis0 = {args.energy};
    o.axis1 = viability::linspace(box[1][0], box[1][1], static_cast<int>(n));
  } else {
    const auto [n0, n1] = parse_pair_grid(args.grid, "--grid", 4000);
    if (long(n0) * n1 > 1000000) throw InputError("--grid " + args.grid + ": at most 1e6 state nodes");
    o.axis0 = viability::linspace(box[0][0], box[0][1], n0);
    o.axis1 = viability::linspace(box[1][0], box[1][1], n1);
  }
  // LO:HI:N degrees.
  {
    const std::string& a = args.alpha;
    const size_t c1 = a.find(':'), c2 = c1 == std::string::npos ? c1 : a.find(':', c1 + 1);
    if (c2 == std::string::npos) throw InputError("--alpha '" + printable(a) + "': expected LO:HI:N [deg]");
    const double lo = parse_number(a.substr(0, c1), "--alpha LO"), hi = parse_number(a.substr(c1 + 1, c2 - c1 - 1), "--alpha HI");
    const long n = parse_count(a.substr(c2 + 1), "--alpha N", 1, 10000);
    if (!(lo <= hi)) throw InputError("--alpha '" + printable(a) + "': expected LO <= HI [deg]");
    check_touchdown_deg(lo, "--alpha LO");
    check_touchdown_deg(hi, "--alpha HI");
    for (double v : viability::linspace(lo, hi, static_cast<int>(n))) o.alpha_td.push_back(v * M_PI / 180);
  }
  if (args.motion == "ocp")
    throw InputError("--motion ocp: the kernel under the true limits is not computed by this version; the "
                     "families unit|ramp|accel give kernels inside it (their motions satisfy the limits)");
  o.motion = parse_motion_class(args.motion);
  const bool family = o.motion != MotionClass::none;
  for (const char* name : {"--family-grid", "--t0-range", "--amp-range"})
    if (!family && cmd.count(name) > 0) throw InputError(std::string(name) + " belongs to a motion family; it has no effect with --motion none");
  std::tie(o.n_t0, o.n_A) = parse_pair_grid(args.family_grid, "--family-grid", 1000);
  const auto amp = parse_list(args.amp_range, "--amp-range", 2);
  if (!(amp[0] <= amp[1]) || amp[0] < p.La_min - 1e-12 || amp[1] > p.La_max + 1e-12)
    throw InputError("--amp-range '" + args.amp_range + "': expected A_MIN,A_MAX [m] inside the actuator travel");
  o.A_min = amp[0];
  o.A_max = amp[1];
  if (!args.t0_range.empty()) {
    const auto t = parse_list(args.t0_range, "--t0-range", 2);
    if (!(t[0] >= 0 && t[0] <= t[1] && t[1] <= 100)) throw InputError("--t0-range: expected 0 <= A <= B <= 100 [s]");
    check_motion_start(t[1], "--t0-range B", NAN, p.t_max);
    o.t0_min = t[0];
    o.t0_max = t[1];
  }
  o.terrain = check_length_within(args.terrain, "--terrain", p.L0, "the leg length L0");  // a step the leg cannot span
  o.terrain_grid = args.terrain_grid;
  o.sensed = args.sensed;
  o.allow_reversal = args.allow_reversal;
  o.spring_limit = parse_on_off(args.spring_limit, "--spring-limit");
  if (args.edges != "fail" && args.edges != "clamp") throw InputError("--edges '" + printable(args.edges) + "': expected fail or clamp");
  o.edges = args.edges == "fail" ? viability::EdgeRule::fail : viability::EdgeRule::clamp;
  // The target: a point or a box in the grid's coordinates; by default the target apex.
  {
    std::array<double, 4> t{};
    if (args.target.empty()) {
      const auto c = viability::coords_of(p, o.coords, 1.0, 0.7);
      t = {c[0], c[0], c[1], c[1]};
      o.xdot_ref = 1.0;
      o.y_ref = 0.7;
    } else if (args.target.find(':') == std::string::npos) {
      const auto v = parse_list(args.target, "--target", 2);
      t = {v[0], v[0], v[1], v[1]};
    } else {
      const size_t comma = args.target.find(',');
      if (comma == std::string::npos) throw InputError("--target '" + printable(args.target) + "': expected X0:X1,Y0:Y1");
      auto span = [&](const std::string& s, const char* what) {
        const size_t c = s.find(':');
        if (c == std::string::npos) throw InputError(std::string("--target ") + what + ": expected LO:HI");
        return std::array<double, 2>{parse_number(s.substr(0, c), "--target"), parse_number(s.substr(c + 1), "--target")};
      };
      const auto a = span(args.target.substr(0, comma), names[0]), b = span(args.target.substr(comma + 1), names[1]);
      if (!(a[0] <= a[1] && b[0] <= b[1])) throw InputError("--target: expected LO <= HI on each axis");
      t = {a[0], a[1], b[0], b[1]};
    }
    const bool in0 = o.axis0.size() == 1 || (t[0] >= o.axis0.front() && t[1] <= o.axis0.back());
    const bool in1 = t[2] >= o.axis1.front() && t[3] <= o.axis1.back();
    if (!args.target.empty() && (!in0 || !in1)) throw InputError("--target: outside the state box (--range)");
    // The default target only where the box holds it.
    if (in0 && in1) o.target = t;
    else if (args.max_terrain)
      throw InputError("--max-terrain: the target apex 1.0,0.7 is outside the state box; give --target");
    if (o.coords == viability::Coords::apex && !args.target.empty()) {
      o.xdot_ref = 0.5 * (t[0] + t[1]);
      o.y_ref = 0.5 * (t[2] + t[3]);
    }
  }
  if (!args.max_terrain && cmd.count("--max-terrain-hi") > 0)
    throw InputError("--max-terrain-hi belongs to --max-terrain; it has no effect without it");
  return o;
}

}  // namespace seahop::cli

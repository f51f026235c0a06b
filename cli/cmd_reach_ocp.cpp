// `seahop reach --method ocp` (see reach_ocp.h): boundary, verification, comparison with the sampled
// families that satisfy the same limits, step-length ranges, and a picture.
#include "reach_ocp.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <thread>


#include <CLI/CLI.hpp>

#include "common.h"
#include "option_checks.h"
#include "option_effects.h"
#include "seahop/base/errors.h"
#include "seahop/base/io.h"
#include "seahop/reach/true_boundary.h"

namespace seahop::cli {
namespace {

struct OcpArgs {
  std::string limits = "accel";
  std::string trace = "auto";
  int points = 64;
  int intervals = 32;
  std::string scheme = "hermite-simpson";
  std::string hessian = "exact";
  std::string probe = "on";
  std::string compare_grid = "41x41";
  std::string step_length = "on";
  std::string refine = "on";
  int refine_budget = 64;
  double arc_tol = 1e-3;
  std::string trajectory_dir;
  double tol = 1e-5;
  std::string mesh = "adaptive";
  std::string vertices = "collocation";
};
// The accuracy asked of every vertex: an estimated discretisation error is the difference of two solves, each
// converged to Ipopt's constraint tolerance of 1e-10, so a target below 1e-8 is never met and the mesh would
// be refined to its limit on every vertex.
const Range kAccuracyTol{1e-8, 1.0, "m, m/s", false, true};
const Range kArcTol{1e-8, 1.0, "m, m/s", false, true};

thread_local OcpArgs g_ocp;  // per thread and reset per app: the Python module runs commands in threads
thread_local CLI::App* g_reach_cmd = nullptr;  // to read the shared --threads option of `reach`

// `reach --threads` (added by the sampled method; read here whichever registered first): worker processes.
int ocp_threads() {
  const CLI::Option* opt = g_reach_cmd ? g_reach_cmd->get_option_no_throw("--threads") : nullptr;
  const int n = threads_or_every_core(opt && opt->count() > 0 ? opt->as<int>() : 0);
  return std::min(n, 256);  // a given --threads is checked by its option (0..256); the default is the cores
}

FamilyGrid parse_compare_grid(const std::string& text) {
  const auto n = parse_grid_size(text, "--compare-grid", "N_T0", "N_A", 1000000);
  if (n.first * n.second > 1000000)
    throw InputError("--compare-grid '" + printable(text) + "': " + std::to_string(n.first * n.second) +
                     " nodes: expected at most 1000000");
  FamilyGrid g;
  g.n_t0 = static_cast<int>(n.first);
  g.n_A = static_cast<int>(n.second);
  return g;
}

}  // namespace

void add_reach_ocp_options(CLI::App* cmd) {
  g_ocp = OcpArgs{};
  g_reach_cmd = cmd;
  cmd->add_option("--limits", g_ocp.limits, "[ocp] limit set on L_a(t): accel|ramp|unit (unit takes minutes: "
                                            "--trace auto runs both tracers, about 4-7 min on 2 cores; --trace "
                                            "rays alone about a third of that)")
      ->capture_default_str();
  cmd->add_option("--trace", g_ocp.trace,
                  "[ocp] rays (ray shooting from an interior point), sweep (min and max apex height per apex "
                  "speed, --points/2 speeds), both (the sweep first, then the rays refined through its "
                  "vertices; boundary.json gets both and a cross-check) or auto (both for unit limits, whose "
                  "local optima have several branches; rays for accel and ramp limits)")
      ->capture_default_str();
  cmd->add_option("--points", g_ocp.points, "[ocp] boundary rays (plus the 4 extremes)")
      ->transform(count_in(3, 4096))
      ->capture_default_str();
  cmd->add_option("--trajectory", g_ocp.trajectory_dir, "[ocp] also write each vertex's optimal stance as "
                                                        "DIR/vertex_NNN.csv");
  cmd->add_option("--intervals", g_ocp.intervals,
                  "[ocp] collocation intervals (the fixed mesh with --mesh uniform, the starting mesh otherwise)")
      ->transform(count_in(4, 1000))
      ->capture_default_str();
  cmd->add_option("--tol", g_ocp.tol,
                  "[ocp] accuracy [m, m/s]: the mesh is refined until every vertex's estimated discretisation "
                  "error is below it")
      ->check(in_range(kAccuracyTol))
      ->capture_default_str();
  cmd->add_option("--mesh", g_ocp.mesh,
                  "[ocp] adaptive (refine the intervals holding a switch of the motion until --tol) or uniform "
                  "(the fixed mesh of --intervals, its error estimated)")
      ->capture_default_str();
  cmd->add_option("--vertices", g_ocp.vertices,
                  "[ocp] collocation (each vertex refined on the mesh to --tol) or structure (accel and ramp "
                  "limits: each vertex by its switching structure, exact to the integrator where Pontryagin's "
                  "conditions certify it, else the mesh refinement)")
      ->capture_default_str();
  cmd->add_option("--scheme", g_ocp.scheme, "[ocp] hermite-simpson|trapezoid")->capture_default_str();
  cmd->add_option("--hessian", g_ocp.hessian, "[ocp] exact|lbfgs")->capture_default_str();
  cmd->add_option("--probe", g_ocp.probe, "[ocp] star-shapedness probe per ray: on|off")->capture_default_str();
  cmd->add_option("--compare-grid", g_ocp.compare_grid, "[ocp] family grid N_T0xN_A for inclusion/area ratio")
      ->capture_default_str();
  cmd->add_option("--step-length", g_ocp.step_length, "[ocp] min/max apex x at interior points: on|off")
      ->capture_default_str();
  cmd->add_option("--refine", g_ocp.refine,
                  "[ocp] extra rays through compare-grid family points left outside the boundary: on|off")
      ->capture_default_str();
  cmd->add_option("--arc-tol", g_ocp.arc_tol,
                  "[ocp] with --trace both (and auto on unit limits): a vertex of one tracer farther than this "
                  "from the other's polygon [m, m/s] is part of an uncertain arc (the polygons' chords, not the "
                  "mesh, set the floor)")
      ->check(in_range(kArcTol))
      ->capture_default_str();
  cmd->add_option("--refine-budget", g_ocp.refine_budget, "[ocp] extra refinement rays at most")
      ->transform(count_in(0, 100000))
      ->capture_default_str();
  only_with(cmd, "--refine-budget", "--refine", {"on"});
}

void run_reach_ocp(const ReachArgs& a) {
  const Params p = a.params.resolve();
  const auto apex = parse_apex(a.apex, "--apex");
  BoundaryOptions o;
  o.xdot = apex[0];
  o.y = apex[1];
  o.alpha_td = resolve_touchdown_angle(p, o.xdot, o.y, a.alpha);
  o.ocp.limits = ocp::parse_limits(g_ocp.limits, "--limits");
  o.ocp.spring_limit = parse_on_off(a.spring_limit.empty() ? "off" : a.spring_limit, "--spring-limit (ocp)");
  o.points = g_ocp.points;  // --points, --intervals, --refine-budget: count_in on their options
  o.ocp.intervals = g_ocp.intervals;
  o.accuracy.tol = check_range(g_ocp.tol, "--tol", kAccuracyTol);
  o.accuracy.mode = ocp::parse_mesh_mode(g_ocp.mesh, "--mesh");
  o.ocp.scheme = ocp::parse_scheme(g_ocp.scheme, "--scheme");
  if (g_ocp.vertices != "collocation" && g_ocp.vertices != "structure")
    throw InputError("--vertices '" + g_ocp.vertices + "': expected collocation or structure");
  o.structure_vertices = g_ocp.vertices == "structure";
  if (o.structure_vertices && o.ocp.limits == ocp::ActuatorLimits::unit)
    throw InputError("--vertices structure: has no effect with --limits unit (unit-limit motions jump in L_a; "
                     "the switching structure covers accel and ramp limits)");
  if (g_ocp.hessian != "exact" && g_ocp.hessian != "lbfgs")
    throw InputError("--hessian '" + g_ocp.hessian + "': expected exact or lbfgs");
  o.ocp.solver.hessian = g_ocp.hessian == "exact" ? ocp::HessianMode::exact : ocp::HessianMode::lbfgs;
  o.probe = parse_on_off(g_ocp.probe, "--probe");
  if (g_ocp.trace != "rays" && g_ocp.trace != "sweep" && g_ocp.trace != "both" && g_ocp.trace != "auto")
    throw InputError("--trace '" + g_ocp.trace + "': expected rays, sweep, both or auto");
  const bool step_length = parse_on_off(g_ocp.step_length, "--step-length");
  const bool refine = parse_on_off(g_ocp.refine, "--refine");
  check_range(g_ocp.arc_tol, "--arc-tol", kArcTol);
  if (g_ocp.trace != "both" && g_ocp.trace != "auto" && g_reach_cmd && g_reach_cmd->count("--arc-tol") > 0)
    throw InputError("--arc-tol belongs to --trace both or auto (it compares the two tracers); it has no effect "
                     "with --trace " + g_ocp.trace);
  FamilyGrid grid = parse_compare_grid(g_ocp.compare_grid);
  if (a.format != "json" && a.format != "csv") throw InputError("--format '" + a.format + "': expected json or csv");
  o.refine_budget = g_ocp.refine_budget;
  o.workers = ocp_threads();
  o.progress = output().progress(a.progress);
  check_output_dir(a.out);

  TrueBoundaryOptions t;
  t.boundary = o;
  t.trace = g_ocp.trace;
  t.refine = refine;
  t.compare_grid = grid;
  t.arc_tol = g_ocp.arc_tol;
  t.step_length = step_length;
  const TrueBoundaryResult r = true_boundary(p, t);
  const BoundaryResult& b = r.traced.boundary;
  nlohmann::json j = to_json(r, t.arc_tol);
  if (!g_ocp.trajectory_dir.empty()) {
    const std::vector<std::string> csv = vertex_trajectory_csv(b);
    for (size_t v = 0; v < csv.size(); ++v) {
      char name[32];
      std::snprintf(name, sizeof name, "vertex_%03zu.csv", v);
      write_text_file(g_ocp.trajectory_dir, name, csv[v]);
    }
  }
  if (a.format == "csv") write_text_file(a.out, "boundary.csv", boundary_csv(b));
  j["preset"] = a.params.preset_used();
  j["parameters"] = to_json(p);
  j["method"] = "ocp";
  j["limits"] = ocp::to_string(o.ocp.limits);
  j["spring_limit"] = o.ocp.spring_limit ? "on" : "off";
  j["alpha_td_deg"] = o.alpha_td * 180 / M_PI;
  j["apex_in"] = {{"xdot", o.xdot}, {"y", o.y}};
  j["options"] = {{"trace", g_ocp.trace}, {"trace_used", r.trace_used}, {"points", o.points},
                  {"intervals", o.ocp.intervals},
                  {"tol", o.accuracy.tol}, {"mesh", ocp::to_string(o.accuracy.mode)}, {"vertices", g_ocp.vertices}, {"threads", o.workers}, {"scheme", ocp::to_string(o.ocp.scheme)},
                  {"hessian", g_ocp.hessian}, {"probe", o.probe}, {"compare_grid", {grid.n_t0, grid.n_A}},
                  {"refine", refine}, {"refine_budget", o.refine_budget}, {"arc_tol", g_ocp.arc_tol}};
  const SvgPlot plot = true_boundary_figure(r, t, "True " + ocp::to_string(o.ocp.limits) +
                                                     "-limits boundary (OCP) vs sampled families (" + a.params.set_label() +
                                                     ", spring limit " + (o.ocp.spring_limit ? "on" : "off") + ")");
  if (a.summary || a.format == "csv") {  // areas and statuses: no per-solve records or motions
    j.erase("solves");
    j["boundary"].erase("vertex_motions");
    if (j.contains("sweep")) j["sweep"].erase("solves");
  }
  output().end_progress();
  // Warnings and a status other than ok on stderr too (the JSON keeps them all).
  for (const std::string& w : b.warnings) std::cerr << "warning: " << w << "\n";
  if (r.trace_used == "both")
    for (const std::string& w : r.traced.slices.warnings) std::cerr << "warning (sweep): " << w << "\n";
  const FigureOptions fig = a.figure.resolve();
  write_figure(a.out, "boundary.svg", plot.render(fig, 0.75), fig);
  write_json_result(j, a.out, "boundary.json", a.json);
  if (!a.json)
    cli_stderr() << "wrote " << a.out << "/boundary.json and " << a.out << "/" << figure_names("boundary.svg", fig)
                 << " (status " << to_string(r.status)  // the result's, as boundary.json
                 << ", area " << b.area << ", " << b.vertices.size() << " vertices)\n";
}

}  // namespace seahop::cli

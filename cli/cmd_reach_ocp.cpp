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
#include "seahop/base/errors.h"
#include "seahop/base/io.h"
#include "seahop/reach/boundary.h"
#include "seahop/reach/boundary_compare.h"
#include "seahop/reach/families.h"
#include "seahop/reach/plots.h"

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
};
thread_local OcpArgs g_ocp;  // per thread and reset per app: the Python module runs commands in threads
thread_local CLI::App* g_reach_cmd = nullptr;  // to read the shared --threads option of `reach`

// `reach --threads` (added by the sampled method; read here whichever registered first): worker processes.
int ocp_threads() {
  const CLI::Option* opt = g_reach_cmd ? g_reach_cmd->get_option_no_throw("--threads") : nullptr;
  const int n = opt && opt->count() > 0 ? opt->as<int>() : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  if (n < 1 || n > 256) throw InputError("--threads: expected 1..256");
  return n;
}

// The optimal motion of each vertex at the mesh knots (boundary.json) and each vertex's stance as CSV
// (--trajectory DIR); angles in degrees (docs/model.md §7).
nlohmann::json vertex_motions_json(const BoundaryResult& b) {
  nlohmann::json out = nlohmann::json::array();
  for (const ocp::StanceTrajectory& m : b.ray_motions) {
    nlohmann::json t = nlohmann::json::array(), La = nlohmann::json::array(), dLa = nlohmann::json::array();
    for (size_t k = 0; k < m.z.size(); ++k) {
      t.push_back(m.time(int(k)));
      La.push_back(finite_or_null(m.z[k][4]));
      dLa.push_back(finite_or_null(m.z[k][5]));
    }
    out.push_back({{"duration_s", m.empty() ? nlohmann::json() : finite_or_null(m.duration)},
                   {"t_s", t}, {"La_m", La}, {"dLa_mps", dLa}});
  }
  return out;
}

void write_vertex_trajectories(const BoundaryResult& b, const std::string& dir) {
  for (size_t v = 0; v < b.ray_motions.size(); ++v) {
    const ocp::StanceTrajectory& m = b.ray_motions[v];
    std::string csv = "t_s,L_m,Ldot_mps,alpha_deg,alphadot_degps,La_m,dLa_mps\n";
    char row[256];
    for (size_t k = 0; k < m.z.size(); ++k) {
      const auto& z = m.z[k];
      std::snprintf(row, sizeof row, "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", m.time(int(k)), z[0], z[1],
                    z[2] * 180 / M_PI, z[3] * 180 / M_PI, z[4], z[5]);
      csv += row;
    }
    char name[32];
    std::snprintf(name, sizeof name, "vertex_%03zu.csv", v);
    write_text_file(dir, name, csv);
  }
}

std::string boundary_csv(const BoundaryResult& b) {
  std::string s = "index,xdot_mps,y_m,x_m,stance_duration_s\n";
  char row[160];
  for (size_t v = 0; v < b.vertices.size(); ++v) {
    const double x = v < b.ray_apex.size() ? b.ray_apex[v][0] : NAN;
    const double T = v < b.ray_motions.size() && !b.ray_motions[v].empty() ? b.ray_motions[v].duration : NAN;
    std::snprintf(row, sizeof row, "%zu,%.9g,%.9g,%.9g,%.9g\n", v, b.vertices[v].first, b.vertices[v].second, x, T);
    s += row;
  }
  return s;
}

FamilyGrid parse_compare_grid(const std::string& text) {
  const auto x = text.find('x');
  if (x == std::string::npos) throw InputError("--compare-grid '" + text + "': expected N_T0xN_A, e.g. 41x41");
  const auto n = parse_list(text.substr(0, x) + "," + text.substr(x + 1), "--compare-grid", 2);
  if (n[0] < 1 || n[1] < 1 || n[0] != std::floor(n[0]) || n[1] != std::floor(n[1]) || n[0] * n[1] > 1e6)
    throw InputError("--compare-grid '" + text + "': expected two positive integers N_T0xN_A (at most 1e6 nodes)");
  FamilyGrid g;
  g.n_t0 = static_cast<int>(n[0]);
  g.n_A = static_cast<int>(n[1]);
  return g;
}

// The sampled families whose motions satisfy the limits: accel steps satisfy all three limit sets, ramp
// steps the ramp and unit limits, unit steps only the unit (travel) limits.
std::vector<MotionClass> admissible_families(ocp::ActuatorLimits l) {
  switch (l) {
    case ocp::ActuatorLimits::accel: return {MotionClass::accel};
    case ocp::ActuatorLimits::ramp: return {MotionClass::ramp, MotionClass::accel};
    case ocp::ActuatorLimits::unit: return {MotionClass::unit, MotionClass::ramp, MotionClass::accel};
  }
  return {};
}

}  // namespace

void add_reach_ocp_options(CLI::App* cmd) {
  g_ocp = OcpArgs{};
  g_reach_cmd = cmd;
  cmd->add_option("--limits", g_ocp.limits, "[ocp] limit set on L_a(t): accel|ramp|unit")->capture_default_str();
  cmd->add_option("--trace", g_ocp.trace,
                  "[ocp] rays (ray shooting from an interior point), sweep (min and max apex height per apex "
                  "speed, --points/2 speeds), both (the sweep first, then the rays refined through its "
                  "vertices; boundary.json gets both and a cross-check) or auto (both for unit limits, whose "
                  "local optima have several branches; rays for accel and ramp limits)")
      ->capture_default_str();
  cmd->add_option("--points", g_ocp.points, "[ocp] boundary rays (plus the 4 extremes)")->capture_default_str();
  cmd->add_option("--trajectory", g_ocp.trajectory_dir, "[ocp] also write each vertex's optimal stance as "
                                                        "DIR/vertex_NNN.csv");
  cmd->add_option("--intervals", g_ocp.intervals,
                  "[ocp] collocation intervals (the fixed mesh with --mesh uniform, the starting mesh otherwise)")
      ->capture_default_str();
  cmd->add_option("--tol", g_ocp.tol,
                  "[ocp] accuracy [m, m/s]: the mesh is refined until every vertex's estimated discretisation "
                  "error is below it")
      ->capture_default_str();
  cmd->add_option("--mesh", g_ocp.mesh,
                  "[ocp] adaptive (refine the intervals holding a switch of the motion until --tol) or uniform "
                  "(the fixed mesh of --intervals, its error estimated)")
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
      ->capture_default_str();
  cmd->add_option("--refine-budget", g_ocp.refine_budget, "[ocp] extra refinement rays at most")
      ->capture_default_str();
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
  if (g_ocp.points < 3 || g_ocp.points > 4096) throw InputError("--points: expected 3..4096");
  if (g_ocp.intervals < 4 || g_ocp.intervals > 1000) throw InputError("--intervals: expected 4..1000");
  o.points = g_ocp.points;
  o.ocp.intervals = g_ocp.intervals;
  if (!(g_ocp.tol > 0) || !(g_ocp.tol < 1)) throw InputError("--tol: expected a number in (0, 1) [m, m/s]");
  o.accuracy.tol = g_ocp.tol;
  o.accuracy.mode = ocp::parse_mesh_mode(g_ocp.mesh, "--mesh");
  o.ocp.scheme = ocp::parse_scheme(g_ocp.scheme, "--scheme");
  if (g_ocp.hessian != "exact" && g_ocp.hessian != "lbfgs")
    throw InputError("--hessian '" + g_ocp.hessian + "': expected exact or lbfgs");
  o.ocp.solver.hessian = g_ocp.hessian == "exact" ? ocp::HessianMode::exact : ocp::HessianMode::lbfgs;
  o.probe = parse_on_off(g_ocp.probe, "--probe");
  if (g_ocp.trace != "rays" && g_ocp.trace != "sweep" && g_ocp.trace != "both" && g_ocp.trace != "auto")
    throw InputError("--trace '" + g_ocp.trace + "': expected rays, sweep, both or auto");
  const std::string trace = resolve_trace(g_ocp.trace, o.ocp.limits);
  const bool step_length = parse_on_off(g_ocp.step_length, "--step-length");
  const bool refine = parse_on_off(g_ocp.refine, "--refine");
  if (g_ocp.refine_budget < 0 || g_ocp.refine_budget > 100000) throw InputError("--refine-budget: expected 0..100000");
  if (!(g_ocp.arc_tol > 0) || !(g_ocp.arc_tol < 1)) throw InputError("--arc-tol: expected a number in (0, 1) [m, m/s]");
  if (g_ocp.trace != "both" && g_ocp.trace != "auto" && g_reach_cmd && g_reach_cmd->count("--arc-tol") > 0)
    throw InputError("--arc-tol belongs to --trace both or auto (it compares the two tracers); it has no effect "
                     "with --trace " + g_ocp.trace);
  FamilyGrid grid = parse_compare_grid(g_ocp.compare_grid);
  o.threads = ocp_threads();
  o.progress = output().progress(a.progress);
  check_output_dir(a.out);

  // The sampled families with the same (or stricter) limits, from the same apex and touchdown angle: their
  // admitted apexes are reachable, so the boundary is refined wherever it leaves one outside.
  const ApexStart start{o.xdot, o.y, o.alpha_td};
  const int lim = o.ocp.spring_limit ? 1 : 0;
  std::vector<FamilyRegions> families;
  for (MotionClass m : admissible_families(o.ocp.limits)) families.push_back(family_regions(p, start, m, grid));
  if (refine)
    for (const FamilyRegions& f : families)
      for (const Point2& q : admitted_apexes(f.points, o.ocp.spring_limit)) o.refine_targets.push_back(q);
  o.refine_budget = g_ocp.refine_budget;

  // With both, the sweep runs first and (with --refine on) feeds its vertices to the rays (run_tracers).
  const TracedBoundary traced = run_tracers(p, o, trace, refine);
  const BoundaryResult& b = traced.boundary;
  const BoundaryResult& sweep = traced.sweep;
  nlohmann::json j = to_json(b);
  if (a.format != "json" && a.format != "csv") throw InputError("--format '" + a.format + "': expected json or csv");
  j["boundary"]["vertex_motions"] = vertex_motions_json(b);
  if (!g_ocp.trajectory_dir.empty()) write_vertex_trajectories(b, g_ocp.trajectory_dir);
  if (a.format == "csv") write_text_file(a.out, "boundary.csv", boundary_csv(b));
  if (trace == "both") {
    j["sweep"] = to_json(sweep);
    const RegionComparison c = compare_regions(b.region, sweep.region);
    j["cross_check"] = {{"area_rays", finite_or_null(b.area)},
                        {"area_sweep", finite_or_null(sweep.area)},
                        {"rays_not_in_sweep_area", finite_or_null(c.a_not_in_b_area)},
                        {"sweep_not_in_rays_area", finite_or_null(c.b_not_in_a_area)},
                        {"hausdorff", finite_or_null(c.hausdorff_distance)}};
    // Where the tracers still disagree (several branches of local optima, as with unit limits): reported,
    // and the status says so.
    const std::vector<UncertainArc> arcs = uncertain_arcs(b, sweep, g_ocp.arc_tol);
    j["uncertain_arcs"] = nlohmann::json::array();
    for (const UncertainArc& arc : arcs) j["uncertain_arcs"].push_back(to_json(arc));
    j["cross_check"]["arc_tol"] = g_ocp.arc_tol;
    if (!arcs.empty() && b.status == "ok") j["status"] = "ok_with_uncertain_arcs";
  }
  j["preset"] = a.params.preset;
  j["parameters"] = to_json(p);
  j["method"] = "ocp";
  j["limits"] = ocp::to_string(o.ocp.limits);
  j["spring_limit"] = o.ocp.spring_limit ? "on" : "off";
  j["alpha_td_deg"] = o.alpha_td * 180 / M_PI;
  j["apex_in"] = {{"xdot", o.xdot}, {"y", o.y}};
  j["options"] = {{"trace", g_ocp.trace}, {"trace_used", trace}, {"points", o.points},
                  {"intervals", o.ocp.intervals},
                  {"tol", o.accuracy.tol}, {"mesh", ocp::to_string(o.accuracy.mode)}, {"threads", o.threads}, {"scheme", ocp::to_string(o.ocp.scheme)},
                  {"hessian", g_ocp.hessian}, {"probe", o.probe}, {"compare_grid", {grid.n_t0, grid.n_A}},
                  {"refine", refine}, {"refine_budget", o.refine_budget}, {"arc_tol", g_ocp.arc_tol}};

  SvgPlot plot = apex_plot("True " + ocp::to_string(o.ocp.limits) + "-limits boundary (OCP) vs sampled families (" +
                           a.params.preset + " set, spring limit " + (o.ocp.spring_limit ? "on" : "off") + ")");
  j["inclusion"] = nlohmann::json::object();
  j["area_ratio"] = nlohmann::json::object();
  j["family_comparison"] = nlohmann::json::object();
  for (const FamilyRegions& f : families) {
    const MotionClass m = f.motion;
    const FamilyComparison c = compare_with_family(b, f.points, o.ocp.spring_limit, f.concave[lim], to_string(m));
    j["inclusion"][c.family] = finite_or_null(c.inclusion);
    j["area_ratio"][c.family] = finite_or_null(c.area_ratio);
    j["family_comparison"][c.family] = to_json(c);
    draw_family(plot, f, family_color(m), to_string(m) + " family", !o.ocp.spring_limit, o.ocp.spring_limit, true);
  }
  if (!b.vertices.empty()) {
    std::vector<Point2> ring = b.vertices;
    ring.push_back(ring.front());
    plot.line(ring, "#000000", 2.0, "OCP boundary (" + ocp::to_string(o.ocp.limits) + " limits)");
    plot.points(b.vertices, "#000000", 2.0);
  }
  if (!sweep.vertices.empty()) {
    std::vector<Point2> ring = sweep.vertices;
    ring.push_back(ring.front());
    plot.line(ring, "#ff7f0e", 1.5, "sweep (cross-check)", true);
  }
  nlohmann::json steps = nlohmann::json::array();
  if (step_length)
    for (const StepLengthRange& s : step_length_ranges(p, o, b)) steps.push_back(to_json(s));
  j["step_length"] = steps;

  if (a.summary || a.format == "csv") {  // areas and statuses: no per-solve records or motions
    j.erase("solves");
    j["boundary"].erase("vertex_motions");
    if (j.contains("sweep")) j["sweep"].erase("solves");
  }
  output().end_progress();
  // Warnings and a status other than ok on stderr too (the JSON keeps them all).
  for (const std::string& w : b.warnings) std::cerr << "warning: " << w << "\n";
  if (trace == "both")
    for (const std::string& w : sweep.warnings) std::cerr << "warning (sweep): " << w << "\n";
  write_text_file(a.out, "boundary.svg", plot.render(820, 620));
  write_json_result(j, a.out, "boundary.json", a.json);
  if (!a.json)
    cli_stderr() << "wrote " << a.out << "/boundary.json and " << a.out << "/boundary.svg (status " << b.status
              << ", area " << b.area << ", " << b.vertices.size() << " vertices)\n";
}

}  // namespace seahop::cli

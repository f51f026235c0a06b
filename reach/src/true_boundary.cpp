// The whole true-boundary pipeline (true_boundary.h).
#include "seahop/reach/true_boundary.h"

#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "seahop/base/io.h"
#include "seahop/reach/plots.h"

namespace seahop {

std::vector<MotionClass> admissible_families(ocp::ActuatorLimits l) {
  switch (l) {
    case ocp::ActuatorLimits::accel: return {MotionClass::accel};
    case ocp::ActuatorLimits::ramp: return {MotionClass::ramp, MotionClass::accel};
    case ocp::ActuatorLimits::unit: return {MotionClass::unit, MotionClass::ramp, MotionClass::accel};
  }
  return {};
}

TrueBoundaryResult true_boundary(const Params& p, const TrueBoundaryOptions& o) {
  TrueBoundaryResult r;
  r.trace_used = resolve_trace(o.trace, o.boundary.ocp.limits);
  BoundaryOptions b = o.boundary;
  // The sampled families with the same (or stricter) limits, from the same apex and touchdown angle: their
  // admitted apexes are reachable, so the boundary is refined wherever it leaves one outside.
  const ApexStart start{b.xdot, b.y, b.alpha_td};
  if (o.compare || o.refine)
    for (MotionClass m : admissible_families(b.ocp.limits)) r.families.push_back(family_regions(p, start, m, o.compare_grid));
  if (o.refine)
    for (const FamilyRegions& f : r.families)
      for (const Point2& q : admitted_apexes(f.points, b.ocp.spring_limit)) b.refine_targets.push_back(q);

  // With both, the slice tracer runs first and (with refine) feeds its vertices to the rays.
  r.traced = run_tracers(p, b, r.trace_used, o.refine);
  const BoundaryResult& boundary = r.traced.boundary;
  r.status = boundary.status;
  if (r.trace_used == "both") {
    r.cross_check = compare_regions(boundary.region, r.traced.slices.region);
    // Where the tracers still disagree (several branches of local optima, as with unit limits): reported,
    // and the status says so.
    r.uncertain_arcs = uncertain_arcs(boundary, r.traced.slices, o.arc_tol);
    if (!r.uncertain_arcs.empty() && r.status == BoundaryStatus::ok) r.status = BoundaryStatus::ok_with_uncertain_arcs;
  }
  if (o.compare) {
    const int lim = b.ocp.spring_limit ? 1 : 0;
    for (const FamilyRegions& f : r.families)
      r.comparisons.push_back(compare_with_family(boundary, f.points, b.ocp.spring_limit, f.concave[lim], to_string(f.motion)));
  }
  if (o.step_length) r.step_lengths = step_length_ranges(p, b, boundary);
  return r;
}

namespace {

// The optimal motion of each vertex at the mesh knots; angles in degrees (docs/model.md §7).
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

}  // namespace

nlohmann::json to_json(const TrueBoundaryResult& r, double arc_tol) {
  const BoundaryResult& b = r.traced.boundary;
  nlohmann::json j = to_json(b);
  j["boundary"]["vertex_motions"] = vertex_motions_json(b);
  if (r.trace_used == "both") {
    const BoundaryResult& slices = r.traced.slices;
    j["sweep"] = to_json(slices);
    const RegionComparison& c = *r.cross_check;
    j["cross_check"] = {{"area_rays", finite_or_null(b.area)},
                        {"area_sweep", finite_or_null(slices.area)},
                        {"rays_not_in_sweep_area", finite_or_null(c.a_not_in_b_area)},
                        {"sweep_not_in_rays_area", finite_or_null(c.b_not_in_a_area)},
                        {"hausdorff", finite_or_null(c.hausdorff_distance)}};
    j["uncertain_arcs"] = nlohmann::json::array();
    for (const UncertainArc& arc : r.uncertain_arcs) j["uncertain_arcs"].push_back(to_json(arc));
    j["cross_check"]["arc_tol"] = arc_tol;
  }
  j["status"] = to_string(r.status);
  j["inclusion"] = nlohmann::json::object();
  j["area_ratio"] = nlohmann::json::object();
  j["family_comparison"] = nlohmann::json::object();
  for (const FamilyComparison& c : r.comparisons) {
    j["inclusion"][c.family] = finite_or_null(c.inclusion);
    j["area_ratio"][c.family] = finite_or_null(c.area_ratio);
    j["family_comparison"][c.family] = to_json(c);
  }
  nlohmann::json steps = nlohmann::json::array();
  for (const StepLengthRange& s : r.step_lengths) steps.push_back(to_json(s));
  j["step_length"] = steps;
  return j;
}

SvgPlot true_boundary_figure(const TrueBoundaryResult& r, const TrueBoundaryOptions& o, const std::string& title) {
  const bool spring_limit = o.boundary.ocp.spring_limit;
  SvgPlot plot = apex_plot(title);
  if (o.compare)
    for (const FamilyRegions& f : r.families)
      draw_family(plot, f, family_color(f.motion), to_string(f.motion) + " family", !spring_limit, spring_limit, true);
  const BoundaryResult& b = r.traced.boundary;
  if (!b.vertices.empty()) {
    std::vector<Point2> ring = b.vertices;
    ring.push_back(ring.front());
    plot.line(ring, "#000000", 1.2, "OCP boundary (" + ocp::to_string(o.boundary.ocp.limits) + " limits)");
    plot.points(b.vertices, "#000000", 1.4);
  }
  const BoundaryResult& slices = r.traced.slices;
  if (!slices.vertices.empty()) {
    std::vector<Point2> ring = slices.vertices;
    ring.push_back(ring.front());
    plot.line(ring, "#ff7f0e", 1.0, "sweep (cross-check)", true);
  }
  return plot;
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

std::vector<std::string> vertex_trajectory_csv(const BoundaryResult& b) {
  std::vector<std::string> out;
  for (const ocp::StanceTrajectory& m : b.ray_motions) {
    std::string csv = "t_s,L_m,Ldot_mps,alpha_deg,alphadot_degps,La_m,dLa_mps\n";
    char row[256];
    for (size_t k = 0; k < m.z.size(); ++k) {
      const auto& z = m.z[k];
      std::snprintf(row, sizeof row, "%.9g,%.9g,%.9g,%.9g,%.9g,%.9g,%.9g\n", m.time(int(k)), z[0], z[1],
                    z[2] * 180 / M_PI, z[3] * 180 / M_PI, z[4], z[5]);
      csv += row;
    }
    out.push_back(std::move(csv));
  }
  return out;
}

}  // namespace seahop

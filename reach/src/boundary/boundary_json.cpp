// The tracers' results as JSON (boundary.h) and their status names.
#include <cmath>

#include <nlohmann/json.hpp>

#include "seahop/base/io.h"
#include "seahop/reach/boundary.h"

namespace seahop {

nlohmann::json to_json(const BoundarySolve& s) {
  nlohmann::json j;
  j["role"] = s.role;
  j["index"] = s.index;
  j["angle_deg"] = finite_or_null(s.angle * 180 / M_PI);  // angles in files are degrees (docs/model.md §7)
  j["status"] = s.ok ? "ok" : "failed";
  j["ipopt_status"] = s.status;
  j["guess"] = s.guess;
  j["attempts"] = s.attempts;
  j["failed_attempts"] = s.failed_attempts;
  j["iterations"] = s.iterations;
  j["time_s"] = finite_or_null(s.time_s);
  j["apex"] = {{"x", finite_or_null(s.apex[0])}, {"xdot", finite_or_null(s.apex[1])}, {"y", finite_or_null(s.apex[2])}};
  j["apex_error"] = finite_or_null(s.apex_error);
  j["limit_violation"] = finite_or_null(s.limit_violation);
  j["constraint_violation"] = finite_or_null(s.constraint_violation);
  // Only a refined vertex solve has an estimate: for the others (centre, probes, a failed refinement) the
  // key is left out, so that an ok solve never carries a null.
  if (std::isfinite(s.error_estimate)) j["error_estimate"] = s.error_estimate;
  j["intervals"] = s.intervals;
  j["mesh_refinements"] = s.refinements;
  j["refine_solves"] = s.refine_solves;
  if (!s.structure.empty()) j["structure"] = s.structure;  // a vertex by its switching structure
  return j;
}

std::string to_string(BoundaryStatus s) {
  switch (s) {
    case BoundaryStatus::ok: return "ok";
    case BoundaryStatus::ok_with_uncertain_arcs: return "ok_with_uncertain_arcs";
    case BoundaryStatus::no_touchdown: return "no_touchdown";
    case BoundaryStatus::no_neutral_angle: return "no_neutral_angle";
    case BoundaryStatus::infeasible: return "infeasible";
  }
  return "unknown";
}

nlohmann::json to_json(const BoundaryResult& r) {
  nlohmann::json j;
  j["trace"] = r.trace;
  j["status"] = to_string(r.status);
  nlohmann::json verts = nlohmann::json::array();
  for (const auto& [x, y] : r.vertices) verts.push_back({finite_or_null(x), finite_or_null(y)});
  nlohmann::json errs = nlohmann::json::array();
  for (double e : r.vertex_error) errs.push_back(finite_or_null(e));
  j["boundary"] = {{"vertices", verts}, {"error_estimate", errs}, {"area", finite_or_null(r.area)},
                   {"polygon_status", to_string(r.region.status())},
                   {"vertex_order", r.trace == "sweep" ? "xdot_mps, y_m: min-speed extreme, highest apexes by rising "
                                                         "speed, max-speed extreme, lowest by falling speed"
                                                       : "xdot_mps, y_m by ray angle"}};
  const BoundaryAccuracy& acc = r.accuracy;
  j["accuracy"] = {{"tol", acc.tol},
                   {"max_error_estimate", finite_or_null(acc.max_error_estimate)},
                   {"max_vertex_error", finite_or_null(acc.max_vertex_error)},
                   {"max_chord_sag", finite_or_null(acc.max_chord_sag)},
                   {"method", acc.method},
                   {"estimated", acc.estimated},
                   {"intervals_min", r.vertices.empty() ? 0 : acc.intervals_min},
                   {"intervals_max", acc.intervals_max},
                   {"refinements", acc.refinements}};
  j["center"] = {{"xdot", finite_or_null(r.center.first)}, {"y", finite_or_null(r.center.second)}};
  j["scale"] = {{"xdot", r.scale[0]}, {"y", r.scale[1]}};
  nlohmann::json solves = nlohmann::json::array();
  int failed = 0, retried = 0;
  for (const auto& s : r.solves) {
    solves.push_back(to_json(s));
    failed += s.ok ? 0 : 1;
    retried += s.attempts > 1 ? 1 : 0;
  }
  j["solves"] = solves;
  const bool any = std::any_of(r.solves.begin(), r.solves.end(), [](const BoundarySolve& s) { return s.ok; });
  j["verification"] = {{"max_apex_error", any ? finite_or_null(r.max_apex_error) : nlohmann::json(nullptr)},
                       {"max_limit_violation", any ? finite_or_null(r.max_limit_violation) : nlohmann::json(nullptr)},
                       {"accepted_solves", static_cast<int>(r.solves.size()) - failed},
                       {"failed_solves", failed},
                       {"retried_solves", retried},
                       {"failed_rays", r.failed_rays}};
  const BoundaryRefinement& f = r.refinement;
  j["refinement"] = {{"targets", f.targets},
                     {"outside_before", f.outside_before},
                     {"outside_after", f.outside_after},
                     {"max_outside_before", finite_or_null(f.max_outside_before)},
                     {"max_outside_after", finite_or_null(f.max_outside_after)},
                     {"rays", f.rays},
                     {"failed_rays", f.failed_rays},
                     {"short_rays", f.short_rays},
                     {"propagated", f.propagated},
                     {"extra_solves", f.extra_solves},
                     {"rounds", f.rounds},
                     {"budget_exhausted", f.budget_exhausted},
                     {"tol", f.tol}};
  nlohmann::json lines = nlohmann::json::array();
  for (const SpeedSlice& l : r.slices)
    lines.push_back({{"xdot", l.xdot}, {"y_min", l.ok_min ? finite_or_null(l.y_min) : nlohmann::json(nullptr)},
                     {"y_max", l.ok_max ? finite_or_null(l.y_max) : nlohmann::json(nullptr)},
                     {"probed", l.probed}, {"cuts_twice", l.gap}});
  if (r.trace == "sweep") j["sweep_lines"] = lines;
  nlohmann::json cut = nlohmann::json::array();
  for (double c : r.cut_twice_at) cut.push_back(c);
  j["sweep_check"] = {{"polygon_lines_cutting_twice_at_xdot", cut},
                      {"monotone_in_xdot", r.cut_twice_at.empty()},
                      {"probed_lines_cutting_twice",
                       std::count_if(r.slices.begin(), r.slices.end(), [](const SpeedSlice& l) { return l.gap; })}};
  j["warnings"] = r.warnings;
  j["star_shaped"] = std::none_of(r.warnings.begin(), r.warnings.end(), [](const std::string& w) {
    return w.rfind("not star-shaped", 0) == 0 || w.rfind("boundary polygon", 0) == 0 || w.rfind("the centre", 0) == 0;
  });
  j["time_s"] = finite_or_null(r.time_s);
  j["iterations"] = r.iterations;
  return j;
}

nlohmann::json to_json(const StepLengthRange& s) {
  return {{"xdot", finite_or_null(s.xdot)},     {"y", finite_or_null(s.y)},
          {"status", s.ok ? "ok" : "failed"},   {"x_min", finite_or_null(s.x_min)},
          {"x_max", finite_or_null(s.x_max)},   {"x_range", finite_or_null(s.x_max - s.x_min)},
          {"status_min", s.status_min},         {"status_max", s.status_max},
          {"apex_error", finite_or_null(s.apex_error)}};
}

}  // namespace seahop

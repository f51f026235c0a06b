// Helpers shared by the boundary tracers (solve.h).
#include "solve.h"

#include "parallel.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>

#include "seahop/models/actuator.h"
#include "seahop/models/simulator.h"
#include "seahop/ocp/switching.h"

namespace seahop::boundary_detail {

using ocp::ApexGoal;
using ocp::StanceOcp;
using ocp::StanceSolution;
using ocp::StanceTrajectory;

std::string fmt(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", v);
  return buf;
}

namespace {
// The chord b-c's length and the angles it makes with the secants a-c and b-d (the tangents at b and c).
struct ChordTurn {
  double len, t1, t2;
};
ChordTurn chord_turn(Point2 a, Point2 b, Point2 c, Point2 d) {
  auto angle = [](double ux, double uy, double vx, double vy) {
    return std::abs(std::atan2(ux * vy - uy * vx, ux * vx + uy * vy));
  };
  const double cx = c.first - b.first, cy = c.second - b.second;
  return {std::hypot(cx, cy), angle(cx, cy, c.first - a.first, c.second - a.second),
          angle(cx, cy, d.first - b.first, d.second - b.second)};
}
}  // namespace

double chord_sag(Point2 a, Point2 b, Point2 c, Point2 d) {
  const ChordTurn t = chord_turn(a, b, c, d);
  return t.len * (t.t1 + t.t2) / 8.0;
}

double chord_sag_bound(Point2 a, Point2 b, Point2 c, Point2 d) {
  const ChordTurn t = chord_turn(a, b, c, d);
  if (t.len == 0 || t.t1 == 0 || t.t2 == 0) return 0;
  // Tangents turning by a right angle or more leave the triangle open: half the chord, a semicircle's sag.
  if (t.t1 >= M_PI / 2 || t.t2 >= M_PI / 2) return t.len / 2;
  return std::min(t.len / 2, t.len / (1 / std::tan(t.t1) + 1 / std::tan(t.t2)));
}

std::vector<Guess> family_guesses(const StanceOcp& ocp, const Params& p, ocp::ActuatorLimits lim) {
  std::vector<Guess> g;
  const StanceTrajectory passive = ocp.passive_guess();
  const double Tp = passive.empty() ? 0.2 : passive.duration;
  const MotionClass mc = ocp::motion_class(lim);
  const double amp = 0.8 * std::min(p.La_max, -p.La_min);
  for (auto [f, a] : {std::pair{0.35, 1.0}, std::pair{0.1, -1.0}, std::pair{0.5, 0.5}, std::pair{0.2, -0.5}}) {
    StanceTrajectory t = ocp.guess(ActuatorProfile::step(mc, f * Tp, a * amp, p.v_max, p.a_max));
    if (!t.empty()) g.push_back({"family(t0=" + std::to_string(f) + "T,A=" + std::to_string(a * amp) + ")", t});
  }
  return g;
}

Attempted solve_with_retries(const StanceOcp& ocp, const ApexGoal& goal, const std::vector<Guess>& guesses,
                             int max_attempts, Accuracy accuracy) {
  Attempted a;
  for (const Guess& g : guesses) {
    if (a.record.attempts >= max_attempts) break;
    if (g.motion.empty()) continue;
    StanceSolution s = ocp.solve(goal, g.motion, g.warm);
    ++a.record.attempts;
    a.record.iterations += s.summary.iterations;
    a.record.time_s += s.summary.time_s;
    a.record.status = s.summary.ipopt_status;
    a.record.guess = g.name;
    const bool ok = s.ok();
    if (!ok) {
      std::string why = s.summary.ipopt_status;
      if (s.summary.success()) {
        why = "re-simulation: " + to_string(s.verification.status) + ", apex error " +
              std::to_string(s.verification.apex_error) + ", limit violation " +
              std::to_string(s.verification.violation.max());
      }
      a.record.failed_attempts.push_back(g.name + ": " + why);
    }
    if (ok || a.solution.trajectory.empty()) a.solution = std::move(s);
    if (ok) {
      a.record.ok = true;
      break;
    }
  }
  a.record.intervals = ocp.intervals();
  a.coarse_apex = a.solution.apex;
  set_outcome(a);
  if (accuracy.options) refine_attempt(ocp, goal, a, accuracy);
  return a;
}

bool awaits_refinement(const BoundarySolve& s) { return s.ok && s.refinements == 0 && std::isnan(s.error_estimate); }

void set_outcome(Attempted& a) {
  const StanceSolution& s = a.solution;
  if (!s.trajectory.empty()) {
    a.record.apex = s.apex;
    a.record.constraint_violation = s.summary.constraint_violation;
    if (s.verification.ran) {
      a.record.apex_error = s.verification.apex_error;
      a.record.limit_violation = s.verification.violation.max();
    }
  }
}

namespace {
// The vertex of an accepted starting-mesh optimum by its switching structure, if certified: its motion on
// a mesh with knots at the switches (so that the replayed cubic Hermite is the arcs' polynomials, exactly),
// its apex integrated to the integrator's accuracy, which the event-located re-simulation measures.
bool structure_vertex(const StanceOcp& ocp, const ApexGoal& goal, Attempted& a) {
  const ocp::StructureSolution st = ocp::solve_structure(ocp, goal, a.solution.trajectory);
  a.record.time_s += st.time_s;
  const ocp::SwitchingSolution& b = st.best;
  if (!b.ok || !st.certificate.ok) return false;
  const double T = b.sequence.duration();
  std::vector<double> tau{0.0};
  double t = 0;
  for (const ocp::Arc& arc : b.sequence.arcs) {
    const int pieces = std::max(1, static_cast<int>(std::ceil(arc.duration / T * ocp.intervals())));
    for (int k = 1; k <= pieces; ++k) tau.push_back((t + arc.duration * k / pieces) / T);
    t += arc.duration;
  }
  tau.back() = 1.0;
  StanceTrajectory motion = ocp.on_mesh(tau).guess(ocp::arc_profile(b.sequence, ocp.params()));
  if (motion.empty()) return false;
  a.solution.trajectory = std::move(motion);
  a.solution.apex = b.apex;
  a.solution.takeoff_vy = b.takeoff_vy;
  a.solution.verification = b.verification;
  a.record.apex = b.apex;
  a.record.apex_error = b.verification.apex_error;
  a.record.limit_violation = b.violation.max();
  a.record.error_estimate = std::max(b.verification.apex_error, 1e-12);
  a.record.intervals = a.solution.trajectory.intervals();
  a.record.refine_solves = st.candidates;
  a.record.structure = b.sequence.describe();
  return true;
}
}  // namespace

void refine_attempt(const StanceOcp& ocp, const ApexGoal& goal, Attempted& a, Accuracy accuracy) {
  if (!accuracy.options || !awaits_refinement(a.record)) return;
  const ocp::ActuatorLimits lim = ocp.options().limits;
  if (accuracy.structure && lim != ocp::ActuatorLimits::unit && structure_vertex(ocp, goal, a)) return;
  ocp::RefinedSolution f = ocp::refine_to_tolerance(ocp, goal, a.solution, *accuracy.options, accuracy.measure);
  a.record.iterations += f.iterations;
  a.record.time_s += f.time_s;
  a.record.refine_solves = f.solves;
  a.record.refinements = f.refinements;
  a.record.error_estimate = f.error_estimate;
  a.record.intervals = static_cast<int>(f.mesh.size()) - 1;
  a.record.accuracy_note = f.message;
  a.solution = std::move(f.solution);
  set_outcome(a);
}

ApexGoal extreme_goal(int i) {
  ApexGoal g;
  const double w[4][3] = {{0, -1, 0}, {0, 0, -1}, {0, 1, 0}, {0, 0, 1}};
  g.minimise = {w[i][0], w[i][1], w[i][2]};
  return g;
}

ApexGoal point_goal(double xdot, double y) {
  ApexGoal g;
  g.rows.push_back({{0, 1, 0}, xdot, xdot});
  g.rows.push_back({{0, 0, 1}, y, y});
  return g;
}


void account(BoundaryResult& r, const BoundarySolve& s) {
  r.iterations += s.iterations;
  if (s.ok) {
    r.max_apex_error = std::max(r.max_apex_error, s.apex_error);
    r.max_limit_violation = std::max(r.max_limit_violation, s.limit_violation);
  }
  r.solves.push_back(s);
}

void recount_verification(BoundaryResult& r) {
  r.max_apex_error = r.max_limit_violation = 0;
  for (const BoundarySolve& s : r.solves)
    if (s.ok) {
      r.max_apex_error = std::max(r.max_apex_error, s.apex_error);
      r.max_limit_violation = std::max(r.max_limit_violation, s.limit_violation);
    }
}

void note_unestimated(BoundaryResult& r, const BoundarySolve& s) {
  if (s.ok && !s.accuracy_note.empty())
    r.warnings.push_back(s.role + " " + std::to_string(s.index) + ": " + s.accuracy_note +
                         (std::isnan(s.error_estimate) ? " (no error estimate)" : " (error estimate " +
                                                                                      fmt(s.error_estimate) + ")"));
}

TraceStart::TraceStart(const Params& p, const BoundaryOptions& o, BoundaryResult& r) {
  r.accuracy.tol = o.accuracy.tol;
  r.accuracy.method = to_string(o.accuracy.mode);
  r.accuracy.estimated = o.accuracy.mode == ocp::MeshMode::adaptive || o.accuracy.estimate;
  r.alpha_td = o.alpha_td;
  if (std::isnan(r.alpha_td)) {
    const NeutralResult n = neutral_touchdown_angle(p, o.xdot, o.y);
    if (!n.ok) {
      r.status = BoundaryStatus::no_neutral_angle;
      r.warnings.push_back("neutral touchdown angle: " + n.message);
      return;
    }
    r.alpha_td = n.alpha_td;
  }
  ocp = std::make_unique<StanceOcp>(p, o.xdot, o.y, r.alpha_td, o.ocp);
  if (!ocp->has_touchdown()) {
    r.status = BoundaryStatus::no_touchdown;
    return;
  }
  passive = {"passive", ocp->passive_guess()};
  family = family_guesses(*ocp, p, o.ocp.limits);
  std::vector<BoundarySolve> records;
  extremes = solve_extremes(*ocp, passive, family, o.max_attempts, &o.accuracy, o.workers, &records);
  report(o.progress, "extremes", 4, 4);
  for (const BoundarySolve& rec : records) {
    account(r, rec);
    note_unestimated(r, rec);
  }
  ok = true;
}

std::vector<size_t> distinct_vertices(const std::vector<std::array<double, 3>>& apex, std::array<double, 2> scale) {
  // The region's tip at an extreme is reached by the extreme and by the ray shot at its angle (and by a
  // propagation or refinement there); their optima agree to about 1e-8, not to the last bit, and three such
  // points in a row can zig-zag, which the exact simplicity test calls a self-intersection (initial set, unit
  // limits, spring limit on: three vertices within 1e-8 made the polygon "not simple" and switched the
  // targeted refinement off). 1e-7 of the extent is far below tol and far below any vertex spacing.
  auto same = [&](size_t a, size_t b) {
    return std::hypot((apex[a][1] - apex[b][1]) / scale[0], (apex[a][2] - apex[b][2]) / scale[1]) < 1e-7;
  };
  std::vector<size_t> kept;
  for (size_t i = 0; i < apex.size(); ++i)
    if (kept.empty() || !same(kept.back(), i)) kept.push_back(i);
  if (kept.size() > 1 && same(kept.front(), kept.back())) kept.pop_back();
  return kept;
}

void set_polygon(BoundaryResult& r, const std::vector<std::array<double, 3>>& apex,
                 std::vector<StanceTrajectory> motions, const std::vector<double>& errors,
                 const std::string& not_simple_why) {
  for (size_t i : distinct_vertices(apex, r.scale)) {
    r.vertices.emplace_back(apex[i][1], apex[i][2]);
    r.ray_apex.push_back(apex[i]);
    r.vertex_error.push_back(errors[i]);
    r.accuracy.intervals_min = std::min(r.accuracy.intervals_min, motions[i].intervals());
    r.accuracy.intervals_max = std::max(r.accuracy.intervals_max, motions[i].intervals());
    r.ray_motions.push_back(std::move(motions[i]));
  }
  // The accuracy of the polygon: the largest vertex estimate (NaN when one is missing), and how far the curve
  // between two vertices may bulge beyond their chord. A user takes away the polygon (its area, its curve),
  // not only its vertices, so the polygon's estimate is the larger of the two.
  BoundaryAccuracy& acc = r.accuracy;
  acc.max_vertex_error = 0;
  for (double e : r.vertex_error)
    acc.max_vertex_error = std::isnan(e) || std::isnan(acc.max_vertex_error) ? NAN : std::max(acc.max_vertex_error, e);
  if (r.vertex_error.empty()) acc.max_vertex_error = NAN;
  const size_t n = r.vertices.size();
  acc.max_chord_sag = n >= 3 ? 0.0 : NAN;
  for (size_t i = 0; n >= 3 && i < n; ++i)
    acc.max_chord_sag = std::max(acc.max_chord_sag, chord_sag_bound(r.vertices[(i + n - 1) % n], r.vertices[i],
                                                                    r.vertices[(i + 1) % n], r.vertices[(i + 2) % n]));
  acc.max_error_estimate = std::isnan(acc.max_vertex_error) ? NAN : std::max(acc.max_vertex_error, acc.max_chord_sag);
  for (const BoundarySolve& s : r.solves) acc.refinements = std::max(acc.refinements, s.refinements);
  if (acc.estimated && !(acc.max_vertex_error <= acc.tol))
    r.warnings.push_back("accuracy: the largest vertex error estimate " + fmt(acc.max_vertex_error) +
                         " is not below tol " + fmt(acc.tol));
  if (acc.estimated && acc.max_chord_sag > acc.tol)
    r.warnings.push_back("accuracy: the polygon's largest chord sag " + fmt(acc.max_chord_sag) + " is not below tol " +
                         fmt(acc.tol) + " (the curve between vertices; more --points shrink it)");
  if (r.vertices.size() < 3) {
    r.status = BoundaryStatus::infeasible;
    r.warnings.push_back("fewer than 3 boundary points solved: no boundary polygon");
    return;
  }
  r.region = Region::from_polygon(r.vertices);
  if (r.region.status() != RegionStatus::ok) {
    r.warnings.push_back(std::string("boundary polygon: ") + to_string(r.region.status()) + ": " + not_simple_why);
    double a2 = 0;  // shoelace area of the ring as given
    for (size_t i = 0; i < r.vertices.size(); ++i) {
      const auto& [x0, y0] = r.vertices[i];
      const auto& [x1, y1] = r.vertices[(i + 1) % r.vertices.size()];
      a2 += x0 * y1 - x1 * y0;
    }
    r.area = std::abs(a2) / 2;
  } else {
    r.area = r.region.area();
  }
  r.cut_twice_at = vertical_lines_cutting_twice(r.vertices);
  if (!r.cut_twice_at.empty())
    r.warnings.push_back("sweep lines cut the boundary polygon twice at " + std::to_string(r.cut_twice_at.size()) +
                         " apex speed(s), first at xdot = " + fmt(r.cut_twice_at.front()) +
                         " m/s: the region is not monotone in apex speed, so a min/max-height sweep over the speed "
                         "would miss a piece there");
}

std::vector<Attempted> solve_extremes(const StanceOcp& ocp, const Guess& passive, const std::vector<Guess>& family,
                                      int max_attempts, const ocp::AccuracyOptions* accuracy, int workers,
                                      std::vector<BoundarySolve>* records) {
  const Accuracy acc{accuracy, ocp::ErrorMeasure::objective};
  // The four are independent (passive motion, then the family guesses): one parallel batch.
  std::vector<Guess> guesses{passive};
  guesses.insert(guesses.end(), family.begin(), family.end());
  std::vector<Results> first = run_batch(4, workers, [&](int i) {
    return Results{solve_with_retries(ocp, extreme_goal(i), guesses, max_attempts, acc)};
  });
  std::vector<Attempted> ex;
  for (int i = 0; i < 4; ++i) {
    ex.push_back(std::move(first[i][0]));
    ex.back().record.role = "extreme";
    ex.back().record.index = i;
    records->push_back(ex.back().record);
  }
  // An extreme must do at least as well as every other verified apex: where another extreme's apex beats
  // it (a local optimum, e.g. the max-speed solve stuck far inside a region whose min-height corner is
  // faster), it is re-solved from that motion, with a small barrier but without that problem's multipliers
  // (another objective). Repeated while a replacement changes something (at most 3 passes).
  for (int pass = 0; pass < 3; ++pass) {
    bool replaced = false;
    for (int i = 0; i < 4; ++i) {
      const ApexGoal g = extreme_goal(i);
      auto value = [&](const std::array<double, 3>& a) {
        return g.minimise[0] * a[0] + g.minimise[1] * a[1] + g.minimise[2] * a[2];
      };
      for (int j = 0; j < 4; ++j) {
        if (j == i || !ex[j].record.ok) continue;
        if (ex[i].record.ok && value(ex[j].solution.apex) >= value(ex[i].solution.apex) - 1e-9) continue;
        StanceTrajectory start = ex[j].solution.trajectory;
        start.duals = {};
        Attempted a = solve_with_retries(ocp, g, {{"extreme " + std::to_string(j), std::move(start), true}}, 1, acc);
        a.record.role = "extreme";
        a.record.index = i;
        records->push_back(a.record);
        if (a.record.ok && (!ex[i].record.ok || value(a.solution.apex) < value(ex[i].solution.apex))) {
          ex[i] = std::move(a);
          replaced = true;
        }
      }
    }
    if (!replaced) break;
  }
  return ex;
}

}  // namespace seahop::boundary_detail

namespace seahop {

std::vector<double> vertical_lines_cutting_twice(const std::vector<Point2>& ring) {
  std::vector<double> xs;
  for (const Point2& v : ring) xs.push_back(v.first);
  std::sort(xs.begin(), xs.end());
  xs.erase(std::unique(xs.begin(), xs.end()), xs.end());
  std::vector<double> out;
  const size_t n = ring.size();
  // Between consecutive distinct vertex speeds every vertical line meets the same edges, so one line per
  // stretch decides it; a simple polygon met by more than two edges is cut into several intervals.
  for (size_t k = 0; k + 1 < xs.size(); ++k) {
    const double c = 0.5 * (xs[k] + xs[k + 1]);
    int crossings = 0;
    for (size_t i = 0; i < n; ++i) {
      const double x0 = ring[i].first, x1 = ring[(i + 1) % n].first;
      if ((x0 < c) != (x1 < c)) ++crossings;
    }
    if (crossings > 2) out.push_back(c);
  }
  return out;
}

}  // namespace seahop

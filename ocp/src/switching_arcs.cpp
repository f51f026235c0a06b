// Arc sequences: their exact actuator motion, and the reader that finds the sequence in a solved
// collocation motion.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "seahop/ocp/switching.h"

namespace seahop::ocp {

std::string to_string(ArcKind k) {
  switch (k) {
    case ArcKind::bang: return "bang";
    case ArcKind::cruise: return "cruise";
    case ArcKind::rest: return "rest";
  }
  return "?";
}

double ArcSequence::duration() const {
  double T = 0;
  for (const Arc& a : arcs) T += a.duration;
  return T;
}

std::vector<double> ArcSequence::switch_times() const {
  std::vector<double> t;
  double s = 0;
  for (size_t i = 0; i + 1 < arcs.size(); ++i) t.push_back(s += arcs[i].duration);
  return t;
}

std::string ArcSequence::describe() const {
  std::string out;
  for (const Arc& a : arcs) {
    char buf[64];
    std::snprintf(buf, sizeof buf, "%s%s%s %.6g", out.empty() ? "" : ", ", to_string(a.kind).c_str(),
                  a.sign > 0 ? "+" : "-", a.duration);
    out += buf;
  }
  if (end_at_limit != 0) out += end_at_limit > 0 ? ", ending at La_max" : ", ending at La_min";
  return out;
}

ActuatorProfile arc_profile(const ArcSequence& s, const Params& p) {
  // The state (L_a, L_a') carried from arc to arc, each arc one polynomial in its local time: under
  // accelerated limits L_a'' is the arc's level (L_a' continuous); under ramp limits L_a' is (L_a
  // continuous, kinked at the switches). The last arc's polynomial extends past T, so that a stance that the
  // simulator ends a hair after T sees the same arc.
  const bool accel = s.limits == ActuatorLimits::accel;
  std::vector<double> knots;
  std::vector<std::array<double, 4>> coeffs;
  double La = 0, v = 0, t = 0;
  for (const Arc& a : s.arcs) {
    if (!(a.duration > 0)) continue;
    double u = 0;
    if (accel) {
      if (a.kind == ArcKind::bang) u = a.sign * p.a_max;
    } else {
      v = a.kind == ArcKind::bang ? a.sign * p.v_max : 0.0;
    }
    knots.push_back(t);
    coeffs.push_back({La, v, 0.5 * u, 0});
    La += a.duration * (v + 0.5 * u * a.duration);
    v += u * a.duration;
    t += a.duration;
  }
  if (knots.empty()) return ActuatorProfile::none();
  return ActuatorProfile::piecewise(knots, coeffs);
}

namespace {

// The level a sample of a motion sits at, or none (inside a smeared switch). Ordered so that a cruise or a
// rest (the state-constrained arcs) wins over the bang it follows: there L_a'' is 0, not +-a_max.
struct Level {
  bool known = false;
  ArcKind kind = ArcKind::bang;
  int sign = 1;
  bool operator==(const Level& o) const { return known == o.known && kind == o.kind && sign == o.sign; }
};

Level classify(double La, double v, double acc, const Params& p, ActuatorLimits limits) {
  const double v_tol = 0.02 * p.v_max, x_tol = 0.01 * (p.La_max - p.La_min);
  const bool accel = limits == ActuatorLimits::accel;
  const bool quiet = !accel || std::abs(acc) < 0.5 * p.a_max;
  if (quiet && std::abs(v) < v_tol) {
    if (La > p.La_max - x_tol) return {true, ArcKind::rest, 1};
    if (La < p.La_min + x_tol) return {true, ArcKind::rest, -1};
  }
  if (std::abs(v) > p.v_max - v_tol && quiet) return {true, accel ? ArcKind::cruise : ArcKind::bang, v > 0 ? 1 : -1};
  if (accel && std::abs(acc) > 0.5 * p.a_max) return {true, ArcKind::bang, acc > 0 ? 1 : -1};
  return {};
}

}  // namespace

ArcReading read_arcs(const StanceTrajectory& tr, const Params& p) {
  ArcReading r;
  r.sequence.limits = tr.limits;
  if (tr.empty() || tr.limits == ActuatorLimits::unit) {
    r.message = tr.empty() ? "no motion" : "unit limits have no arc representation here";
    return r;
  }
  const ActuatorProfile La = actuator_profile(tr);
  // Runs of one level: [first, last] sample time. Samples at 8 points per interval (its interior), so that
  // a switch smeared over one interval leaves a few unknown samples between two runs.
  struct Run {
    Level level;
    double first, last;
    int samples;
  };
  std::vector<Run> runs;
  const int per = 8;
  for (int k = 0; k < tr.intervals(); ++k)
    for (int j = 0; j < per; ++j) {
      const double t = tr.time(k) + (j + 0.5) / per * tr.step(k);
      const Level l = classify(La.position(t), La.velocity(t), La.acceleration(t), p, tr.limits);
      if (!l.known) continue;
      if (!runs.empty() && runs.back().level == l) {
        runs.back().last = t;
        ++runs.back().samples;
      } else {
        runs.push_back({l, t, t, 1});
      }
    }
  // A level seen at one sample only is a switch passing through it (a bang reaching v_max and turning back
  // at once reads "cruise" at its peak), not an arc; runs it separated merge.
  std::vector<Run> kept;
  for (const Run& run : runs) {
    if (run.samples < 2) continue;
    if (!kept.empty() && kept.back().level == run.level) {
      kept.back().last = run.last;
      kept.back().samples += run.samples;
    } else {
      kept.push_back(run);
    }
  }
  // The take-off knot: a switch inside the last interval leaves the last level at T alone (its samples
  // sit on the way there), so the state at T counts as a run of its own.
  const Level end = classify(tr.z.back()[4], tr.z.back()[5], tr.u.back()[1], p, tr.limits);
  if (end.known && !kept.empty() && !(kept.back().level == end)) kept.push_back({end, tr.duration, tr.duration, 1});
  if (kept.empty()) {
    r.message = "no arc at a limit level (the motion is nowhere bang-bang)";
    return r;
  }
  double t = 0;
  for (size_t i = 0; i < kept.size(); ++i) {
    const double end = i + 1 < kept.size() ? 0.5 * (kept[i].last + kept[i + 1].first) : tr.duration;
    r.sequence.arcs.push_back({kept[i].level.kind, kept[i].level.sign, end - t});
    t = end;
  }
  const double La_T = tr.z.back()[4], x_tol = 1e-6 * (p.La_max - p.La_min);
  if (La_T > p.La_max - x_tol) r.sequence.end_at_limit = 1;
  if (La_T < p.La_min + x_tol) r.sequence.end_at_limit = -1;
  const Arc& last = r.sequence.arcs.back();
  if (last.kind == ArcKind::rest && last.sign == r.sequence.end_at_limit) r.sequence.end_at_limit = 0;  // implied
  r.ok = true;
  return r;
}

}  // namespace seahop::ocp

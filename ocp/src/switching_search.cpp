// The structure vertex from a coarse collocation optimum: the read arc sequence and the variants a coarse
// mesh hides, each optimised, the best accepted one kept.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <deque>

#include "seahop/ocp/switching.h"

namespace seahop::ocp {
namespace {

double objective(const ApexGoal& g, const std::array<double, 3>& apex) {
  return g.minimise[0] * apex[0] + g.minimise[1] * apex[1] + g.minimise[2] * apex[2];
}

// The read sequence with a rest on its final travel limit appended, taking a quarter of the last arc (at
// most 5 ms): under ramp limits the new set's max-speed optimum reaches La_max 1.2 ms before take-off and
// rests there, which 32 intervals of 8 ms show only as "ends at La_max".
ArcSequence with_final_rest(const ArcSequence& s) {
  ArcSequence r = s;
  Arc& last = r.arcs.back();
  const double d = std::min(0.25 * last.duration, 5e-3);
  last.duration -= d;
  r.arcs.push_back({ArcKind::rest, s.end_at_limit, d});
  r.end_at_limit = 0;
  return r;
}

// A solve whose motion breaks a limit at the end of an arc lacks the arc that would hold it there: under
// accelerated limits a bang past v_max needs a cruise after it, under ramp limits a ramp past a travel limit
// a rest after it (both shorter than a coarse interval: the initial set's ray at 3.5 rad, accelerated
// limits, cruises for 0.14 ms). The new arc takes 1 ms of the one before it.
bool with_limit_arc(const SwitchingSolution& s, const Params& p, ArcSequence* out) {
  const ArcSequence& q = s.sequence;
  const bool accel = q.limits == ActuatorLimits::accel;
  double La = 0, v = 0;
  for (size_t i = 0; i < q.arcs.size(); ++i) {
    const Arc& a = q.arcs[i];
    const double u = accel && a.kind == ArcKind::bang ? a.sign * p.a_max : 0.0;
    if (!accel) v = a.kind == ArcKind::bang ? a.sign * p.v_max : 0.0;
    La += a.duration * (v + 0.5 * u * a.duration);
    v += u * a.duration;
    if (a.kind != ArcKind::bang) continue;
    Arc added;
    if (accel && std::abs(v) > p.v_max)
      added = {ArcKind::cruise, v > 0 ? 1 : -1, 0};
    else if (!accel && (La > p.La_max || La < p.La_min))
      added = {ArcKind::rest, La > 0 ? 1 : -1, 0};
    else
      continue;
    *out = q;
    added.duration = std::min(1e-3, 0.5 * a.duration);
    out->arcs[i].duration -= added.duration;
    out->arcs.insert(out->arcs.begin() + i + 1, added);
    return true;
  }
  return false;
}

// The arc that a solve shrank below min_arc (-1: none).
int shrunk_arc(const SwitchingSolution& s, const SwitchingOptions& o) {
  for (size_t i = 0; i < s.sequence.arcs.size(); ++i)
    if (s.sequence.arcs[i].duration < o.min_arc) return static_cast<int>(i);
  return -1;
}


// Where a certificate found the wrong sign on an arc of sign s, a pulse of the other sign there: the arcs a
// coarse mesh missed. On a bang the opposite bang over the span (at least 0.5 ms or a quarter of the arc);
// at the end of a final cruise or rest, a final bang of the other sign; inside a cruise, a dip and a return
// (bang -s, bang s). false: no such variant (the wrong sign inside a rest).
bool with_pulse(const ArcSequence& s, const Certificate& c, ArcSequence* out) {
  const size_t i = static_cast<size_t>(c.wrong_arc);
  double t_i = 0;
  for (size_t k = 0; k < i; ++k) t_i += s.arcs[k].duration;
  const Arc a = s.arcs[i];
  const double width = std::max(c.wrong_to - c.wrong_from, std::min(5e-4, 0.25 * a.duration));
  // Near take-off (within the span's own width, or 1 ms): the initial set's ray at 2 rad, accelerated
  // limits, ends with a 2.5 ms bang after its last cruise, and sigma is wrong over 2 ms up to 0.5 ms before T.
  const bool at_end = i + 1 == s.arcs.size() &&
                      t_i + a.duration - c.wrong_to < std::max(1e-3, c.wrong_to - c.wrong_from);
  double from = std::clamp(0.5 * (c.wrong_from + c.wrong_to) - t_i - 0.5 * width, 0.0, a.duration - width);
  if (at_end) from = a.duration - width;
  std::vector<Arc> pieces{{a.kind, a.sign, from}};
  if (a.kind == ArcKind::bang || at_end) {
    pieces.push_back({ArcKind::bang, -a.sign, width});
  } else if (a.kind == ArcKind::cruise) {
    pieces.push_back({ArcKind::bang, -a.sign, 0.5 * width});
    pieces.push_back({ArcKind::bang, a.sign, 0.5 * width});
  } else {
    return false;
  }
  if (!at_end) pieces.push_back({a.kind, a.sign, a.duration - from - width});
  *out = s;
  out->arcs.erase(out->arcs.begin() + i);
  std::vector<Arc> kept;
  for (const Arc& piece : pieces)
    if (piece.duration > 1e-9) kept.push_back(piece);
  out->arcs.insert(out->arcs.begin() + i, kept.begin(), kept.end());
  if (at_end) out->end_at_limit = 0;  // it leaves the limit it rested on
  return true;
}

// Candidates rank: certified, then accepted, then by objective.
int rank(const SwitchingSolution& s, const Certificate& c) { return s.ok ? (c.ok ? 2 : 1) : 0; }

}  // namespace

StructureSolution solve_structure(const StanceOcp& ocp, const ApexGoal& goal, const StanceTrajectory& coarse,
                                  const SwitchingOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  StructureSolution out;
  const ArcReading reading = read_arcs(coarse, ocp.params());
  if (!reading.ok) {
    out.best.message = "reading the arcs: " + reading.message;
    return out;
  }
  std::deque<ArcSequence> todo{reading.sequence};
  const ArcSequence& read = reading.sequence;
  if (read.end_at_limit != 0 && !(read.arcs.back().kind == ArcKind::rest && read.arcs.back().sign == read.end_at_limit))
    todo.push_back(with_final_rest(read));
  bool have = false;
  while (!todo.empty() && out.candidates < 8 && !(have && out.certificate.ok)) {
    const ArcSequence seq = todo.front();
    todo.pop_front();
    // A variant starts farther from its optimum than the read sequence; one that does not converge in a
    // dozen Newton steps is the wrong structure, not a slow one.
    SwitchingOptions vo = o;
    if (out.candidates > 0) vo.max_iterations = std::min(o.max_iterations, 12);
    SwitchingSolution s = solve_switching(ocp, goal, seq, vo);
    ++out.candidates;
    Certificate c;
    if (s.ok) c = certify(ocp, goal, s, 1e-6, o);
    ArcSequence held;
    if (s.ok && !c.ok && c.wrong_arc >= 0 && with_pulse(s.sequence, c, &held)) todo.push_front(held);
    if (!s.ok && s.violation.max() > 1e-12 && with_limit_arc(s, ocp.params(), &held)) todo.push_back(held);
    const int gone = s.ok ? -1 : shrunk_arc(s, o);
    if (gone >= 0 && s.sequence.arcs.size() > 1) {  // again without it, from the durations reached
      ArcSequence fewer = s.sequence;
      fewer.arcs.erase(fewer.arcs.begin() + gone);
      todo.push_back(fewer);
    }
    const int r = rank(s, c), r_best = rank(out.best, out.certificate);
    if (!have || r > r_best || (r == r_best && r > 0 && objective(goal, s.apex) < objective(goal, out.best.apex))) {
      out.best = std::move(s);
      out.certificate = std::move(c);
      have = true;
    }
  }
  out.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace seahop::ocp

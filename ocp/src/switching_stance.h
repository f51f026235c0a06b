#pragma once
// The stance under an arc sequence as a function of the arc durations, templated on the scalar so that one
// pass with nested ceres::Jet gives values, gradients and Hessians (switching_solve.cpp).
//
// The body is integrated in the Cartesian form of dynamics.h (no trigonometry per stage) by classical RK4
// with a fixed number of steps per arc, each of length duration / steps: L_a(t) is one polynomial per arc,
// smooth inside it, so RK4 keeps its 4th order (a step never straddles a switch), and the step count being
// fixed makes the discrete stance a smooth function of the durations (its derivatives are exact derivatives
// of what is integrated).
#include <cmath>
#include <vector>

#include <Eigen/Core>

#include "seahop/models/dynamics.h"
#include "seahop/ocp/autodiff_block.h"
#include "seahop/ocp/switching.h"

namespace seahop::ocp::internal {

// A constant of scalar type S (double, Jet, Jet of Jets): Jet's constructor from its value is explicit and
// does not chain;
// value(): the plain double inside one, through every level of nesting.
template <class S>
struct Constant {
  static S of(double x) { return S(x); }
  static double value(const S& x) { return x; }
};
template <class T, int N>
struct Constant<ceres::Jet<T, N>> {
  static ceres::Jet<T, N> of(double x) { return ceres::Jet<T, N>(Constant<T>::of(x)); }
  static double value(const ceres::Jet<T, N>& x) { return Constant<T>::value(x.a); }
};

template <class S>
struct ArcStanceEnd {
  Vec4<S> apex;               // [x, xdot, y, vy_TO] of the COM (takeoff_to_apex)
  S spring_gap;               // L_k(T) - L_kmax: 0 at take-off
  S spring_rate;              // L_k'(T)
  std::vector<S> junctions;   // 0 when every arc is entered at its level, and at the end's travel limit
  double min_spring = INFINITY;  // shortest L_k at the RK4 nodes [m] (values only)
};

// L_a'' of an arc under accelerated limits, and L_a' of an arc under ramp limits.
inline double arc_accel(const Arc& a, const Params& p) { return a.kind == ArcKind::bang ? a.sign * p.a_max : 0.0; }
inline double arc_rate(const Arc& a, const Params& p) { return a.kind == ArcKind::bang ? a.sign * p.v_max : 0.0; }
inline double travel_limit(int sign, const Params& p) { return sign > 0 ? p.La_max : p.La_min; }

// From the touchdown state td (polar, stance_ocp.h) with L_a(0) = L_a'(0) = 0; d[i] is arc i's duration,
// steps[i] its RK4 step count.
template <class S>
ArcStanceEnd<S> integrate_arcs(const Params& p, const Vec4<double>& td, const ArcSequence& seq, const S* d,
                               const std::vector<int>& steps) {
  using C = Constant<S>;
  const bool accel = seq.limits == ActuatorLimits::accel;
  ArcStanceEnd<S> out;
  const Vec4<double> q0 = cartesian_from_polar(td);
  Vec4<S> q;
  for (int i = 0; i < 4; ++i) q[i] = C::of(q0[i]);
  S La = C::of(0.0), v = C::of(0.0);
  for (size_t i = 0; i < seq.arcs.size(); ++i) {
    const Arc& arc = seq.arcs[i];
    // Junction conditions: a cruise is entered at its speed, a rest at its travel limit (and at rest).
    if (accel && arc.kind == ArcKind::cruise) out.junctions.push_back(v - arc.sign * p.v_max);
    if (arc.kind == ArcKind::rest) {
      out.junctions.push_back(La - travel_limit(arc.sign, p));
      if (accel) out.junctions.push_back(v);
    }
    double u = 0;  // L_a'' on the arc
    if (accel)
      u = arc_accel(arc, p);
    else
      v = C::of(arc_rate(arc, p));
    auto La_at = [&](const S& s) { return La + s * (v + (0.5 * u) * s); };
    auto rhs = [&](const Vec4<S>& x, const S& s) { return stance_rhs_cartesian<S>(x, La_at(s), p); };
    const S h = d[i] / double(steps[i]);
    const S half = 0.5 * h;
    for (int k = 0; k < steps[i]; ++k) {
      const S s = h * double(k);
      const Vec4<S> k1 = rhs(q, s);
      const Vec4<S> k2 = rhs(q + half * k1, s + half);
      const Vec4<S> k3 = rhs(q + half * k2, s + half);
      const Vec4<S> k4 = rhs(q + h * k3, s + h);
      q += (h / 6.0) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
      const double Lk = C::value(spring_length(leg_length(q), La_at(s + h), p));
      out.min_spring = std::min(out.min_spring, Lk);
    }
    La = La_at(d[i]);
    v = v + u * d[i];
  }
  if (seq.end_at_limit != 0) out.junctions.push_back(La - travel_limit(seq.end_at_limit, p));
  const Vec4<S> s = polar_from_cartesian(q);
  out.spring_gap = spring_length(s[kL], La, p) - p.Lk_max();
  out.spring_rate = s[kLdot] - v;
  out.apex = takeoff_to_apex<S>(s, p.L_f + La + p.Lk_max(), p);  // leg at take-off, docs/model.md §1
  return out;
}

}  // namespace seahop::ocp::internal

#pragma once
// Hopper B vertical 1-D dynamics (paper Sec. III-A eqs. 9-16, docs/model.md §5), written once and templated on
// the scalar.
//
// Coordinates: L_a (ball-screw travel: frame relative to nut) and q = nut height above the ground with the
// foot on it. In stance q is the spring length L_k; once the spring reaches its stop (q = L_kmax) with the
// nut still rising, the massless foot leaves the ground and q - L_kmax is the foot height (flight). The
// frame M_T moves with L_a + q, the nut M_n with q, and the rotor/coupler/screw spin at N_bs L_a'.
//
// Lagrangian:  T = 1/2 M_T (L_a' + q')^2 + 1/2 M_n q'^2 + 1/2 N_bs^2 J L_a'^2
//              V = M_T g (L_a + q) + M_n g q + 1/2 k (L_k0 - min(q, L_kmax))^2
// gives the mass matrix [[M2, M_T], [M_T, M1]] on (L_a, q), whose determinant is M1 M2 - M_T^2. The paper's
// printed eq. (9) divides by M1 M2 + M_n^2 instead; it is kept as a named option (HopperBForm::paper_eq9)
// only to show, in a test, that it breaks the energy balance.
#include <algorithm>
#include <cmath>

#include <Eigen/Core>

#include "seahop/models/hopper_b/params.h"

namespace seahop {

enum class HopperBForm { lagrangian, paper_eq9 };

// State [L_a, q, L_a', q'].
template <class T>
using HopperBState = Eigen::Matrix<T, 4, 1>;
enum HopperBIndex { kLa = 0, kQ = 1, kLaDot = 2, kQDot = 3 };

// sign(v) with sign(0) = 0: dry friction at rest produces no force (a body at rest in equilibrium stays).
template <class T>
double friction_sign(const T& v) {
  return v > 0.0 ? 1.0 : (v < 0.0 ? -1.0 : 0.0);
}

// Viscous plus Coulomb friction force opposing velocity v (paper's B_A, B_k).
template <class T>
T friction_force(const T& v, double c, double F_c) {
  return c * v + F_c * friction_sign(v);
}

// The current the drive can deliver: the command, clipped to the drive limit and to what the supply can push
// through the winding against the back-EMF, R_m i + K_t N_bs L_a' <= eta_mc V_s (and the mirror for i < 0).
template <class T>
T drive_current(const T& i_cmd, const T& La_dot, const HopperBParams& p) {
  const T back_emf = p.K_t * p.N_bs() * La_dot;
  const T hi = (p.eta_mc * p.V_s - back_emf) / p.R_m;
  const T lo = (-p.eta_mc * p.V_s - back_emf) / p.R_m;
  T i = i_cmd;
  if (i > hi) i = hi;
  if (i < lo) i = lo;
  if (i > p.i_max) i = T(p.i_max);
  if (i < -p.i_max) i = T(-p.i_max);
  return i;
}

// Eq. (14): actuator force F_A = N_bs eta K_t i on L_a.
template <class T>
T actuator_force(const T& i, const HopperBParams& p) {
  return p.force_per_amp() * i;
}

// True while the foot is on the ground (spring off its stop, or on it and not being lifted).
template <class T>
bool in_stance(const T& q, const HopperBParams& p) {
  return q <= p.Lk_max();
}

// Spring force on the nut: k (L_k0 - q) in stance; internal (taken by the stop) in flight.
template <class T>
T spring_force_b(const T& q, const HopperBParams& p) {
  return in_stance(q, p) ? T(p.k * (p.L_k0 - q)) : T(0.0);
}

// Generalised forces (Q_a on L_a, Q_q on q), gravity included, for a drive current i.
template <class T>
Eigen::Matrix<T, 2, 1> hopper_b_forces(const HopperBState<T>& s, const T& i, const HopperBParams& p) {
  const T B_A = friction_force(s[kLaDot], p.c_a, p.F_a);
  const T B_k = in_stance(s[kQ], p) ? friction_force(s[kQDot], p.c_k, p.F_k) : T(0.0);
  Eigen::Matrix<T, 2, 1> Q;
  Q[0] = actuator_force(i, p) - B_A - p.M_T() * p.g;
  Q[1] = spring_force_b(s[kQ], p) - B_k - p.M1() * p.g;
  return Q;
}

// Accelerations [L_a'', q''] for a drive current i (already limited by drive_current).
template <class T>
Eigen::Matrix<T, 2, 1> hopper_b_accelerations(const HopperBState<T>& s, const T& i, const HopperBParams& p,
                                               HopperBForm form = HopperBForm::lagrangian) {
  const Eigen::Matrix<T, 2, 1> Q = hopper_b_forces(s, i, p);
  const double MT = p.M_T(), M1 = p.M1(), M2 = p.M2();
  Eigen::Matrix<T, 2, 1> a;
  if (form == HopperBForm::lagrangian) {
    const double det = M1 * M2 - MT * MT;  // from the Lagrangian's mass matrix
    a[0] = (M1 * Q[0] - MT * Q[1]) / det;
    a[1] = (M2 * Q[1] - MT * Q[0]) / det;
  } else {
    // Printed eq. (9), literally (its numerator equals M1 Q_a - M_T Q_q without spring friction).
    const T B_A = friction_force(s[kLaDot], p.c_a, p.F_a);
    const T spring_term = in_stance(s[kQ], p) ? T(MT * p.k * (s[kQ] - p.L_k0)) : T(0.0);
    a[0] = (spring_term + M1 * (actuator_force(i, p) - B_A)) / (M1 * M2 + p.M_n * p.M_n);
    a[1] = (Q[1] - MT * a[0]) / M1;  // eq. (10)
  }
  return a;
}

// d/dt of the state for a commanded current.
template <class T>
HopperBState<T> hopper_b_rhs(const HopperBState<T>& s, const T& i_cmd, const HopperBParams& p,
                             HopperBForm form = HopperBForm::lagrangian) {
  const T i = drive_current(i_cmd, s[kLaDot], p);
  const Eigen::Matrix<T, 2, 1> a = hopper_b_accelerations(s, i, p, form);
  HopperBState<T> d;
  d << s[kLaDot], s[kQDot], a[0], a[1];
  return d;
}

// Kinetic + potential energy (the Lagrangian's T + V), zero potential at L_a = q = 0.
template <class T>
T hopper_b_energy(const HopperBState<T>& s, const HopperBParams& p) {
  const T vf = s[kLaDot] + s[kQDot];
  const T kinetic = 0.5 * p.M_T() * vf * vf + 0.5 * p.M_n * s[kQDot] * s[kQDot] +
                    0.5 * p.J_reflected() * s[kLaDot] * s[kLaDot];
  const T q_spring = in_stance(s[kQ], p) ? s[kQ] : T(p.Lk_max());
  const T stretch = p.L_k0 - q_spring;
  const T potential = p.M_T() * p.g * (s[kLa] + s[kQ]) + p.M_n * p.g * s[kQ] + 0.5 * p.k * stretch * stretch;
  return kinetic + potential;
}

// Power balance terms: input power F_A L_a' and friction dissipation B_A L_a' + B_k q' (both >= 0 or signed).
template <class T>
Eigen::Matrix<T, 2, 1> hopper_b_power(const HopperBState<T>& s, const T& i_cmd, const HopperBParams& p) {
  const T i = drive_current(i_cmd, s[kLaDot], p);
  const T B_A = friction_force(s[kLaDot], p.c_a, p.F_a);
  const T B_k = in_stance(s[kQ], p) ? friction_force(s[kQDot], p.c_k, p.F_k) : T(0.0);
  Eigen::Matrix<T, 2, 1> w;
  w[0] = actuator_force(i, p) * s[kLaDot];
  w[1] = B_A * s[kLaDot] + B_k * s[kQDot];
  return w;
}

}  // namespace seahop

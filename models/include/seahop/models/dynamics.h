#pragma once
// The actuated lossy SLIP equations (paper eqs. 3-5, docs/model.md §1), each written once and templated on the
// scalar so the simulator (double), the collocation derivatives (ceres::Jet) and any fit use the same code.
#include <cmath>

#include <Eigen/Core>

#include "seahop/models/params.h"

namespace seahop {

template <class T>
using Vec4 = Eigen::Matrix<T, 4, 1>;

// Stance state, foot at the origin: [L, L', alpha, alpha'] (alpha CCW from +x, body at L(cos a, sin a)).
enum StanceIndex { kL = 0, kLdot = 1, kAlpha = 2, kAlphaDot = 3 };

template <class T>
T spring_length(const T& L, const T& La, const Params& p) {
  return L - p.L_f - La;  // L = L_f + L_a + L_k
}

// Spring force along the leg, pushing the body away from the foot (docs/model.md §1).
template <class T>
T spring_force(const T& Lk, const Params& p) {
  return p.k * (p.L_k0 - Lk);
}

// Eqs. (3) and (4): d/dt [L, L', alpha, alpha'] for body mass M with prescribed actuator length La.
template <class T>
Vec4<T> stance_rhs(const Vec4<T>& s, const T& La, const Params& p) {
  using std::cos;
  using std::sin;
  const T& L = s[kL];
  const T& Ld = s[kLdot];
  const T& a = s[kAlpha];
  const T& ad = s[kAlphaDot];
  Vec4<T> d;
  d[kL] = Ld;
  d[kLdot] = -p.g * sin(a) + L * ad * ad + spring_force(spring_length(L, La, p), p) / p.M;
  d[kAlpha] = ad;
  d[kAlphaDot] = (-p.g * cos(a) - 2.0 * Ld * ad) / L;
  return d;
}

// Body velocity in Cartesian coordinates from a stance state.
template <class T>
Eigen::Matrix<T, 2, 1> body_velocity(const Vec4<T>& s) {
  using std::cos;
  using std::sin;
  const T c = cos(s[kAlpha]), sn = sin(s[kAlpha]);
  return {s[kLdot] * c - s[kL] * s[kAlphaDot] * sn, s[kLdot] * sn + s[kL] * s[kAlphaDot] * c};
}

// Take-off and flight to the next apex (docs/model.md §1). The foot, `leg` = L_f + L_a + L_kmax from the body
// along the leg, is picked up inelastically: momentum is kept, so the COM moves at M/(M+m_f) times the body
// velocity. Returns [x, xdot, y, vy_TO] of the system COM: next apex position from the TD foothold, speed,
// height, and the COM's vertical take-off speed (a flight exists only when vy_TO > 0).
template <class T>
Vec4<T> takeoff_to_apex(const Vec4<T>& s, const T& leg, const Params& p) {
  using std::cos;
  using std::sin;
  const double mu = p.m_f / (p.M + p.m_f);
  const T c = cos(s[kAlpha]), sn = sin(s[kAlpha]);
  const T x_com = s[kL] * c - mu * leg * c;
  const T y_com = s[kL] * sn - mu * leg * sn;
  const Eigen::Matrix<T, 2, 1> v = (1.0 - mu) * body_velocity(s);
  Vec4<T> apex;
  apex[0] = x_com + v[0] * v[1] / p.g;
  apex[1] = v[0];
  apex[2] = y_com + v[1] * v[1] / (2.0 * p.g);
  apex[3] = v[1];
  return apex;
}

// Height of the system COM above the ground at touchdown (foot on the ground, leg L0 at alpha_td).
inline double touchdown_com_height(double alpha_td, const Params& p) {
  return p.M / (p.M + p.m_f) * p.L0 * std::sin(alpha_td);
}

}  // namespace seahop

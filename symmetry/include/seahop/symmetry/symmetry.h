#pragma once
// Enforced symmetry of the stance phase (paper Sec. II-C, docs/model.md §4).
//
// The control law prescribes the body's angular velocity as alpha' = a sin(alpha) + b (eq. 6). Eq. (3) then
// fixes the leg length as a function of the angle in closed form: with u = alpha' = a sin(alpha) + b,
// eq. (3) becomes the linear ODE dL/du + L/(2u) = -g/(2 a u^2), whose solution is
//     L(alpha) = g / (a u) + C / sqrt(|u|).
// L depends on alpha only through sin(alpha), so the stance is mirror-symmetric about alpha = 90 deg and ends
// at alpha_TO = pi - alpha_TD with L = L0. The three constants follow from the TD state (L = L0, L', alpha'):
//     a = -2 L'_TD / (L0 cos alpha_TD) - g / (L0 alpha'_TD),  b = alpha'_TD - a sin alpha_TD,
//     C = (L0 - g / (a alpha'_TD)) sqrt(|alpha'_TD|).
// The actuator length that realises the trajectory is eq. (7), the inverse of eq. (4).
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "seahop/models/dynamics.h"
#include "seahop/models/params.h"
#include "seahop/base/progress.h"
#include "seahop/plot/figure.h"

namespace seahop {

// Eq. (7): the actuator length for which eq. (4) gives the leg acceleration Lddot in stance state s. Eq. (4)
// is affine in L_a with slope k/M, so L_a is read off the one templated stance_rhs (no second copy of the
// equations): L_a = M/k (L'' - L''|_{L_a = 0}) = M/k (L'' + g sin(alpha) - L alpha'^2) + L - L_k0 - L_f.
template <class T>
T actuator_length_eq7(const Vec4<T>& s, const T& Lddot, const Params& p) {
  return (Lddot - stance_rhs<T>(s, T(0.0), p)[kLdot]) * (p.M / p.k);
}

enum class SymmetryStatus {
  ok,                 // a symmetric stance exists (feasibility is reported separately)
  no_touchdown,       // the apex is below the touchdown height
  vertical_touchdown, // cos(alpha_TD) = 0: a, b are not determined by the TD state
  wrong_direction,    // alpha' at TD points away from 90 deg: the body does not vault over the foot
  stalls,             // alpha' = a sin(alpha) + b reaches 0 before 90 deg: no vault
  leg_collapse,       // L(alpha) <= 0 somewhere in the stance
};
std::string to_string(SymmetryStatus s);

// The closed-form law for one TD state, evaluated at any stance angle.
struct SymmetricLaw {
  double a = 0, b = 0, C = 0;  // alpha' = a sin(alpha) + b [rad/s]; L = g/(a u) + C |u|^-1/2
  double alpha_td = 0, alpha_to = 0;  // [rad]; alpha_to = pi - alpha_td

  struct Eval {
    Vec4<double> s;    // [L, L', alpha, alpha']
    double Lddot;      // L'' [m/s^2]
    double alphaddot;  // alpha'' of the law [rad/s^2]
    double La, dLa;    // eq. (7) and its time derivative [m], [m/s]
    double Lk;         // spring length L - L_f - L_a [m]
  };
  Eval at(double alpha, const Params& p) const;
  // Stance time from TD to angle alpha: the integral of d(alpha)/alpha' (Gauss-Legendre, 1e-14 relative).
  double time_to(double alpha) const;
};

struct SymmetryOptions {
  double v_max = 2.0;       // actuator speed limit [m/s] for the feasibility check
  int curve_samples = 41;   // samples of L_a(t), L_a'(t), L_k(t) kept per start (equal steps in alpha)
  int dense_samples = 400;  // samples (equal steps in alpha) scanned for max |L_a'| and the ranges, then
                            // the maximum of |L_a'| is refined by golden-section search
};

// One apex start of the grid.
struct SymmetryPoint {
  SymmetryStatus status = SymmetryStatus::ok;
  double xdot = 0, y = 0;      // apex start [m/s], [m]
  SymmetricLaw law;
  Vec4<double> td_state = Vec4<double>::Zero();
  double stance_time = 0;      // [s]
  double La_jump = 0;          // L_a(0+) - 0: the instantaneous actuator jump at TD [m]
  double max_abs_dLa = 0;      // max |L_a'| over the stance after the jump [m/s]
  bool speed_ok = false;       // max_abs_dLa <= v_max: the paper's feasibility criterion (Fig. 7a)
  // Further checks against the ALSLIP limits (reported, not part of `feasible` as in the paper):
  bool travel_ok = false;      // La_min <= L_a(t) <= La_max throughout
  bool spring_ok = false;      // L_k(t) >= Lk_min throughout (no bottoming out)
  bool contact_ok = false;     // L_k(t) < L_kmax inside the stance: the spring stays off its stop, so the
                               // foot stays on the ground (with the stop of docs/model.md §1 a retracting jump
                               // at TD would lift the foot at once)
  bool feasible = false;       // status ok and speed_ok
  double La_min = 0, La_max = 0, Lk_min = 0, Lk_max = 0;  // ranges over the stance (incl. the jump) [m]
  // Curves: t [s], L_a [m], L_a' [m/s], L_k [m] at `curve_samples` angles from alpha_TD to alpha_TO.
  std::vector<double> t, La, dLa, Lk;
};

SymmetryPoint enforced_symmetry(const Params& p, double xdot, double y, double alpha_td,
                                const SymmetryOptions& opt = {});

// The grid of docs/model.md §3: n_xdot x n_y starts, xdot in [xdot_lo, xdot_hi], y in [y_lo, y_hi].
struct SymmetryGrid {
  int n_xdot = 35, n_y = 29;
  double xdot_lo = 0.5, xdot_hi = 1.2, y_lo = 0.53, y_hi = 0.70;
  double alpha_td = 100.0 * M_PI / 180.0;
  SymmetryOptions point;  // each start's law, samples and speed limit
  Progress progress;      // optional: "starts" done of the grid's
};

struct SymmetrySummary {
  std::vector<SymmetryPoint> points;  // xdot fastest-varying
  int total = 0, feasible_count = 0;
  int contact_ok_count = 0, travel_ok_count = 0, spring_ok_count = 0;  // among the feasible
  bool any_feasible = false;
  double La_min = 0, La_max = 0, Lk_min = 0, Lk_max = 0;  // over the feasible set [m]
  double La_jump_min = 0, La_jump_max = 0;                // over the feasible set [m]
};

SymmetrySummary symmetry_grid(const Params& p, const SymmetryGrid& grid = {});

// Dense samples (t_i, L_a,i, L_a',i) of the law from TD to TO (equal steps in alpha), for re-simulation as
// an ActuatorProfile::hermite. The first sample is at t = 0 with the jumped value L_a(0+).
struct SymmetrySamples {
  std::vector<double> t, La, dLa;
};
SymmetrySamples symmetry_samples(const SymmetryPoint& pt, const Params& p, int n);

// symmetry.json: the summary keys (feasible_count, total, La_min, La_max, Lk_min, Lk_max over the feasible
// set, null when it is empty), the grid, and one record per start (null for values a failed start lacks).
nlohmann::json to_json(const SymmetrySummary& s, const SymmetryGrid& grid);
// Pictures in the style of the paper: Fig. 7 (a: feasible starts, b: L_a'(t)), Fig. 8 (a: L_a(t), b: L_k(t)).
// Curves are drawn as the envelope of all feasible starts plus a few highlighted starts, with the +-v_max,
// actuator-travel and spring limits as reference lines.
std::string symmetry_fig7_svg(const SymmetrySummary& s, const SymmetryOptions& opt, const FigureOptions& fig = {});
std::string symmetry_fig8_svg(const SymmetrySummary& s, const Params& p, const FigureOptions& fig = {});

}  // namespace seahop

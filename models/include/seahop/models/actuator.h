#pragma once
// Actuator motions L_a(t) during stance (docs/model.md §2), all represented as one piecewise cubic in time so
// that the simulator treats them alike: it integrates each smooth piece separately and stops at the
// breakpoints (jumps of a unit step, kinks of a ramp, acceleration switches of an accelerated step, the
// knots of a re-simulated optimal motion) instead of stepping across them.
#include <array>
#include <string>
#include <vector>

#include "seahop/models/inline_vector.h"

namespace seahop {

enum class MotionClass { none, unit, ramp, accel };
// "none" | "unit" | "ramp" | "accel"; throws InputError otherwise.
MotionClass parse_motion_class(const std::string& name);
std::string to_string(MotionClass c);

class ActuatorProfile {
 public:
  // L_a = 0 throughout.
  static ActuatorProfile none();
  // L_a = A for t >= t0 (a jump at t0).
  static ActuatorProfile unit_step(double t0, double A);
  // From t0 at |L_a'| = v_max until L_a = A, then held.
  static ActuatorProfile ramp_step(double t0, double A, double v_max);
  // Rest to rest as fast as |L_a''| <= a_max, |L_a'| <= v_max allow (trapezoidal or triangular speed).
  static ActuatorProfile accelerated_step(double t0, double A, double v_max, double a_max);
  // One of the three step classes (or none) by name.
  static ActuatorProfile step(MotionClass c, double t0, double A, double v_max, double a_max);
  // Piecewise-cubic Hermite through (t_i, L_a,i, L_a',i), t strictly increasing from t[0] >= 0; L_a is held
  // at its first value before t[0] and at its last value after t.back(). Throws InputError on bad samples.
  static ActuatorProfile hermite(const std::vector<double>& t, const std::vector<double>& La,
                                 const std::vector<double>& dLa);
  // Piece i is coeffs[i] in local time t - knots[i] on [knots[i], knots[i+1]); the last one extends to
  // infinity. Knots strictly increasing from knots[0] = 0; L_a may jump or kink at any knot. For motions
  // built from exact arcs (a ramp's kinks, a bang-bang motion's switches) that no Hermite interpolation
  // through samples reproduces. Throws InputError on bad knots.
  static ActuatorProfile piecewise(const std::vector<double>& knots, const std::vector<std::array<double, 4>>& coeffs);

  // Right-continuous values at time t >= 0 since touchdown.
  double position(double t) const { return eval(piece_index(t), t, 0); }
  double velocity(double t) const { return eval(piece_index(t), t, 1); }
  double acceleration(double t) const { return eval(piece_index(t), t, 2); }

  // Pieces: piece i is smooth on [knot(i), knot(i+1)) (the last one extends to infinity).
  size_t piece_count() const { return knots_.size(); }
  double knot(size_t i) const { return knots_[i]; }
  size_t piece_index(double t) const;
  // Derivative `order` (0-3) of piece i at time t (also used for one-sided limits at the knots).
  double eval(size_t i, double t, int order) const { return eval_poly(coeffs_[i], t - knots_[i], order); }
  const std::array<double, 4>& coefficients(size_t i) const { return coeffs_[i]; }

  // Derivative `order` of a + b s + c s^2 + d s^3; inline because the simulator calls it in every stage.
  static double eval_poly(const std::array<double, 4>& c, double s, int order) {
    switch (order) {
      case 0: return c[0] + s * (c[1] + s * (c[2] + s * c[3]));
      case 1: return c[1] + s * (2 * c[2] + s * 3 * c[3]);
      case 2: return 2 * c[2] + 6 * c[3] * s;
      case 3: return 6 * c[3];
    }
    return 0;
  }

  // Time after which L_a is constant, and that constant.
  double end_time() const { return knots_.back(); }
  double final_value() const { return coeffs_.back()[0]; }

 private:
  // Appends the piece a + b tau + c tau^2 + d tau^3, tau = t - t_start.
  void add_piece(double t_start, std::array<double, 4> c);
  // Inline up to 8 pieces: the step classes need at most six, so building one allocates nothing.
  InlineVector<double, 8> knots_;
  InlineVector<std::array<double, 4>, 8> coeffs_;
};

}  // namespace seahop

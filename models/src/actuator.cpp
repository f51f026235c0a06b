#include "seahop/models/actuator.h"

#include <algorithm>
#include <cmath>

#include "seahop/base/errors.h"

namespace seahop {

MotionClass parse_motion_class(const std::string& name) {
  if (name == "none") return MotionClass::none;
  if (name == "unit") return MotionClass::unit;
  if (name == "ramp") return MotionClass::ramp;
  if (name == "accel") return MotionClass::accel;
  throw InputError("motion '" + name + "': expected none, unit, ramp or accel");
}

std::string to_string(MotionClass c) {
  switch (c) {
    case MotionClass::none: return "none";
    case MotionClass::unit: return "unit";
    case MotionClass::ramp: return "ramp";
    case MotionClass::accel: return "accel";
  }
  return "?";
}

void ActuatorProfile::add_piece(double t_start, std::array<double, 4> c) {
  // Zero-length pieces (t0 = 0, A = 0, ...) carry no motion: the later piece replaces them.
  if (!knots_.empty() && t_start <= knots_.back()) {
    knots_.back() = t_start;
    coeffs_.back() = c;
    return;
  }
  knots_.push_back(t_start);
  coeffs_.push_back(c);
}

size_t ActuatorProfile::piece_index(double t) const {
  // Right-continuous: t exactly at a knot belongs to the piece that starts there.
  auto it = std::upper_bound(knots_.begin(), knots_.end(), t);
  return it == knots_.begin() ? 0 : static_cast<size_t>(it - knots_.begin()) - 1;
}

ActuatorProfile ActuatorProfile::none() {
  ActuatorProfile p;
  p.add_piece(0, {0, 0, 0, 0});
  return p;
}

ActuatorProfile ActuatorProfile::unit_step(double t0, double A) {
  ActuatorProfile p = none();
  p.add_piece(std::max(t0, 0.0), {A, 0, 0, 0});
  return p;
}

ActuatorProfile ActuatorProfile::ramp_step(double t0, double A, double v_max) {
  ActuatorProfile p = none();
  t0 = std::max(t0, 0.0);
  const double v = std::copysign(v_max, A);
  p.add_piece(t0, {0, v, 0, 0});
  p.add_piece(t0 + std::fabs(A) / v_max, {A, 0, 0, 0});
  return p;
}

ActuatorProfile ActuatorProfile::accelerated_step(double t0, double A, double v_max, double a_max) {
  ActuatorProfile p = none();
  t0 = std::max(t0, 0.0);
  const double sgn = A < 0 ? -1.0 : 1.0, dist = std::fabs(A);
  // Triangular speed profile when the cruise speed is never reached.
  const bool triangular = dist < v_max * v_max / a_max;
  const double t_acc = triangular ? std::sqrt(dist / a_max) : v_max / a_max;
  const double v_peak = a_max * t_acc;
  const double d_acc = 0.5 * a_max * t_acc * t_acc;
  const double t_cruise = triangular ? 0.0 : (dist - 2 * d_acc) / v_max;
  double t = t0;
  p.add_piece(t, {0, 0, sgn * 0.5 * a_max, 0});
  t += t_acc;
  if (t_cruise > 0) {
    p.add_piece(t, {sgn * d_acc, sgn * v_peak, 0, 0});
    t += t_cruise;
  }
  p.add_piece(t, {sgn * (dist - d_acc), sgn * v_peak, -sgn * 0.5 * a_max, 0});
  t += t_acc;
  p.add_piece(t, {A, 0, 0, 0});
  return p;
}

ActuatorProfile ActuatorProfile::step(MotionClass c, double t0, double A, double v_max, double a_max) {
  switch (c) {
    case MotionClass::none: return none();
    case MotionClass::unit: return unit_step(t0, A);
    case MotionClass::ramp: return ramp_step(t0, A, v_max);
    case MotionClass::accel: return accelerated_step(t0, A, v_max, a_max);
  }
  return none();
}

ActuatorProfile ActuatorProfile::hermite(const std::vector<double>& t, const std::vector<double>& La,
                                         const std::vector<double>& dLa) {
  if (t.size() < 2 || La.size() != t.size() || dLa.size() != t.size())
    throw InputError("hermite actuator profile: expected at least 2 samples and equal lengths of t, La, dLa");
  for (size_t i = 0; i < t.size(); ++i) {
    if (!std::isfinite(t[i]) || !std::isfinite(La[i]) || !std::isfinite(dLa[i]))
      throw InputError("hermite actuator profile: sample " + std::to_string(i) + " is not finite");
    if (i == 0 ? t[0] < 0 : t[i] <= t[i - 1])
      throw InputError("hermite actuator profile: times must start at >= 0 and increase (sample " +
                       std::to_string(i) + ")");
  }
  ActuatorProfile p;
  p.add_piece(0, {La[0], 0, 0, 0});
  for (size_t i = 0; i + 1 < t.size(); ++i) {
    const double h = t[i + 1] - t[i];
    const double d = La[i + 1] - La[i];
    // Cubic Hermite basis in local time: matches value and slope at both ends.
    const double c2 = (3 * d / h - 2 * dLa[i] - dLa[i + 1]) / h;
    const double c3 = (dLa[i] + dLa[i + 1] - 2 * d / h) / (h * h);
    p.add_piece(t[i], {La[i], dLa[i], c2, c3});
  }
  p.add_piece(t.back(), {La.back(), 0, 0, 0});
  return p;
}

ActuatorProfile ActuatorProfile::piecewise(const std::vector<double>& knots,
                                           const std::vector<std::array<double, 4>>& coeffs) {
  if (knots.empty() || knots.size() != coeffs.size() || knots[0] != 0.0)
    throw InputError("piecewise actuator profile: expected knots from 0 and one polynomial per knot");
  ActuatorProfile p;
  for (size_t i = 0; i < knots.size(); ++i) {
    if (!std::isfinite(knots[i]) || (i > 0 && !(knots[i] > knots[i - 1])))
      throw InputError("piecewise actuator profile: knots must increase (knot " + std::to_string(i) + ")");
    for (double c : coeffs[i])
      if (!std::isfinite(c)) throw InputError("piecewise actuator profile: piece " + std::to_string(i) + " is not finite");
    p.knots_.push_back(knots[i]);
    p.coeffs_.push_back(coeffs[i]);
  }
  return p;
}

}  // namespace seahop

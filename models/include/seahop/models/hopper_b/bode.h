#pragma once
// Frequency response of the linearised standing Hopper B (paper Fig. 13): actuator position / current and
// body position / current. Linearised about static standing with the weight-holding current; Coulomb
// friction has no linearisation and is left out (viscous friction stays), the voltage limit is inactive for
// small signals at rest.
#include <vector>

#include <Eigen/Core>

#include "seahop/models/hopper_b/params.h"

namespace seahop {

struct HopperBLinear {
  Eigen::Matrix4d A;  // d/dt [La, q, La', q'] = A x + B i (deviations from standing)
  Eigen::Vector4d B;
};

struct BodePoint {
  double f_hz = 0;
  double actuator = 0;  // |L_a / i| [m/A]
  double body = 0;      // |(L_a + q) / i| [m/A] (frame height)
  double actuator_phase_deg = 0;  // arg(L_a / i), unwrapped along the frequencies [deg]
  double body_phase_deg = 0;      // arg((L_a + q) / i), unwrapped [deg]
};

// Jacobians of hopper_b_rhs at standing, by central differences (exact to rounding: the stance equations
// are affine in the state and the current once Coulomb friction is removed).
HopperBLinear hopper_b_linearise(const HopperBParams& p);
std::vector<BodePoint> hopper_b_bode(const HopperBParams& p, double f_min_hz, double f_max_hz, int points);
// Whether the points mean anything: "ok"; "cannot_stand" when the weight compresses the spring past its
// travel (no standing state to linearise about); "non_finite" when a magnitude is zero, NaN or infinite
// (it has no dB value).
const char* hopper_b_bode_status(const HopperBParams& p, const std::vector<BodePoint>& points);

// Closed-form landmarks of the undamped model: the resonance sqrt(k M2 / (M1 M2 - M_T^2)) and the
// actuator-position zero sqrt(k / M1) (= the passive omega_n) [rad/s].
double hopper_b_resonance(const HopperBParams& p);
double hopper_b_actuator_zero(const HopperBParams& p);

}  // namespace seahop

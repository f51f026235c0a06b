// Hopper B 1-D model: the Lagrangian equations conserve energy (the printed eq. 9 does not), standing is an
// equilibrium, the Bode magnitudes match a hand-derived transfer function, and the derived limits are what
// the drive equations say.
#include <cmath>
#include <complex>

#include <gtest/gtest.h>

#include "seahop/models/hopper_b/bode.h"
#include "seahop/models/hopper_b/dynamics.h"
#include "seahop/models/hopper_b/limits.h"
#include "seahop/models/hopper_b/step.h"
#include "seahop/models/rk4.h"

namespace {

using namespace seahop;
using Aug = Eigen::Matrix<double, 6, 1>;  // [La, q, La', q', input work, friction loss]

// Integrates the state together with the input work and friction loss, with the same RK4 steps, and
// returns E(T) - E(0) - W + D (zero for equations derived from the Lagrangian whose energy is E).
double energy_residual(const HopperBParams& p, HopperBForm form, double current, double T, double* q_max) {
  const double i_cmd = hopper_b_holding_current(p) + current;
  auto f = [&](double, const Aug& y) {
    const HopperBState<double> s = y.head<4>();
    Aug d;
    d.head<4>() = hopper_b_rhs(s, i_cmd, p, form);
    d.tail<2>() = hopper_b_power(s, i_cmd, p);
    return d;
  };
  Aug y = Aug::Zero();
  y.head<4>() = hopper_b_standing(p);
  const double E0 = hopper_b_energy(HopperBState<double>(y.head<4>()), p);
  const int n = int(std::lround(T / 1e-5));
  *q_max = y[kQ];
  for (int i = 0; i < n; ++i) {
    y = rk4_step(f, i * 1e-5, y, 1e-5);
    *q_max = std::max(*q_max, y[kQ]);
  }
  return hopper_b_energy(HopperBState<double>(y.head<4>()), p) - E0 - y[4] + y[5];
}

TEST(HopperB, LagrangianEquationsBalanceEnergyTo1e8) {
  for (double pitch : {2.0, 5.0}) {
    HopperBParams p = hopper_b_preset(pitch);
    double q_max;
    const double res = energy_residual(p, HopperBForm::lagrangian, 2.0, 0.05, &q_max);
    EXPECT_LT(q_max, p.Lk_max()) << "the check stays in stance (no stop contact)";
    EXPECT_LT(std::abs(res), 1e-8) << "pitch " << pitch << " mm";
  }
}

TEST(HopperB, PrintedEquation9BreaksTheEnergyBalance) {
  HopperBParams p = hopper_b_preset(2.0);
  double q_max;
  const double lag = energy_residual(p, HopperBForm::lagrangian, 2.0, 0.05, &q_max);
  const double printed = energy_residual(p, HopperBForm::paper_eq9, 2.0, 0.05, &q_max);
  EXPECT_GT(std::abs(printed), 1e-3);
  EXPECT_GT(std::abs(printed), 1e5 * std::abs(lag));
}

TEST(HopperB, StandingWithHoldingCurrentIsAnEquilibrium) {
  const HopperBParams p = hopper_b_preset(2.0);
  const HopperBState<double> d = hopper_b_rhs(hopper_b_standing(p), hopper_b_holding_current(p), p);
  EXPECT_NEAR(d.norm(), 0.0, 1e-12);
}

TEST(HopperB, LockedActuatorReducesToThePassiveDropEquation) {
  // With L_a held (L_a'' = 0 forced by the actuator force that achieves it), q'' must be docs/model.md §6's
  // M1 q'' = k (L_k0 - q) - c_k q' - F_k sign(q') - M1 g: check via the second row of the mass matrix.
  HopperBParams p = hopper_b_preset(5.0);
  HopperBState<double> s;
  s << 0.0, 0.12, 0.0, -0.3;
  // Current that makes L_a'' = 0: solve the affine relation a0(i) by two evaluations.
  const double a0 = hopper_b_accelerations(s, 0.0, p)[0], a1 = hopper_b_accelerations(s, 1.0, p)[0];
  const double i = -a0 / (a1 - a0);
  const auto a = hopper_b_accelerations(s, i, p);
  EXPECT_NEAR(a[0], 0.0, 1e-9);
  const double expected = (p.k * (p.L_k0 - s[kQ]) - p.c_k * s[kQDot] + p.F_k - p.M1() * p.g) / p.M1();
  EXPECT_NEAR(a[1], expected, 1e-9);
}

TEST(HopperB, BodeMatchesTheHandDerivedTransferFunction) {
  const HopperBParams p = hopper_b_preset(2.0);
  const auto pts = hopper_b_bode(p, 0.1, 100.0, 25);
  ASSERT_EQ(pts.size(), 25u);
  using C = std::complex<double>;
  for (const auto& b : pts) {
    const C s(0.0, 2 * M_PI * b.f_hz);
    // (M s^2 + C s + K) x = [F/i, 0]: M = [[M2, M_T], [M_T, M1]], C = diag(c_a, c_k), K = diag(0, k).
    const C a11 = p.M2() * s * s + p.c_a * s, a12 = p.M_T() * s * s, a22 = p.M1() * s * s + p.c_k * s + p.k;
    const C det = a11 * a22 - a12 * a12;
    const C La = a22 * p.force_per_amp() / det;
    const C body = (p.M_n * s * s + p.c_k * s + p.k) * p.force_per_amp() / det;
    EXPECT_NEAR(b.actuator / std::abs(La), 1.0, 1e-6) << b.f_hz;
    EXPECT_NEAR(b.body / std::abs(body), 1.0, 1e-6) << b.f_hz;
  }
  // The closed-form landmarks: actuator zero at the passive omega_n (~10.7 rad/s), resonance above it.
  EXPECT_NEAR(hopper_b_actuator_zero(p), 10.70, 0.05);
  EXPECT_GT(hopper_b_resonance(p), hopper_b_actuator_zero(p));
}

TEST(HopperB, LimitsAreWhereTheDriveStillDeliversFullCurrent) {
  for (double pitch : {2.0, 5.0}) {
    const HopperBParams p = hopper_b_preset(pitch);
    const HopperBLimits l = hopper_b_limits(p);
    EXPECT_NEAR(drive_current(p.i_max + 5.0, l.v_max, p), p.i_max, 1e-9);
    EXPECT_LT(drive_current(p.i_max, l.v_max + 0.01, p), p.i_max);
    EXPECT_NEAR(drive_current(1.0, l.v_no_load, p), 0.0, 1e-9);
    EXPECT_GT(l.a_max, 0.0);
    // At v_max and the stiffest spring load the actuator still gets a_max; a softer spring gives more.
    HopperBState<double> s;
    s << 0.0, p.Lk_max() - 0.01, l.v_max, 0.0;
    EXPECT_GT(hopper_b_rhs(s, p.i_max, p)[kLaDot], l.a_max);
    EXPECT_NO_THROW(validate(hopper_b_slip_params(p), "hopper-b"));
  }
  // The larger pitch trades force for speed.
  EXPECT_GT(hopper_b_limits(hopper_b_preset(5.0)).v_max, 2 * hopper_b_limits(hopper_b_preset(2.0)).v_max);
}

TEST(HopperB, CurrentStepLiftsOffBrieflyAndRespectsTheVoltageLimit) {
  // 5 mm pitch: the 2 mm screw's 0.35 m/s voltage-limited speed gives the frame too little momentum to pull
  // the spring back to its stop (see docs/hopper_b.md).
  for (double added : {0.0, 1.5}) {
    HopperBParams p = hopper_b_preset(5.0);
    p.added_mass = added;
    HopperBStepOptions o;  // 5 A for 0.2 s (Fig. 14)
    const HopperBStepResult r = hopper_b_step(p, o);
    ASSERT_EQ(r.status, HopperBStepStatus::ok);
    EXPECT_GT(r.airborne_time, 0.0);
    EXPECT_LT(r.airborne_time, 0.2);
    EXPECT_LE(r.peak_La_dot, hopper_b_limits(p).v_no_load);
    EXPECT_NEAR(r.samples.back().t, o.total_time, 1e-12);
  }
}

}  // namespace

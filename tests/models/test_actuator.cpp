// Actuator step classes obey their limits and reach their amplitude in the time kinematics predicts.
#include <gtest/gtest.h>

#include <cmath>

#include "seahop/models/actuator.h"
#include "seahop/base/errors.h"

using namespace seahop;

TEST(Actuator, UnitStepJumpsAtT0) {
  const auto p = ActuatorProfile::unit_step(0.1, 0.05);
  EXPECT_EQ(p.position(0.0999999), 0.0);
  EXPECT_EQ(p.position(0.1), 0.05);
  EXPECT_EQ(p.end_time(), 0.1);
  EXPECT_EQ(p.final_value(), 0.05);
}

TEST(Actuator, RampMovesAtVmax) {
  const auto p = ActuatorProfile::ramp_step(0.1, -0.05, 0.5);
  EXPECT_NEAR(p.velocity(0.12), -0.5, 1e-15);
  EXPECT_NEAR(p.end_time(), 0.2, 1e-15);
  EXPECT_NEAR(p.position(0.15), -0.025, 1e-15);
  EXPECT_EQ(p.position(0.3), -0.05);
}

TEST(Actuator, AcceleratedStepTrapezoidal) {
  const double v = 0.5, a = 10, A = 0.1;  // A > v^2/a = 0.025: cruise phase exists
  const auto p = ActuatorProfile::accelerated_step(0.0, A, v, a);
  const double t_total = A / v + v / a;  // classic trapezoid: distance/speed + speed/acceleration
  EXPECT_NEAR(p.end_time(), t_total, 1e-14);
  double vmax = 0, amax = 0;
  for (int i = 0; i <= 10000; ++i) {
    const double t = t_total * i / 10000.0;
    vmax = std::max(vmax, std::fabs(p.velocity(t)));
    amax = std::max(amax, std::fabs(p.acceleration(t)));
  }
  EXPECT_NEAR(vmax, v, 1e-12);
  EXPECT_NEAR(amax, a, 1e-12);
  EXPECT_NEAR(p.position(t_total), A, 1e-14);
  EXPECT_NEAR(p.velocity(t_total - 1e-12), 0.0, 1e-9);
}

TEST(Actuator, AcceleratedStepTriangular) {
  const double v = 1.5, a = 60, A = -0.02;  // |A| < v^2/a = 0.0375
  const auto p = ActuatorProfile::accelerated_step(0.05, A, v, a);
  const double t_half = std::sqrt(0.02 / a);
  EXPECT_NEAR(p.end_time(), 0.05 + 2 * t_half, 1e-14);
  EXPECT_NEAR(p.velocity(0.05 + t_half), -a * t_half, 1e-12);
  EXPECT_LT(a * t_half, v);
  EXPECT_NEAR(p.position(p.end_time()), A, 1e-15);
  // Continuous position and velocity across every knot.
  for (size_t i = 1; i < p.piece_count(); ++i) {
    EXPECT_NEAR(p.eval(i - 1, p.knot(i), 0), p.eval(i, p.knot(i), 0), 1e-15);
    EXPECT_NEAR(p.eval(i - 1, p.knot(i), 1), p.eval(i, p.knot(i), 1), 1e-12);
  }
}

TEST(Actuator, HermiteReproducesACubicExactly) {
  auto f = [](double t) { return 0.1 * t * t * t - 0.2 * t * t + 0.05 * t; };
  auto df = [](double t) { return 0.3 * t * t - 0.4 * t + 0.05; };
  std::vector<double> t{0.0, 0.3, 0.5, 1.0}, v, d;
  for (double x : t) v.push_back(f(x)), d.push_back(df(x));
  const auto p = ActuatorProfile::hermite(t, v, d);
  for (double x = 0; x <= 1.0; x += 0.01) {
    EXPECT_NEAR(p.position(x), f(x), 1e-15);
    EXPECT_NEAR(p.velocity(x), df(x), 1e-14);
  }
  EXPECT_EQ(p.position(2.0), f(1.0));
}

// Arbitrary pieces, jumps and kinks at the knots included: each piece is its polynomial in local time, the
// last one extends past its knot, and values are right-continuous.
TEST(Actuator, PiecewiseHoldsEachPieceFromItsKnot) {
  const auto p = ActuatorProfile::piecewise({0.0, 0.1, 0.25}, {{{0, -0.5, 0, 0}}, {{-0.05, 0, 0, 0}}, {{0.02, 0.5, 5, 0}}});
  EXPECT_DOUBLE_EQ(p.position(0.05), -0.025);
  EXPECT_DOUBLE_EQ(p.velocity(0.0999), -0.5);  // the kink at 0.1
  EXPECT_DOUBLE_EQ(p.velocity(0.1), 0.0);
  EXPECT_DOUBLE_EQ(p.position(0.25), 0.02);    // a jump at 0.25
  EXPECT_NEAR(p.position(0.35), 0.02 + 0.05 + 0.05, 1e-15);
  EXPECT_DOUBLE_EQ(p.acceleration(1.0), 10.0);
  EXPECT_EQ(p.piece_count(), 3u);
  EXPECT_THROW(ActuatorProfile::piecewise({0.1}, {{{0, 0, 0, 0}}}), InputError);  // must start at 0
  EXPECT_THROW(ActuatorProfile::piecewise({0.0, 0.0}, {{{0, 0, 0, 0}}, {{0, 0, 0, 0}}}), InputError);
  EXPECT_THROW(ActuatorProfile::piecewise({0.0, 0.1}, {{{0, 0, 0, 0}}}), InputError);
  EXPECT_THROW(ActuatorProfile::piecewise({0.0}, {{{0, NAN, 0, 0}}}), InputError);
}

TEST(Actuator, RejectsBadInput) {
  EXPECT_THROW(ActuatorProfile::hermite({0.0, 0.0}, {0, 0}, {0, 0}), InputError);
  EXPECT_THROW(ActuatorProfile::hermite({0.0, 1.0}, {0, NAN}, {0, 0}), InputError);
  EXPECT_THROW(ActuatorProfile::hermite({0.0}, {0}, {0}), InputError);
  EXPECT_THROW(parse_motion_class("sinus"), InputError);
}

// The simulator integrates the stance in Cartesian body coordinates; the collocation keeps the polar form.
// Both describe one motion: the right-hand sides, the touchdown and take-off maps and whole apex maps agree
// to 1e-12.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "seahop/models/dop853.h"
#include "seahop/models/roots.h"
#include "seahop/models/simulator.h"
#include "../support/angles.h"

using namespace seahop;
using seahop_test::deg;

namespace {

// Random stance states around the presets' range: L in [0.3, 0.55] m, alpha in [40, 140] deg.
std::vector<Vec4<double>> random_states(int n) {
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> L(0.3, 0.55), Ld(-2, 2), a(deg(40), deg(140)), ad(-8, 8);
  std::vector<Vec4<double>> out;
  for (int i = 0; i < n; ++i) out.push_back(Vec4<double>(L(gen), Ld(gen), a(gen), ad(gen)));
  return out;
}

}  // namespace

TEST(StanceForms, CoordinateMapsRoundTrip) {
  for (const Vec4<double>& s : random_states(200)) {
    const Vec4<double> q = cartesian_from_polar(s);
    EXPECT_NEAR(leg_length(q), s[kL], 1e-15);
    EXPECT_NEAR(leg_rate(q), s[kLdot], 1e-14);
    EXPECT_LT((polar_from_cartesian(q) - s).cwiseAbs().maxCoeff(), 1e-13);
  }
}

// The polar rhs differentiated into Cartesian accelerations by the chain rule:
// x = L cos a  =>  x'' = (L'' - L a'^2) cos a - (2 L' a' + L a'') sin a, and likewise for y.
TEST(StanceForms, RightHandSidesAgree) {
  for (const char* name : {"initial", "new", "hopper-b"}) {
    const Params p = preset(name);
    for (const Vec4<double>& s : random_states(200))
      for (double La : {-0.05, 0.0, 0.08}) {
        const Vec4<double> d = stance_rhs(s, La, p);
        const double L = s[kL], Ld = s[kLdot], a = s[kAlpha], ad = s[kAlphaDot];
        const double radial = d[kLdot] - L * ad * ad, tangential = 2 * Ld * ad + L * d[kAlphaDot];
        const Vec4<double> expect(Ld * std::cos(a) - L * ad * std::sin(a), Ld * std::sin(a) + L * ad * std::cos(a),
                                  radial * std::cos(a) - tangential * std::sin(a),
                                  radial * std::sin(a) + tangential * std::cos(a));
        const Vec4<double> got = stance_rhs_cartesian(cartesian_from_polar(s), La, p);
        const double scale = 1 + expect.cwiseAbs().maxCoeff();
        EXPECT_LT((got - expect).cwiseAbs().maxCoeff(), 1e-12 * scale) << name;
      }
  }
}

// Touchdown: the body sits L0 from the foot along alpha_TD and moves with the COM's flight velocity.
TEST(StanceForms, TouchdownMapAgrees) {
  const Params p = preset("initial");
  for (double alpha : {95.0, 100.0, 110.0})
    for (double xdot : {0.5, 1.0, 2.0}) {
      const Touchdown td = touchdown(p, xdot, 0.7, deg(alpha));
      ASSERT_TRUE(td.ok);
      const Vec4<double> q = cartesian_from_polar(td.state);
      const double vy = -std::sqrt(2 * p.g * (0.7 - touchdown_com_height(deg(alpha), p)));
      EXPECT_NEAR(q[kX], p.L0 * std::cos(deg(alpha)), 1e-15);
      EXPECT_NEAR(q[kY], p.L0 * std::sin(deg(alpha)), 1e-15);
      EXPECT_NEAR(q[kXdot], xdot, 1e-12);
      EXPECT_NEAR(q[kYdot], vy, 1e-12);
    }
}

// Take-off: the polar map (through polar_from_cartesian) against the ballistic flight of the COM computed
// from the Cartesian body state directly.
TEST(StanceForms, TakeoffMapAgrees) {
  const Params p = preset("initial");
  const double mu = p.m_f / p.total_mass();
  for (const Vec4<double>& s : random_states(200)) {
    const Vec4<double> q = cartesian_from_polar(s);
    const double leg = s[kL];
    const double x = q[kX] * (1 - mu * leg / leg_length(q)), y = q[kY] * (1 - mu * leg / leg_length(q));
    const double vx = (1 - mu) * q[kXdot], vy = (1 - mu) * q[kYdot];
    const Vec4<double> apex = takeoff_to_apex(polar_from_cartesian(q), leg, p);
    EXPECT_NEAR(apex[0], x + vx * vy / p.g, 1e-12);
    EXPECT_NEAR(apex[1], vx, 1e-12);
    EXPECT_NEAR(apex[2], y + vy * vy / (2 * p.g), 1e-12);
    EXPECT_NEAR(apex[3], vy, 1e-12);
  }
}

// Whole apex maps: the simulator (Cartesian) against the polar equations integrated here piece by piece of a
// unit step, take-off found by bisection on the dense output. Both at tolerances near round-off.
TEST(StanceForms, ApexMapsAgree) {
  for (const char* name : {"initial", "new"}) {
    const Params p = preset(name);
    for (double A : {0.0, 0.04, -0.02}) {
      const double alpha = deg(100), t0 = 0.05;
      const ActuatorProfile La = A == 0 ? ActuatorProfile::none() : ActuatorProfile::unit_step(t0, A);
      StepOptions fine;
      fine.rtol = 1e-14;
      fine.atol = 1e-16;
      const StepResult r = apex_step(p, 1.0, 0.7, alpha, La, fine);
      ASSERT_EQ(r.status, StepStatus::ok) << name << " " << A;

      OdeOptions tight;
      tight.rtol = 1e-14;
      tight.atol = 1e-16;
      Vec4<double> s = touchdown(p, 1.0, 0.7, alpha).state;
      double t_to = -1;
      Vec4<double> s_to;
      auto piece = [&](double ta, double tb, double la) {
        auto rhs = [&](double, const Vec4<double>& y) { return stance_rhs(y, la, p); };
        auto g = [&](const Vec4<double>& z) { return spring_length(z[kL], la, p) - p.Lk_max(); };
        dop853<4>(rhs, ta, s, tb, tight, [&](const auto& d) {
          s = d.y1();
          if (d.t0 == 0 || g(d.y1()) < 0 || g(d.y0()) >= 0) return false;
          t_to = brent_root([&](double t) { return g(d(t)); }, d.t0, d.t1(), g(d.y0()), g(d.y1()), 1e-15);
          s_to = d(t_to);
          return true;
        });
      };
      if (A == 0) {
        piece(0, 1.0, 0);
      } else {
        piece(0, t0, 0);
        if (t_to < 0) piece(t0, 1.0, A);
      }
      ASSERT_GT(t_to, 0) << name << " " << A;
      const Vec4<double> apex = takeoff_to_apex(s_to, s_to[kL], p);
      EXPECT_NEAR(r.stance_time, t_to, 1e-12) << name << " " << A;
      EXPECT_NEAR(r.x, apex[0], 1e-12) << name << " " << A;
      EXPECT_NEAR(r.xdot, apex[1], 1e-12) << name << " " << A;
      EXPECT_NEAR(r.y, apex[2], 1e-12) << name << " " << A;
    }
  }
}

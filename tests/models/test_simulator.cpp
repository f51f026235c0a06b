// The simulator against independent truth: conservation laws, the analytic impact losses, the mirror
// symmetry of the passive stance, tolerance convergence and a hand-split integration across a jump.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "seahop/models/ode.h"
#include "seahop/models/simulator.h"
#include "../support/angles.h"

using namespace seahop;
using seahop_test::deg;

namespace {

Params lossless() {
  Params p = preset("initial");
  p.m_f = 0;
  return p;
}

}  // namespace

TEST(Simulator, PassiveLosslessStepConservesEnergy) {
  const Params p = lossless();
  for (double alpha : {95.0, 100.0, 104.0}) {
    const StepResult r = apex_step(p, 1.0, 0.7, deg(alpha), ActuatorProfile::none());
    ASSERT_EQ(r.status, StepStatus::ok) << alpha;
    const double e_in = apex_energy(p, 1.0, 0.7), e_out = apex_energy(p, r.xdot, r.y);
    EXPECT_NEAR(e_out / e_in, 1.0, 1e-9) << alpha;
    EXPECT_DOUBLE_EQ(r.lost_touchdown, 0.0);
    EXPECT_DOUBLE_EQ(r.lost_takeoff, 0.0);
    EXPECT_NEAR(r.actuator_work, 0.0, 1e-15);
  }
}

TEST(Simulator, ImpactLossesMatchTheInelasticFormulas) {
  const Params p = preset("initial");  // m_f = 1 kg
  const double alpha = deg(101);
  const StepResult r = apex_step(p, 1.0, 0.7, alpha, ActuatorProfile::none());
  ASSERT_EQ(r.status, StepStatus::ok);
  // Touchdown: the COM falls from 0.7 m to M/(M+m_f) L0 sin(alpha); the foot's kinetic energy is lost.
  const double y_td = p.M / (p.M + p.m_f) * p.L0 * std::sin(alpha);
  const double v2_td = 1.0 + 2 * p.g * (0.7 - y_td);
  EXPECT_NEAR(r.lost_touchdown, 0.5 * p.m_f * v2_td, 1e-9 * r.lost_touchdown);
  // Take-off: picking up the resting foot keeps momentum; the loss is the reduced-mass kinetic energy.
  const auto& s = r.to_state;
  const double vx = s[kLdot] * std::cos(s[kAlpha]) - s[kL] * s[kAlphaDot] * std::sin(s[kAlpha]);
  const double vy = s[kLdot] * std::sin(s[kAlpha]) + s[kL] * s[kAlphaDot] * std::cos(s[kAlpha]);
  const double mu = p.M * p.m_f / (p.M + p.m_f);
  EXPECT_NEAR(r.lost_takeoff, 0.5 * mu * (vx * vx + vy * vy), 1e-9 * r.lost_takeoff);
  // Passive: apex energy in = apex energy out + both losses.
  EXPECT_NEAR(apex_energy(p, 1.0, 0.7) - r.lost_touchdown - r.lost_takeoff, apex_energy(p, r.xdot, r.y),
              1e-9 * apex_energy(p, 1.0, 0.7));
  // The next apex speed is the COM's horizontal take-off speed.
  EXPECT_NEAR(r.xdot, p.M / (p.M + p.m_f) * vx, 1e-12);
}

TEST(Simulator, EnergyBalanceWithActuatorWork) {
  const Params p = preset("new");
  const double alpha = deg(100);
  struct Case {
    MotionClass c;
    double t0, A;
  };
  for (const Case& k : {Case{MotionClass::unit, 0.05, 0.06}, Case{MotionClass::unit, 0.02, -0.03},
                        Case{MotionClass::ramp, 0.03, 0.08}, Case{MotionClass::ramp, 0.0, -0.05},
                        Case{MotionClass::accel, 0.04, 0.1}, Case{MotionClass::accel, 0.08, -0.02}}) {
    const auto La = ActuatorProfile::step(k.c, k.t0, k.A, p.v_max, p.a_max);
    const StepResult r = apex_step(p, 1.0, 0.7, alpha, La);
    ASSERT_EQ(r.status, StepStatus::ok) << to_string(k.c) << " " << k.t0 << " " << k.A;
    const double e_in = apex_energy(p, 1.0, 0.7);
    EXPECT_NEAR(e_in - r.lost_touchdown + r.actuator_work - r.lost_takeoff, apex_energy(p, r.xdot, r.y),
                1e-9 * e_in)
        << to_string(k.c) << " " << k.t0 << " " << k.A;
    EXPECT_GT(std::fabs(r.actuator_work), 1e-3);
  }
}

TEST(Simulator, NegativeJumpPastTheStopTakesOffAtOnceAndBalancesEnergy) {
  const Params p = preset("initial");
  // Late in stance the spring is nearly back on its stop; shortening the actuator by 8 cm pushes it past.
  const StepResult passive = apex_step(p, 1.0, 0.7, deg(100), ActuatorProfile::none());
  ASSERT_EQ(passive.status, StepStatus::ok);
  const double t0 = 0.9 * passive.stance_time;
  const StepResult r = apex_step(p, 1.0, 0.7, deg(100), ActuatorProfile::unit_step(t0, -0.08));
  ASSERT_EQ(r.status, StepStatus::ok);
  EXPECT_TRUE(r.takeoff_by_jump);
  EXPECT_DOUBLE_EQ(r.stance_time, t0);
  const double e_in = apex_energy(p, 1.0, 0.7);
  EXPECT_NEAR(e_in - r.lost_touchdown + r.actuator_work - r.lost_takeoff, apex_energy(p, r.xdot, r.y), 1e-9 * e_in);
}

TEST(Simulator, PassiveLosslessStanceIsMirrorSymmetricAtTheNeutralAngle) {
  const Params p = lossless();
  const NeutralResult n = neutral_touchdown_angle(p, 1.0, 0.7);
  ASSERT_TRUE(n.ok);
  const StepResult r = apex_step(p, 1.0, 0.7, n.alpha_td, ActuatorProfile::none());
  ASSERT_EQ(r.status, StepStatus::ok);
  EXPECT_NEAR(r.to_state[kAlpha], M_PI - n.alpha_td, 1e-8);
  EXPECT_NEAR(r.to_state[kL], p.L0, 1e-12);
  EXPECT_NEAR(r.to_state[kLdot], -r.td_state[kLdot], 1e-8);
  EXPECT_NEAR(r.to_state[kAlphaDot], r.td_state[kAlphaDot], 1e-8);
  EXPECT_NEAR(r.y, 0.7, 1e-8);
  EXPECT_NEAR(r.xdot, 1.0, 1e-9);
}

TEST(Simulator, NeutralAngleKeepsTheApexSpeed) {
  for (const char* name : {"initial", "new"}) {
    const Params p = preset(name);
    const NeutralResult n = neutral_touchdown_angle(p, 1.0, 0.7);
    ASSERT_TRUE(n.ok) << name;
    EXPECT_GT(n.alpha_td, M_PI / 2);
    const StepResult r = apex_step(p, 1.0, 0.7, n.alpha_td, ActuatorProfile::none());
    EXPECT_NEAR(r.xdot, 1.0, 1e-8) << name;
    // 1e-10 rad bracketing: a 1e-9 rad nudge already changes the speed in the right direction.
    const StepResult hi = apex_step(p, 1.0, 0.7, n.alpha_td + 1e-7, ActuatorProfile::none());
    EXPECT_LT(hi.xdot, 1.0) << name;
  }
}

TEST(Simulator, HalvingTheToleranceChangesTheApexByLessThan1e8) {
  const Params p = preset("initial");
  for (MotionClass c : {MotionClass::none, MotionClass::unit, MotionClass::ramp, MotionClass::accel}) {
    const auto La = ActuatorProfile::step(c, 0.05, 0.07, p.v_max, p.a_max);
    StepOptions a, b;
    b.rtol = a.rtol / 2;
    const StepResult ra = apex_step(p, 1.0, 0.7, deg(100), La, a), rb = apex_step(p, 1.0, 0.7, deg(100), La, b);
    ASSERT_EQ(ra.status, StepStatus::ok);
    EXPECT_LT(std::fabs(ra.x - rb.x), 1e-8) << to_string(c);
    EXPECT_LT(std::fabs(ra.xdot - rb.xdot), 1e-8) << to_string(c);
    EXPECT_LT(std::fabs(ra.y - rb.y), 1e-8) << to_string(c);
    EXPECT_LT(std::fabs(ra.stance_time - rb.stance_time), 1e-9) << to_string(c);
  }
}

// The unit step at t0 split by hand: integrate the passive segment to t0, apply the jump, integrate the
// actuated segment and find take-off by bisection on the dense output. No simulator code involved.
TEST(Simulator, UnitStepEqualsTwoSmoothSegmentsIntegratedSeparately) {
  const Params p = preset("initial");
  const double alpha = deg(100), t0 = 0.06, A = 0.05;
  const StepResult r = apex_step(p, 1.0, 0.7, alpha, ActuatorProfile::unit_step(t0, A));
  ASSERT_EQ(r.status, StepStatus::ok);

  OdeOptions tight;
  tight.rtol = 1e-12;
  tight.atol = 1e-14;
  const Touchdown td = touchdown(p, 1.0, 0.7, alpha);
  Vec4<double> s = td.state;
  dopri5<4>([&](double, const Vec4<double>& y) { return stance_rhs(y, 0.0, p); }, 0.0, td.state, t0, tight,
            [&](const DenseStep<4>& d) {
              s = d.y1();
              return false;
            });
  double t_to = 0;
  Vec4<double> s_to;
  dopri5<4>([&](double, const Vec4<double>& y) { return stance_rhs(y, A, p); }, t0, s, 1.0, tight,
            [&](const DenseStep<4>& d) {
              const Vec4<double>& y = d.y1();
              const auto g = [&](const Vec4<double>& z) { return spring_length(z[kL], A, p) - p.Lk_max(); };
              if (g(y) < 0 || g(d.y0()) >= 0) return false;
              double lo = d.t0, hi = d.t1();
              for (int i = 0; i < 100; ++i) {
                const double mid = 0.5 * (lo + hi);
                (g(d(mid)) < 0 ? lo : hi) = mid;
              }
              t_to = hi;
              s_to = d(hi);
              return true;
            });
  const Vec4<double> apex = takeoff_to_apex(s_to, p.L_f + A + p.Lk_max(), p);
  EXPECT_NEAR(r.stance_time, t_to, 1e-10);
  EXPECT_NEAR(r.x, apex[0], 1e-9);
  EXPECT_NEAR(r.xdot, apex[1], 1e-9);
  EXPECT_NEAR(r.y, apex[2], 1e-9);
}

TEST(Simulator, MinimumSpringLengthMatchesDenseTrajectory) {
  const Params p = preset("initial");
  StepOptions opt;
  opt.record_trajectory = true;
  const StepResult r = apex_step(p, 1.0, 0.7, deg(100), ActuatorProfile::accelerated_step(0.03, 0.1, p.v_max, p.a_max), opt);
  ASSERT_EQ(r.status, StepStatus::ok);
  double lo = 1e9;
  for (const auto& smp : r.trajectory) lo = std::min(lo, smp.Lk);
  EXPECT_LE(r.min_spring_length, lo + 1e-15);
  EXPECT_GT(r.min_spring_length, lo - 1e-4);  // the located minimum is between samples
  EXPECT_EQ(r.bottomed_out, r.min_spring_length < p.Lk_min);
  EXPECT_TRUE(r.bottomed_out);  // the initial set bottoms out without precompression (paper Sec. II-B)
}

TEST(SimulatorStatus, NoTouchdownWhenApexIsBelowTouchdownHeight) {
  const Params p = preset("initial");
  const StepResult r = apex_step(p, 1.0, 0.3, deg(100), ActuatorProfile::none());
  EXPECT_EQ(r.status, StepStatus::no_touchdown);
}

TEST(SimulatorStatus, FellWhenTheBodyReachesTheGround) {
  const Params p = preset("initial");
  // Foot planted far ahead and slow: the leg rotates back past the foot onto the ground.
  const StepResult r = apex_step(p, 0.2, 0.7, deg(160), ActuatorProfile::none());
  EXPECT_EQ(r.status, StepStatus::fell);
}

TEST(SimulatorStatus, StanceTimeoutWhenStanceOutlastsTmax) {
  Params p = preset("initial");
  p.t_max = 0.05;
  const StepResult r = apex_step(p, 1.0, 0.7, deg(100), ActuatorProfile::none());
  EXPECT_EQ(r.status, StepStatus::stance_timeout);
  EXPECT_DOUBLE_EQ(r.stance_time, p.t_max);
}

TEST(SimulatorStatus, NoFlightWhenTakeOffIsStillFalling) {
  const Params p = preset("initial");
  // Retracting the actuator at touchdown unloads the spring past its stop while the body still falls.
  const StepResult r = apex_step(p, 1.0, 0.7, deg(100), ActuatorProfile::unit_step(0.0, -0.05));
  EXPECT_EQ(r.status, StepStatus::no_flight);
  EXPECT_TRUE(r.takeoff_by_jump);
}

TEST(SimulatorStatus, MotionAfterTakeOffEqualsThePassiveMap) {
  const Params p = preset("initial");
  // The integration stops at the later breakpoint, which shapes the steps before it (the last ones are sized
  // to land on it) in one run and not in the other: two different step sequences, each accurate to about its
  // tolerance. Integrated at rtol 1e-12, both are accurate far below the bounds asserted here.
  StepOptions tight;
  tight.rtol = 1e-12;
  tight.atol = 1e-14;
  const StepResult passive = apex_step(p, 1.0, 0.7, deg(100), ActuatorProfile::none(), tight);
  const StepResult late = apex_step(p, 1.0, 0.7, deg(100),
                                    ActuatorProfile::accelerated_step(passive.stance_time + 0.01, 0.1, p.v_max, p.a_max),
                                    tight);
  ASSERT_EQ(late.status, StepStatus::ok);
  // The motion never acts: no work, no actuator travel at take-off, exactly.
  EXPECT_EQ(late.actuator_work, 0.0);
  EXPECT_EQ(late.La_takeoff, 0.0);
  EXPECT_NEAR(late.stance_time, passive.stance_time, 1e-13);
  EXPECT_NEAR(late.x, passive.x, 1e-11);
  EXPECT_NEAR(late.xdot, passive.xdot, 1e-11);
  EXPECT_NEAR(late.y, passive.y, 1e-11);
}

// Extreme but finite inputs end in a named status within the step budget: never a loop without end, never a
// NaN or inf under status ok. (Range checks of the command line come on top; these are the library's own.)
namespace {

struct Extreme {
  const char* what;
  double xdot, y;
  Params p;
};

std::vector<Extreme> extreme_cases() {
  const Params base = preset("initial");
  auto with = [&](double Params::*key, double v) {
    Params q = base;
    q.*key = v;
    return q;
  };
  return {{"apex height 1e308", 1, 1e308, base},   {"apex speed 1e308", 1e308, 0.7, base},
          {"apex speed 1e150", 1e150, 0.7, base},  {"k 1e308", 1, 0.7, with(&Params::k, 1e308)},
          {"k 1e30", 1, 0.7, with(&Params::k, 1e30)}, {"M 1e-300", 1, 0.7, with(&Params::M, 1e-300)},
          {"g 1e308", 1, 0.7, with(&Params::g, 1e308)}, {"t_max 1e308", 1, 0.7, with(&Params::t_max, 1e308)},
          {"g 1e-300", 1, 0.7, with(&Params::g, 1e-300)}, {"m_f 1e308", 1, 0.7, with(&Params::m_f, 1e308)}};
}

bool all_finite(const StepResult& r) {
  return std::isfinite(r.x) && std::isfinite(r.xdot) && std::isfinite(r.y) && std::isfinite(r.stance_time) &&
         std::isfinite(r.actuator_work) && std::isfinite(r.lost_takeoff) && std::isfinite(r.lost_touchdown) &&
         std::isfinite(r.min_spring_length) && r.to_state.allFinite();
}

}  // namespace

TEST(SimulatorHardening, ExtremeFiniteInputsEndWithinTheStepBudget) {
  const StepOptions opt;
  for (const Extreme& c : extreme_cases())
    for (const ActuatorProfile& La : {ActuatorProfile::none(), ActuatorProfile::accelerated_step(0.05, 0.08, 0.5, 10)}) {
      const StepResult r = apex_step(c.p, c.xdot, c.y, deg(100), La, opt);
      EXPECT_LE(r.integrator_steps, opt.max_steps) << c.what;
      // Each step attempt costs at most 12 evaluations, plus 4 per piece (start, first step, extension).
      EXPECT_LE(r.rhs_evaluations, 12 * r.integrator_steps + 4 * 8) << c.what;
      if (r.status == StepStatus::ok) {
        EXPECT_TRUE(all_finite(r)) << c.what;
      }
    }
}

TEST(SimulatorHardening, OverflowingInputsAreIntegrationFailed) {
  for (const Extreme& c : extreme_cases()) {
    const std::string what = c.what;
    if (what.find("1e-300") != std::string::npos && what[0] == 'g') continue;  // tiny g: a long, finite flight
    if (what.find("t_max") == 0 || what.find("m_f") == 0) continue;           // legal, if odd, outcomes
    const StepResult r = apex_step(c.p, c.xdot, c.y, deg(100), ActuatorProfile::accelerated_step(0.05, 0.08, 0.5, 10));
    EXPECT_EQ(r.status, StepStatus::integration_failed) << c.what;
    EXPECT_EQ(to_string(r.status), "integration_failed");
  }
}

TEST(SimulatorHardening, TheStepBudgetIsHonoured) {
  const Params p = preset("initial");
  StepOptions opt;
  opt.max_steps = 5;  // a normal map takes about 14
  const StepResult r = apex_step(p, 1.0, 0.7, deg(100), ActuatorProfile::accelerated_step(0.05, 0.08, 0.5, 10), opt);
  EXPECT_EQ(r.status, StepStatus::integration_failed);
  EXPECT_EQ(r.integrator_steps, 5);
  // The same map with the default budget is ok and well inside it.
  const StepResult ok = apex_step(p, 1.0, 0.7, deg(100), ActuatorProfile::accelerated_step(0.05, 0.08, 0.5, 10));
  ASSERT_EQ(ok.status, StepStatus::ok);
  EXPECT_LT(ok.integrator_steps, 40);
  EXPECT_TRUE(all_finite(ok));
}

// The accuracy behind the default tolerance: the next apex within 1e-9 of a 1e-13 reference, for each
// motion class of the test suite.
TEST(Simulator, DefaultToleranceReachesTheNextApexTo1e9) {
  for (const char* name : {"initial", "new"}) {
    const Params p = preset(name);
    for (MotionClass c : {MotionClass::none, MotionClass::unit, MotionClass::ramp, MotionClass::accel})
      for (double A : {0.08, -0.03}) {
        const auto La = ActuatorProfile::step(c, 0.05, A, p.v_max, p.a_max);
        StepOptions ref;
        ref.rtol = 1e-13;
        ref.atol = 1e-15;
        const StepResult a = apex_step(p, 1.0, 0.7, deg(100), La), b = apex_step(p, 1.0, 0.7, deg(100), La, ref);
        ASSERT_EQ(a.status, b.status) << name << " " << to_string(c) << " " << A;
        if (a.status != StepStatus::ok) continue;
        EXPECT_LT(std::fabs(a.x - b.x), 1e-9) << name << " " << to_string(c) << " " << A;
        EXPECT_LT(std::fabs(a.xdot - b.xdot), 1e-9) << name << " " << to_string(c) << " " << A;
        EXPECT_LT(std::fabs(a.y - b.y), 1e-9) << name << " " << to_string(c) << " " << A;
        EXPECT_LT(std::fabs(a.stance_time - b.stance_time), 1e-11) << name << " " << to_string(c) << " " << A;
      }
  }
}

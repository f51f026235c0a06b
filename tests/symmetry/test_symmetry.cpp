// Enforced symmetry (Sec. II-C): the closed-form law against eqs. (3)-(4) as the simulator codes them, and
// the law's L_a(t) re-simulated by the event-located ALSLIP simulator.
#include <cmath>

#include <gtest/gtest.h>

#include "seahop/models/simulator.h"
#include "seahop/symmetry/symmetry.h"

namespace seahop {
namespace {

const double kAlphaTd = 100.0 * M_PI / 180.0;

TEST(Symmetry, Eq7MatchesThePrintedFormula) {
  const Params p = preset("symmetry");
  for (double L : {0.35, 0.42, 0.5})
    for (double al : {1.4, 1.6, 1.75})
      for (double ad : {-2.0, -0.7})
        for (double Ldd : {-20.0, 3.0, 15.0}) {
          Vec4<double> s(L, 0.3, al, ad);
          // Eq. (7) of the paper, typed in from the text.
          const double printed = p.M / p.k * (Ldd + p.g * std::sin(al) - L * ad * ad) + L - p.L_k0 - p.L_f;
          EXPECT_NEAR(actuator_length_eq7(s, Ldd, p), printed, 1e-14);
        }
}

TEST(Symmetry, LawSatisfiesEq3AndEq4AndTheTouchdownState) {
  const Params p = preset("symmetry");
  const SymmetryPoint pt = enforced_symmetry(p, 1.0, 0.6, kAlphaTd);
  ASSERT_EQ(pt.status, SymmetryStatus::ok);
  const Touchdown td = touchdown(p, 1.0, 0.6, kAlphaTd);
  const auto e0 = pt.law.at(kAlphaTd, p);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(e0.s[i], td.state[i], 1e-12) << i;
  for (double al = pt.law.alpha_to; al <= kAlphaTd; al += 0.01) {
    const auto e = pt.law.at(al, p);
    EXPECT_NEAR(e.s[kAlphaDot], pt.law.a * std::sin(al) + pt.law.b, 1e-12);  // eq. (6)
    const Vec4<double> d = stance_rhs(e.s, e.La, p);
    EXPECT_NEAR(d[kAlphaDot], e.alphaddot, 1e-10);  // eq. (3) holds along the law
    EXPECT_NEAR(d[kLdot], e.Lddot, 1e-9);           // eq. (4) with L_a from eq. (7)
  }
  // Mirror: the TO state is the TD state with L' reversed.
  const auto e1 = pt.law.at(pt.law.alpha_to, p);
  EXPECT_NEAR(e1.s[kL], p.L0, 1e-12);
  EXPECT_NEAR(e1.s[kLdot], -td.state[kLdot], 1e-12);
  EXPECT_NEAR(e1.s[kAlphaDot], td.state[kAlphaDot], 1e-12);
  EXPECT_NEAR(e1.La, pt.La_jump, 1e-12);
}

TEST(Symmetry, ActuatorSpeedIsTheTimeDerivativeOfTheActuatorLength) {
  const Params p = preset("symmetry");
  const SymmetryPoint pt = enforced_symmetry(p, 0.9, 0.57, kAlphaTd);
  ASSERT_EQ(pt.status, SymmetryStatus::ok);
  for (double al : {1.72, 1.6, 1.45}) {
    const double h = 1e-5;
    const double dt = pt.law.time_to(al - h) - pt.law.time_to(al + h);
    const double fd = (pt.law.at(al - h, p).La - pt.law.at(al + h, p).La) / dt;
    EXPECT_NEAR(pt.law.at(al, p).dLa, fd, 1e-6);
  }
  EXPECT_NEAR(pt.stance_time, pt.law.time_to(pt.law.alpha_to), 1e-12);
  double sampled = 0;
  for (double v : pt.dLa) sampled = std::max(sampled, std::fabs(v));
  EXPECT_GE(pt.max_abs_dLa, sampled - 1e-15);
}

// L_a(t) of the law as a Hermite profile through dense samples, fed to the simulator with m_f = 0. The TD
// jump is the profile's first value (sample at t = 0 with L_a(0+)); the simulator treats it as an actuator
// jump at TD. The law ends at alpha_TO with L = L0 but L_a = L_a(0+) > 0, i.e. the spring still compressed:
// the mirror of the TD jump is a retraction to 0 at TO, represented by one extra sample 1e-9 s later (the
// profile class has no jumps after t = 0), which puts the spring on its stop and takes off.
TEST(Symmetry, SimulatorReproducesTheSymmetricStance) {
  const Params p = preset("symmetry");
  ASSERT_EQ(p.m_f, 0.0);
  for (auto [xd, y] : {std::pair{1.0, 0.6}, std::pair{1.2, 0.55}, std::pair{0.8, 0.58}}) {
    const SymmetryPoint pt = enforced_symmetry(p, xd, y, kAlphaTd);
    ASSERT_EQ(pt.status, SymmetryStatus::ok);
    ASSERT_TRUE(pt.contact_ok);
    ASSERT_GT(pt.La_jump, 0);
    SymmetrySamples s = symmetry_samples(pt, p, 400);
    ASSERT_EQ(s.t.front(), 0.0);
    const double T = s.t.back();
    s.t.push_back(T + 1e-9);
    s.La.push_back(0.0);
    s.dLa.push_back(0.0);
    const StepResult r = apex_step(p, xd, y, kAlphaTd, ActuatorProfile::hermite(s.t, s.La, s.dLa));
    ASSERT_EQ(r.status, StepStatus::ok);
    EXPECT_FALSE(r.takeoff_by_jump);
    EXPECT_NEAR(r.stance_time, T, 1e-6);
    EXPECT_NEAR(r.to_state[kAlpha], M_PI - kAlphaTd, 1e-6);
    EXPECT_NEAR(r.to_state[kL], r.td_state[kL], 1e-6);
    EXPECT_NEAR(r.to_state[kLdot], -r.td_state[kLdot], 1e-6);
    EXPECT_NEAR(r.to_state[kAlphaDot], r.td_state[kAlphaDot], 1e-6);
    // Mirrored take-off with no foot mass: the next apex is the start apex.
    EXPECT_NEAR(r.xdot, xd, 1e-6);
    EXPECT_NEAR(r.y, y, 1e-6);
    EXPECT_NEAR(r.min_spring_length, pt.Lk_min, 1e-6);
  }
}

// A retracting jump at TD puts the spring past its stop at once: the simulator takes off by the jump, which
// is what contact_ok = false says.
TEST(Symmetry, RetractingJumpLosesContactInTheSimulatorToo) {
  const Params p = preset("symmetry");
  const SymmetryPoint pt = enforced_symmetry(p, 0.5, 0.53, kAlphaTd);
  ASSERT_EQ(pt.status, SymmetryStatus::ok);
  EXPECT_LT(pt.La_jump, 0);
  EXPECT_FALSE(pt.contact_ok);
  const SymmetrySamples s = symmetry_samples(pt, p, 100);
  const StepResult r = apex_step(p, 0.5, 0.53, kAlphaTd, ActuatorProfile::hermite(s.t, s.La, s.dLa));
  EXPECT_TRUE(r.takeoff_by_jump);
  EXPECT_EQ(r.stance_time, 0.0);
}

TEST(Symmetry, FailuresAreStatuses) {
  const Params p = preset("symmetry");
  EXPECT_EQ(enforced_symmetry(p, 1.0, 0.3, kAlphaTd).status, SymmetryStatus::no_touchdown);
  EXPECT_EQ(enforced_symmetry(p, 1.0, 0.6, M_PI / 2).status, SymmetryStatus::vertical_touchdown);
  EXPECT_EQ(enforced_symmetry(p, -1.0, 0.6, kAlphaTd).status, SymmetryStatus::wrong_direction);
  // Very slow and high: the steep fall turns the leg backwards at TD (alpha' > 0 at alpha_TD = 100 deg).
  EXPECT_EQ(enforced_symmetry(p, 0.2, 0.7, kAlphaTd).status, SymmetryStatus::wrong_direction);
  // Slow and high: the law's alpha' reaches zero or the leg length goes through zero before 90 deg.
  const auto slow = enforced_symmetry(p, 0.5, 0.7, kAlphaTd);
  EXPECT_TRUE(slow.status == SymmetryStatus::stalls || slow.status == SymmetryStatus::leg_collapse)
      << to_string(slow.status);
  EXPECT_FALSE(slow.feasible);
}

TEST(Symmetry, GridSummaryIsTheFeasibleSetsRange) {
  const Params p = preset("symmetry");
  SymmetryGrid g;
  g.n_xdot = 6;
  g.n_y = 5;
  g.point.v_max = 2.0;
  const SymmetrySummary s = symmetry_grid(p, g);
  ASSERT_EQ(s.total, 30);
  int feasible = 0;
  double la_min = 1e9, la_max = -1e9;
  for (const auto& pt : s.points) {
    EXPECT_EQ(pt.feasible, pt.status == SymmetryStatus::ok && pt.max_abs_dLa <= 2.0);
    if (!pt.feasible) continue;
    ++feasible;
    for (double v : pt.La) {
      EXPECT_GE(v, pt.La_min - 1e-15);
      EXPECT_LE(v, pt.La_max + 1e-15);
    }
    la_min = std::min(la_min, pt.La_min);
    la_max = std::max(la_max, pt.La_max);
  }
  EXPECT_EQ(s.feasible_count, feasible);
  EXPECT_GT(feasible, 0);
  EXPECT_LT(feasible, 30);
  EXPECT_EQ(s.La_min, la_min);
  EXPECT_EQ(s.La_max, la_max);
}

}  // namespace
}  // namespace seahop

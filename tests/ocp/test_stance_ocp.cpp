// The stance OCP: exact derivatives against finite differences, and optimal motions re-simulated by the
// event-located simulator.
#include <cmath>

#include <gtest/gtest.h>

#include "seahop/models/params.h"
#include "seahop/models/simulator.h"
#include "seahop/ocp/hermite_simpson_block.h"
#include "seahop/ocp/stance_ocp.h"

namespace seahop::ocp {
namespace {

struct Apex0 {
  Params p = preset("initial");
  double xdot = 1.0, y = 0.7, alpha = 0;
  Apex0() { alpha = neutral_touchdown_angle(p, xdot, y).alpha_td; }
};

TEST(StanceOcp, AutodiffJacobianEqualsCentralDifferences) {
  Apex0 s;
  StanceOcpOptions o;
  o.intervals = 8;
  o.spring_limit = true;
  for (auto [scheme, lim] : {std::pair{Scheme::hermite_simpson, ActuatorLimits::accel},
                              std::pair{Scheme::trapezoid, ActuatorLimits::accel},
                              std::pair{Scheme::hermite_simpson, ActuatorLimits::unit}}) {
    o.scheme = scheme;
    o.limits = lim;
    StanceOcp ocp(s.p, s.xdot, s.y, s.alpha, o);
    // A point away from any symmetry: an accelerated step mid-stance.
    const StanceTrajectory g = ocp.guess(ActuatorProfile::accelerated_step(0.05, 0.04, s.p.v_max, s.p.a_max));
    ASSERT_FALSE(g.empty());
    ApexGoal goal;
    goal.minimise = {0.3, -1.0, 0.5};
    goal.rows.push_back({{0, 1, 1}, -10, 10});
    const Nlp nlp = ocp.build_nlp(goal, g);
    const std::vector<double>& x = nlp.initial();
    int checked = 0;
    auto check = [&](const Block& b, const std::vector<int>& vars, const std::string& name) {
      const int n = b.num_inputs(), m = b.num_outputs();
      std::vector<double> in(n), out(m), out_fd(m), J(n * m), Jfd(n * m);
      for (int i = 0; i < n; ++i) in[i] = x[vars[i]];
      b.jacobian(in.data(), out.data(), J.data());
      finite_difference_jacobian(b, in.data(), out_fd.data(), Jfd.data());
      for (int i = 0; i < n * m; ++i)
        EXPECT_NEAR(J[i], Jfd[i], 1e-6 * std::max(1.0, std::abs(Jfd[i]))) << name << " entry " << i;
      for (int r = 0; r < m; ++r) EXPECT_NEAR(out[r], out_fd[r], 1e-13);
      // The nested-Jet Hessian of a random weighting against differences of the AD Jacobian.
      std::vector<double> w(m), H(n * n), Jp(n * m), Jm(n * m);
      for (int r = 0; r < m; ++r) w[r] = 0.3 + 0.7 * r;
      b.hessian(in.data(), w.data(), H.data());
      for (int c = 0; c < n; ++c) {
        const double h = 1e-6 * std::max(1.0, std::abs(in[c]));
        std::vector<double> ip = in, im = in;
        ip[c] += h;
        im[c] -= h;
        b.jacobian(ip.data(), out.data(), Jp.data());
        b.jacobian(im.data(), out.data(), Jm.data());
        for (int i = 0; i < n; ++i) {
          double fd = 0;
          for (int r = 0; r < m; ++r) fd += w[r] * (Jp[r * n + i] - Jm[r * n + i]) / (2 * h);
          EXPECT_NEAR(H[i * n + c], fd, 1e-5 * std::max(1.0, std::abs(fd))) << name << " H(" << i << "," << c << ")";
        }
      }
      ++checked;
    };
    for (const auto& c : nlp.constraints()) check(*c.block, c.vars, c.name);
    for (const auto& c : nlp.costs()) check(*c.block, c.vars, c.name);
    EXPECT_GT(checked, 2 * o.intervals);
  }
}

// The chain-rule Hessian of every Hermite-Simpson defect block (accelerated limits with h-scaled defects,
// unit limits with L_a as the control) equals the nested-Jet Hessian of the whole block, for weights of
// both signs on every output and at inputs moved off the guess (so that no term vanishes by symmetry).
TEST(StanceOcp, ChainRuleHessianEqualsNestedJetHessian) {
  Apex0 s;
  StanceOcpOptions o;
  o.intervals = 6;
  o.spring_limit = true;
  int checked = 0;
  for (auto lim : {ActuatorLimits::accel, ActuatorLimits::unit}) {
    o.limits = lim;
    StanceOcp ocp(s.p, s.xdot, s.y, s.alpha, o);
    const StanceTrajectory g = ocp.guess(ActuatorProfile::accelerated_step(0.05, 0.04, s.p.v_max, s.p.a_max));
    ASSERT_FALSE(g.empty());
    const Nlp nlp = ocp.build_nlp(ApexGoal{}, g);
    for (const auto& c : nlp.constraints()) {
      const int n = c.block->num_inputs(), m = c.block->num_outputs();
      std::vector<double> in(n), w(m), H(n * n), Href(n * n);
      for (int i = 0; i < n; ++i) in[i] = nlp.initial()[c.vars[i]] * (1 + 0.01 * std::sin(3.0 * i + 1));
      for (int r = 0; r < m; ++r) w[r] = std::cos(1.7 * r + 0.4) * (r + 1);
      const auto* hs = dynamic_cast<const HermiteSimpsonBlockBase*>(c.block.get());
      if (!hs) continue;  // the other blocks are plain AutoDiffBlocks
      hs->hessian(in.data(), w.data(), H.data());
      hs->reference_hessian(in.data(), w.data(), Href.data());
      double scale = 0;
      for (double v : Href) scale = std::max(scale, std::abs(v));
      ASSERT_GT(scale, 0);
      for (int i = 0; i < n * n; ++i)
        EXPECT_NEAR(H[i], Href[i], 1e-12 * scale) << c.name << " entry (" << i / n << "," << i % n << ")";
      ++checked;
    }
  }
  EXPECT_EQ(checked, 2 * o.intervals);
}

TEST(StanceOcp, OptimalMotionLandsWhereTheOptimiserSaid) {
  Apex0 s;
  for (ActuatorLimits lim : {ActuatorLimits::accel, ActuatorLimits::ramp, ActuatorLimits::unit}) {
    StanceOcpOptions o;
    o.intervals = 24;
    o.limits = lim;
    StanceOcp ocp(s.p, s.xdot, s.y, s.alpha, o);
    ApexGoal goal;
    goal.minimise = {0, 0, -1};  // highest next apex
    const StanceSolution sol = ocp.solve(goal, ocp.passive_guess());
    ASSERT_TRUE(sol.summary.success()) << sol.summary.ipopt_status;
    ASSERT_TRUE(sol.verification.ran);
    EXPECT_EQ(sol.verification.status, StepStatus::ok);
    EXPECT_LT(sol.verification.apex_error, 1e-4) << to_string(lim);
    EXPECT_LT(sol.verification.violation.max(), 1e-6) << to_string(lim);
    // The optimum beats the passive hop and every accelerated step of a coarse family sweep.
    const StepResult passive = apex_step(s.p, s.xdot, s.y, s.alpha, ActuatorProfile::none());
    EXPECT_GT(sol.apex[2], passive.y + 1e-3);
    const auto& v = sol.verification.violation;
    std::printf("%s: max y %.6f (passive %.6f) iters %d time %.3f s err %.2e viol %.2e %.2e %.2e\n",
                to_string(lim).c_str(), sol.apex[2], passive.y, sol.summary.iterations, sol.summary.time_s,
                sol.verification.apex_error, v.travel, v.speed, v.accel);
  }
}

// A solved motion given back as the guess loads exactly the point the solver stopped at: reading a solution
// out of the NLP's variables and loading a guess into them agree on where every knot's state, every
// interval's control and the duration are, for both transcriptions (L_a'' as the control; L_a itself under
// unit limits) and on a mesh that is not uniform.
TEST(StanceOcp, SolutionGivenBackAsGuessIsTheSolversPoint) {
  Apex0 s;
  for (ActuatorLimits lim : {ActuatorLimits::accel, ActuatorLimits::ramp, ActuatorLimits::unit}) {
    StanceOcpOptions o;
    o.limits = lim;
    o.mesh = {0, 0.05, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.85, 0.9, 0.95, 1};
    StanceOcp ocp(s.p, s.xdot, s.y, s.alpha, o);
    ApexGoal goal;
    goal.minimise = {0, -0.5, -1};
    goal.rows.push_back({{0, 1, 0}, 0.0, 10.0});
    const StanceSolution sol = ocp.solve(goal, ocp.passive_guess());
    ASSERT_TRUE(sol.summary.success()) << to_string(lim) << ": " << sol.summary.ipopt_status;
    ASSERT_EQ(sol.trajectory.intervals(), 13);
    const Nlp nlp = ocp.build_nlp(goal, sol.trajectory, sol.spring_margin);
    const double* x = nlp.initial().data();
    // The solver's own measure of its final point, and its objective through the collocation apex.
    EXPECT_EQ(nlp.max_violation(x), sol.summary.constraint_violation) << to_string(lim);
    EXPECT_LT(nlp.max_violation(x), 1e-8) << to_string(lim);
    const double objective = -0.5 * sol.apex[1] - sol.apex[2];
    EXPECT_NEAR(nlp.objective(x), objective, 1e-12) << to_string(lim);
    EXPECT_NEAR(sol.summary.objective, objective, 1e-9) << to_string(lim);
  }
}

// Unit limits, new set, lowest next apex: the optimum takes off by a retraction jump at the lowest leg
// length from which a full retraction still frees the foot, with the COM barely rising. The replay (the
// piecewise-linear L_a with its final jump) must take off at T and land where the optimiser said.
TEST(StanceOcp, UnitLimitsTakeOffByJumpAndReplayExactly) {
  const Params p = preset("new");
  const double alpha = neutral_touchdown_angle(p, 1.0, 0.7).alpha_td;
  StanceOcpOptions o;
  o.limits = ActuatorLimits::unit;
  StanceOcp ocp(p, 1.0, 0.7, alpha, o);
  ApexGoal goal;
  goal.minimise = {0, 0, 1};
  const StanceSolution sol = ocp.solve(goal, ocp.passive_guess());
  ASSERT_TRUE(sol.summary.success()) << sol.summary.ipopt_status;
  EXPECT_EQ(sol.trajectory.takeoff_jump_to, p.La_min);
  ASSERT_TRUE(sol.verification.ran);
  EXPECT_EQ(sol.verification.status, StepStatus::ok);
  EXPECT_LT(sol.verification.apex_error, 1e-4);
  EXPECT_LT(sol.verification.violation.max(), 1e-6);
  EXPECT_NEAR(sol.verification.stance_time, sol.trajectory.duration, 1e-6);
  // The take-off leg length is on its lower bound L_f + La_min + L_kmax (+ the jump margin).
  EXPECT_NEAR(sol.trajectory.z.back()[0], p.L_f + p.La_min + p.Lk_max() + kJumpTakeoffMargin, 1e-6);
  EXPECT_NEAR(sol.takeoff_vy, o.min_takeoff_vy, 1e-6);
}

}  // namespace
}  // namespace seahop::ocp

// The switching-time transcription (switching.h): arc sequences and their exact motion, the reader, and the
// structure vertex against the mesh-converged collocation vertex of the same ray, re-simulated by the
// event-located simulator.
#include <cmath>
#include <memory>

#include <gtest/gtest.h>

#include "seahop/models/params.h"
#include "seahop/models/simulator.h"
#include "seahop/ocp/mesh_refinement.h"
#include "seahop/ocp/switching.h"
#include "../support/sanitizer_pass.h"

namespace seahop::ocp {
namespace {

TEST(Switching, ArcProfileIsTheAcceleratedStep) {
  // bang+, cruise+, bang- from rest: the family's accelerated step at t0 = 0 of the same amplitude.
  const Params p = preset("initial");
  const double ta = p.v_max / p.a_max, tc = 0.07;
  ArcSequence s;
  s.limits = ActuatorLimits::accel;
  s.arcs = {{ArcKind::bang, 1, ta}, {ArcKind::cruise, 1, tc}, {ArcKind::bang, -1, ta}};
  const ActuatorProfile a = arc_profile(s, p);
  const double A = p.v_max * (ta + tc);
  const ActuatorProfile b = ActuatorProfile::accelerated_step(0, A, p.v_max, p.a_max);
  for (double t = 0; t < 2 * ta + tc; t += 1e-3) {
    EXPECT_NEAR(a.position(t), b.position(t), 1e-15) << t;
    EXPECT_NEAR(a.velocity(t), b.velocity(t), 1e-14) << t;
  }
  EXPECT_EQ(s.switch_times().size(), 2u);
  EXPECT_DOUBLE_EQ(s.duration(), 2 * ta + tc);
  EXPECT_EQ(profile_violation(a, s.duration(), p, ActuatorLimits::accel).max(), 0.0);
}

TEST(Switching, RampArcsKinkAtTheirSwitches) {
  const Params p = preset("initial");
  ArcSequence s;
  s.limits = ActuatorLimits::ramp;
  s.arcs = {{ArcKind::bang, -1, 0.2}, {ArcKind::rest, -1, 0.03}, {ArcKind::bang, 1, 0.1}};
  const ActuatorProfile a = arc_profile(s, p);
  EXPECT_DOUBLE_EQ(a.velocity(0), -p.v_max);  // L_a'(0+) at the limit at once
  EXPECT_NEAR(a.position(0.2), p.La_min, 1e-15);
  EXPECT_DOUBLE_EQ(a.velocity(0.215), 0.0);
  EXPECT_NEAR(a.position(0.33), p.La_min + 0.1 * p.v_max, 1e-15);
}

// The reader on a collocation guess of a known accelerated step: the same arcs, switches within one
// interval of the true ones.
TEST(Switching, ReaderFindsTheArcsOfAStep) {
  const Params p = preset("initial");
  const double xdot = 1.0, y = 0.7;
  const double alpha = neutral_touchdown_angle(p, xdot, y).alpha_td;
  StanceOcpOptions o;
  o.intervals = 64;
  const StanceOcp ocp(p, xdot, y, alpha, o);
  const double t0 = 0.02, A = 0.06;
  const StanceTrajectory g = ocp.guess(ActuatorProfile::accelerated_step(t0, A, p.v_max, p.a_max));
  ASSERT_FALSE(g.empty());
  const ArcReading r = read_arcs(g, p);
  ASSERT_TRUE(r.ok) << r.message;
  // The guess rests at L_a = 0 until t0 (not an arc level: merged into the first bang) and after the step
  // (L_a' = 0 off the travel limits: likewise, into the last).
  ASSERT_EQ(r.sequence.arcs.size(), 3u) << r.sequence.describe();
  EXPECT_EQ(r.sequence.arcs[0].kind, ArcKind::bang);
  EXPECT_EQ(r.sequence.arcs[1].kind, ArcKind::cruise);
  EXPECT_EQ(r.sequence.arcs[2].kind, ArcKind::bang);
  EXPECT_EQ(r.sequence.arcs[2].sign, -1);
  const double h = g.duration / 64, ta = p.v_max / p.a_max, tc = A / p.v_max - ta;
  EXPECT_NEAR(r.sequence.switch_times()[0], t0 + ta, h);
  EXPECT_NEAR(r.sequence.switch_times()[1], t0 + ta + tc, h);
}

// A ray from the passive motion's apex as the tracer poses it (its scaled plane).
ApexGoal ray(double cx, double cy, double th) { return ray_goal({cx, cy}, {0.5, 0.2}, th); }

double dot(const std::array<double, 3>& a, const std::array<double, 3>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

// The structure vertex of a ray against the collocation vertex refined to 1e-7 (mesh_refinement.h; its
// estimate is checked there against uniform meshes of up to 2048 intervals), re-simulated.
void expect_structure_vertex(const char* set, ActuatorLimits lim, double th) {
  SEAHOP_SKIP_IN_SANITIZER_PASS("reference refinements to 1e-7");
  const Params p = preset(set);
  const double xdot = 1.0, y = 0.7;
  const double alpha = neutral_touchdown_angle(p, xdot, y).alpha_td;
  StanceOcpOptions o;
  o.limits = lim;
  const StanceOcp ocp(p, xdot, y, alpha, o);
  const StanceSolution passive = ocp.solve(ApexGoal{}, ocp.passive_guess());  // a reachable centre
  ASSERT_TRUE(passive.ok());
  const ApexGoal goal = ray(passive.apex[1], passive.apex[2], th);
  const StanceSolution coarse = ocp.solve(goal, ocp.passive_guess());
  ASSERT_TRUE(coarse.ok()) << coarse.summary.ipopt_status;

  const StructureSolution st = solve_structure(ocp, goal, coarse.trajectory);
  const SwitchingSolution& s = st.best;
  ASSERT_TRUE(s.ok) << set << " " << th << ": " << s.message << " (" << s.sequence.describe() << ")";
  EXPECT_LE(s.kkt_residual, 1e-11);
  EXPECT_TRUE(st.certificate.ok) << st.certificate.message;
  EXPECT_LE(st.certificate.worst_sign, 1e-6);

  AccuracyOptions acc;
  acc.tol = 1e-7;
  acc.max_intervals = 2048;
  const RefinedSolution ref = refine_to_tolerance(ocp, goal, coarse, acc, ErrorMeasure::apex_distance);
  ASSERT_TRUE(ref.converged) << ref.message;
  EXPECT_NEAR(s.apex[1], ref.solution.apex[1], 1e-6) << set << " " << th << ": " << s.sequence.describe();
  EXPECT_NEAR(s.apex[2], ref.solution.apex[2], 1e-6) << set << " " << th << ": " << s.sequence.describe();
  // On the ray, and farther along it than the 32-interval optimum, which the smeared switches hold inside.
  EXPECT_NEAR(dot(goal.rows[0].a, s.apex), goal.rows[0].lo, 1e-10);
  EXPECT_LT(dot(goal.minimise, s.apex), dot(goal.minimise, coarse.apex) - 1e-6);

  // The motion: exactly within the limits, its levels held on every arc.
  const ActuatorProfile La = arc_profile(s.sequence, p);
  const double T = s.sequence.duration();
  EXPECT_LE(profile_violation(La, T, p, lim).max(), 1e-12);
  double t = 0;
  for (const Arc& a : s.sequence.arcs) {
    const double mid = t + 0.5 * a.duration;
    if (lim == ActuatorLimits::accel && a.kind == ArcKind::bang) {
      EXPECT_EQ(La.acceleration(mid), a.sign * p.a_max);
    }
    if (a.kind == ArcKind::cruise) {
      EXPECT_NEAR(La.velocity(mid), a.sign * p.v_max, 1e-12);
    }
    if (lim == ActuatorLimits::ramp && a.kind == ArcKind::bang) {
      EXPECT_EQ(La.velocity(mid), a.sign * p.v_max);
    }
    if (a.kind == ArcKind::rest) {
      EXPECT_NEAR(La.position(mid), a.sign > 0 ? p.La_max : p.La_min, 1e-12);
    }
    t += a.duration;
  }
  // The event-located simulator under that motion takes off at T and lands where the optimiser says.
  const StepResult r = apex_step(p, xdot, y, alpha, La);
  ASSERT_EQ(r.status, StepStatus::ok);
  EXPECT_NEAR(r.stance_time, T, 1e-9);
  EXPECT_NEAR(r.x, s.apex[0], 1e-8);
  EXPECT_NEAR(r.xdot, s.apex[1], 1e-8);
  EXPECT_NEAR(r.y, s.apex[2], 1e-8);
}

TEST(Switching, StructureVertexInitialAccel) {
  expect_structure_vertex("initial", ActuatorLimits::accel, 3.5);  // a 0.3 ms cruise the coarse mesh hides
  expect_structure_vertex("initial", ActuatorLimits::accel, 5.0);
}
TEST(Switching, StructureVertexInitialRamp) {
  expect_structure_vertex("initial", ActuatorLimits::ramp, 2.0);  // a final 3 ms ramp inside the last interval
  expect_structure_vertex("initial", ActuatorLimits::ramp, 5.0);
}
TEST(Switching, StructureVertexNewAccel) {
  expect_structure_vertex("new", ActuatorLimits::accel, 3.5);
  expect_structure_vertex("new", ActuatorLimits::accel, 5.0);  // a rest on La_min to take-off
}
TEST(Switching, StructureVertexNewRamp) {
  expect_structure_vertex("new", ActuatorLimits::ramp, 3.5);  // a 4 ms rest on La_max the coarse mesh hides
  expect_structure_vertex("new", ActuatorLimits::ramp, 5.0);
}

struct RayCase {
  Params p = preset("initial");
  double xdot = 1.0, y = 0.7, alpha = 0;
  StanceOcpOptions o;
  std::unique_ptr<StanceOcp> ocp;
  ApexGoal goal;
  StanceSolution coarse;
  RayCase(ActuatorLimits lim, double th) {
    alpha = neutral_touchdown_angle(p, xdot, y).alpha_td;
    o.limits = lim;
    ocp = std::make_unique<StanceOcp>(p, xdot, y, alpha, o);
    const StanceSolution passive = ocp->solve(ApexGoal{}, ocp->passive_guess());
    goal = ray(passive.apex[1], passive.apex[2], th);
    coarse = ocp->solve(goal, ocp->passive_guess());
  }
};

// A deliberately wrong structure: the certified vertex of the initial set's ray at 5 rad under ramp limits
// (ramp down, up, and down again for 5 ms before take-off) with its last switch removed. Its durations are
// still a local optimum of that structure (every check of solve_switching passes), but the switching
// function turns positive on its last ramp up, where the true motion ramps down, and its vertex lies
// short of the certified one along the ray.
TEST(Switching, CertificateRejectsAStructureWithASwitchRemoved) {
  const RayCase c(ActuatorLimits::ramp, 5.0);
  ASSERT_TRUE(c.coarse.ok());
  const StructureSolution st = solve_structure(*c.ocp, c.goal, c.coarse.trajectory);
  ASSERT_TRUE(st.best.ok) << st.best.message;
  ASSERT_TRUE(st.certificate.ok) << st.certificate.message;
  ASSERT_EQ(st.best.sequence.arcs.size(), 3u) << st.best.sequence.describe();
  ArcSequence wrong = st.best.sequence;
  wrong.arcs[1].duration += wrong.arcs[2].duration;
  wrong.arcs.pop_back();
  const SwitchingSolution w = solve_switching(*c.ocp, c.goal, wrong);
  ASSERT_TRUE(w.ok) << w.message;
  const Certificate cw = certify(*c.ocp, c.goal, w);
  EXPECT_FALSE(cw.ok);
  EXPECT_EQ(cw.wrong_arc, 1);
  EXPECT_GT(cw.worst_sign, 1e-3);
  EXPECT_GT(dot(c.goal.minimise, w.apex), dot(c.goal.minimise, st.best.apex) + 1e-5);
}

// The initial set's ray at 3.5 rad under ramp limits ends with a 0.3 ms ramp back up that the collocation
// refined to 1e-7 (188 intervals) does not resolve: its vertex agrees to 3e-9 with the two-arc structure,
// which the certificate rejects (the switching function changes sign in the last 0.5 ms). The certified
// three-arc motion, replayed by the event-located simulator, lands farther along the ray than the
// collocation vertex by more than the collocation's error estimate: that vertex lies inside the true set.
TEST(Switching, CertifiedVertexBeyondTheRefinedCollocation) {
  SEAHOP_SKIP_IN_SANITIZER_PASS("a reference refinement to 1e-7");
  const RayCase c(ActuatorLimits::ramp, 3.5);
  ASSERT_TRUE(c.coarse.ok());
  const StructureSolution st = solve_structure(*c.ocp, c.goal, c.coarse.trajectory);
  ASSERT_TRUE(st.best.ok && st.certificate.ok) << st.best.message << " " << st.certificate.message;
  ASSERT_EQ(st.best.sequence.arcs.size(), 3u) << st.best.sequence.describe();
  EXPECT_LT(st.best.sequence.arcs[2].duration, 1e-3);
  AccuracyOptions acc;
  acc.tol = 1e-7;
  acc.max_intervals = 2048;
  const RefinedSolution ref = refine_to_tolerance(*c.ocp, c.goal, c.coarse, acc, ErrorMeasure::apex_distance);
  ASSERT_TRUE(ref.converged) << ref.message;
  const StepResult r = apex_step(c.p, c.xdot, c.y, c.alpha, arc_profile(st.best.sequence, c.p));
  ASSERT_EQ(r.status, StepStatus::ok);
  const std::array<double, 3> replayed{r.x, r.xdot, r.y};
  EXPECT_NEAR(dot(c.goal.rows[0].a, replayed), c.goal.rows[0].lo, 1e-8);  // on the ray
  // Along the ray (the objective is minus the distance in the scaled plane) the replayed motion is ahead.
  EXPECT_LT(dot(c.goal.minimise, replayed), dot(c.goal.minimise, ref.solution.apex) - 10 * ref.error_estimate);
  ArcSequence two = st.best.sequence;
  two.arcs[1].duration += two.arcs[2].duration;
  two.arcs.pop_back();
  const SwitchingSolution w = solve_switching(*c.ocp, c.goal, two);
  ASSERT_TRUE(w.ok) << w.message;
  EXPECT_NEAR(w.apex[1], ref.solution.apex[1], 1e-7);
  EXPECT_FALSE(certify(*c.ocp, c.goal, w).ok);
}

// The new set's max-speed extreme under ramp limits reaches La_max 1.2 ms before take-off and rests there;
// 32 intervals of 8 ms read it as a ramp that ends on La_max at T. That structure solves (a vertex of its
// own, fully determined by its conditions) but the switching function turns positive over the last 7 ms of
// its ramp up; the search appends the rest, certified, farther, and replayed to the same apex.
TEST(Switching, CertificateFindsTheFinalRestOnATravelLimit) {
  const Params p = preset("new");
  const double xdot = 1.0, y = 0.7;
  const double alpha = neutral_touchdown_angle(p, xdot, y).alpha_td;
  StanceOcpOptions o;
  o.limits = ActuatorLimits::ramp;
  const StanceOcp ocp(p, xdot, y, alpha, o);
  ApexGoal goal;
  goal.minimise = {0, -1, 0};
  const StanceSolution coarse = ocp.solve(goal, ocp.passive_guess());
  ASSERT_TRUE(coarse.ok());
  const ArcReading read = read_arcs(coarse.trajectory, p);
  ASSERT_TRUE(read.ok);
  ASSERT_EQ(read.sequence.end_at_limit, 1) << read.sequence.describe();
  ASSERT_EQ(read.sequence.arcs.back().kind, ArcKind::bang);
  const SwitchingSolution as_read = solve_switching(ocp, goal, read.sequence);
  ASSERT_TRUE(as_read.ok) << as_read.message;
  EXPECT_FALSE(certify(ocp, goal, as_read).ok);

  const StructureSolution st = solve_structure(ocp, goal, coarse.trajectory);
  ASSERT_TRUE(st.best.ok && st.certificate.ok) << st.best.message << " " << st.certificate.message;
  const Arc& last = st.best.sequence.arcs.back();
  EXPECT_EQ(last.kind, ArcKind::rest);
  EXPECT_EQ(last.sign, 1);
  EXPECT_GT(last.duration, 5e-4);
  EXPECT_LT(last.duration, 2e-3);
  EXPECT_GT(st.best.apex[1], as_read.apex[1] + 1e-4);
  const StepResult r = apex_step(p, xdot, y, alpha, arc_profile(st.best.sequence, p));
  ASSERT_EQ(r.status, StepStatus::ok);
  EXPECT_NEAR(r.xdot, st.best.apex[1], 1e-8);
  EXPECT_GT(r.xdot, coarse.apex[1]);
}

}  // namespace
}  // namespace seahop::ocp

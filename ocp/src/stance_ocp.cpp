// The stance OCP's names, its construction and its solve: build the NLP (stance_nlp.cpp), solve it, read
// the motion back, re-simulate it and tighten the spring bound where the motion dips below it between samples.
#include "seahop/ocp/stance_ocp.h"

#include <algorithm>

#include "seahop/base/errors.h"
#include "stance_nlp.h"

namespace seahop::ocp {

ActuatorLimits parse_limits(const std::string& name, const std::string& option) {
  if (name == "unit") return ActuatorLimits::unit;
  if (name == "ramp") return ActuatorLimits::ramp;
  if (name == "accel") return ActuatorLimits::accel;
  throw InputError(option + ": expected accel, ramp or unit, got '" + name + "'");
}

std::string to_string(ActuatorLimits l) {
  switch (l) {
    case ActuatorLimits::unit: return "unit";
    case ActuatorLimits::ramp: return "ramp";
    case ActuatorLimits::accel: return "accel";
  }
  return "accel";
}

MotionClass motion_class(ActuatorLimits l) {
  switch (l) {
    case ActuatorLimits::unit: return MotionClass::unit;
    case ActuatorLimits::ramp: return MotionClass::ramp;
    case ActuatorLimits::accel: return MotionClass::accel;
  }
  return MotionClass::accel;
}

double LimitViolation::max() const { return std::max({travel, speed, accel, spring}); }

StanceOcp::StanceOcp(const Params& p, double xdot, double y, double alpha_td, const StanceOcpOptions& o)
    : p_(p), xdot_(xdot), y_(y), alpha_td_(alpha_td), opt_(o) {
  if (o.mesh.empty() && o.intervals < 2)
    throw InputError("intervals: expected at least 2, got " + std::to_string(o.intervals));
  TranscriptionOptions t;
  t.intervals = o.intervals;
  t.mesh = o.mesh;
  try {
    tau_ = knot_times(t);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("mesh: ") + e.what());
  }
  if (tau_.size() < 3) throw InputError("mesh: expected at least 2 intervals");
  td_ = touchdown(p, xdot, y, alpha_td);
}

StanceOcp StanceOcp::on_mesh(std::vector<double> tau) const {
  StanceOcpOptions o = opt_;
  o.mesh = std::move(tau);
  return StanceOcp(p_, xdot_, y_, alpha_td_, o);
}

Nlp StanceOcp::build_nlp(const ApexGoal& goal, const StanceTrajectory& guess, double margin) const {
  return internal::build_stance_nlp(*this, goal, guess, margin).nlp;
}

std::array<double, 4> StanceOcp::apex_of(const StanceTrajectory& t) const {
  return internal::collocation_apex(t, p_);
}

StanceSolution StanceOcp::solve(const ApexGoal& goal, const StanceTrajectory& guess_in, bool warm_start,
                                const SolverOptions* solver) const {
  StanceSolution sol;
  if (!td_.ok) {
    sol.summary.status = SolveStatus::infeasible;
    sol.summary.ipopt_status = "no_touchdown";
    return sol;
  }
  StanceTrajectory start = guess_in.empty() ? passive_guess() : guess_in;
  if (start.empty()) {
    sol.summary.status = SolveStatus::numerical_error;
    sol.summary.ipopt_status = "no_initial_guess";
    return sol;
  }
  const int N = intervals();
  double margin = 0;
  int iterations = 0;
  double time_s = 0;
  for (int round = 0;; ++round) {
    const internal::StanceNlp built = internal::build_stance_nlp(*this, goal, start, margin);
    const Nlp& nlp = built.nlp;
    SolverOptions so = solver ? *solver : opt_.solver;
    so.warm_start = so.warm_start || warm_start || round > 0;
    std::vector<double> x;
    Multipliers duals;
    // Multipliers only with a warm start: far from the solution they mislead more than they help.
    const bool same_mesh = start.intervals() == N && (start.tau.empty() ? opt_.mesh.empty() : start.tau == tau_);
    const Multipliers* warm_duals = so.warm_start && same_mesh ? &start.duals : nullptr;
    sol.summary = ocp::solve(nlp, so, &x, &duals, warm_duals);
    iterations += sol.summary.iterations;
    time_s += sol.summary.time_s;
    sol.spring_margin = margin;
    if (x.size() != static_cast<size_t>(nlp.num_variables())) break;
    StanceTrajectory& tr = sol.trajectory;
    tr = built.layout.decode(x, tau_, p_);
    tr.duals = std::move(duals);
    const auto a = apex_of(tr);
    sol.apex = {a[0], a[1], a[2]};
    sol.takeoff_vy = a[3];
    if (!sol.summary.success()) break;
    sol.verification = resimulate(p_, xdot_, y_, alpha_td_, opt_.limits, opt_.spring_limit, tr, sol.apex,
                                  opt_.simulation);
    const double dip = sol.verification.violation.spring;
    if (!opt_.spring_limit || !sol.verification.ran || dip <= opt_.spring_tol || round >= opt_.spring_rounds)
      break;
    margin += dip + 0.5 * opt_.spring_tol;
    start = tr;
  }
  sol.summary.iterations = iterations;
  sol.summary.time_s = time_s;
  return sol;
}

}  // namespace seahop::ocp

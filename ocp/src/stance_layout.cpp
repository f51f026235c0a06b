#include "stance_layout.h"

#include <algorithm>
#include <cmath>

namespace seahop::ocp::internal {

std::vector<int> StanceLayout::takeoff() const {
  std::vector<int> last;
  for (int i = 0; i < knot_states(); ++i) last.push_back(state(intervals(), i));
  return last;
}

std::vector<int> StanceLayout::actuator_hull(int k) const {
  return {actuator(k), actuator_rate(k), input(k, 0), actuator(k + 1), actuator_rate(k + 1), duration()};
}

void StanceLayout::start_from(Nlp& nlp, const StanceTrajectory& g) const {
  const int N = intervals();
  for (int k = 0; k <= N; ++k)
    for (int i = 0; i < knot_states(); ++i) nlp.set_initial(state(k, i), g.z[k][i]);
  const bool from_unit = g.limits == ActuatorLimits::unit;
  for (int k = 0; k < N; ++k)
    for (int s = 0; s < 2; ++s) {
      double u;
      if (actuator_is_control())  // L_a: a trajectory of L_a'' carries it at its knots
        u = from_unit ? g.u[k][s] : g.z[k + s][4];
      else  // L_a'': a unit-limits trajectory carries L_a, not L_a'', in u: start from zero acceleration then
        u = from_unit ? 0.0 : g.u[k][s];
      nlp.set_initial(input(k, s), u);
    }
  nlp.set_initial(duration(), g.duration);
}

StanceTrajectory StanceLayout::decode(const std::vector<double>& x, const std::vector<double>& tau,
                                      const Params& p) const {
  const int N = intervals();
  StanceTrajectory tr;
  tr.limits = limits_;
  tr.tau = tau;
  tr.z.assign(N + 1, {});
  tr.u.assign(N, {});
  for (int k = 0; k <= N; ++k)
    for (int i = 0; i < knot_states(); ++i) tr.z[k][i] = x[state(k, i)];
  for (int k = 0; k < N; ++k) tr.u[k] = {x[input(k, 0)], x[input(k, 1)]};
  tr.duration = x[duration()];
  tr.takeoff_jump_to = actuator_is_control() ? p.La_min : NAN;
  if (actuator_is_control())  // knot L_a and L_a' (right-hand values; the last knot: left-hand) for plots and guesses
    for (int k = 0; k <= N; ++k) {
      const int i = std::min(k, N - 1);
      const double slope = (tr.u[i][1] - tr.u[i][0]) / tr.step(i);
      tr.z[k][4] = k < N ? tr.u[k][0] : tr.u[N - 1][1];
      tr.z[k][5] = slope;
    }
  return tr;
}

}  // namespace seahop::ocp::internal

#pragma once
// Where the stance NLP keeps each quantity. transcribe() places the knot states, the control at both ends
// of every interval and the duration (its Mesh); the limit set says what they hold: under accelerated and
// ramp limits every knot carries [L, L', alpha, alpha', L_a, L_a'] and the control is L_a'', under unit
// limits a knot carries [L, L', alpha, alpha'] and the control is L_a itself. The same object builds the
// problem (bounds, constraint inputs, the initial point) and reads a solution back, so the two cannot
// disagree. Private to the ocp module.
#include <vector>

#include "seahop/models/params.h"
#include "seahop/ocp/collocation.h"
#include "seahop/ocp/nlp.h"
#include "seahop/ocp/stance_ocp.h"

namespace seahop::ocp::internal {

class StanceLayout {
 public:
  StanceLayout(const Mesh& mesh, ActuatorLimits limits) : mesh_(mesh), limits_(limits) {}

  // Unit limits: L_a is the control (no actuator states at the knots).
  bool actuator_is_control() const { return limits_ == ActuatorLimits::unit; }
  int intervals() const { return mesh_.intervals; }
  int knot_states() const { return mesh_.nx; }  // 6, or 4 under unit limits

  // State i of knot k (0 <= k <= N).
  int state(int k, int i) const { return mesh_.state(k, i); }
  // Knot k's L_a and L_a' (accelerated and ramp limits only).
  int actuator(int k) const { return mesh_.state(k, 4); }
  int actuator_rate(int k) const { return mesh_.state(k, 5); }
  // The control at the start (side 0) or the end (side 1) of interval k: L_a'', or L_a under unit limits.
  int input(int k, int side) const { return mesh_.control(k, side, 0); }
  int duration() const { return mesh_.duration; }
  // The last knot's states: the inputs of the take-off and apex blocks.
  std::vector<int> takeoff() const;
  // Interval k's inputs of the actuator hull block (stance_nlp.cpp): L_a,k, L_a',k, u0, L_a,k+1, L_a',k+1, T.
  std::vector<int> actuator_hull(int k) const;

  // Sets nlp's initial point from a trajectory on this mesh, of either transcription.
  void start_from(Nlp& nlp, const StanceTrajectory& g) const;
  // The trajectory that the variables x hold, on the mesh tau; under unit limits its knots get L_a and L_a'
  // as well and it ends with the take-off jump to p.La_min. No multipliers.
  StanceTrajectory decode(const std::vector<double>& x, const std::vector<double>& tau, const Params& p) const;

 private:
  Mesh mesh_;
  ActuatorLimits limits_;
};

}  // namespace seahop::ocp::internal

#pragma once
// The NLP of one stance OCP (stance_ocp.h) with the layout of its variables. Private to the ocp module.
#include <array>

#include "seahop/models/params.h"
#include "seahop/ocp/nlp.h"
#include "seahop/ocp/stance_ocp.h"
#include "stance_layout.h"

namespace seahop::ocp::internal {

struct StanceNlp {
  Nlp nlp;
  StanceLayout layout;
};

// The problem of `ocp` for `goal`, started from `guess` (resampled onto ocp's mesh; empty: the
// transcription's defaults), with the spring's lower bound raised by spring_margin.
StanceNlp build_stance_nlp(const StanceOcp& ocp, const ApexGoal& goal, const StanceTrajectory& guess,
                           double spring_margin);

// [x, xdot, y, vy_TO] of the next apex from a trajectory's last knot, through the same take-off (by a
// retraction jump under unit limits) as the NLP's apex blocks.
std::array<double, 4> collocation_apex(const StanceTrajectory& t, const Params& p);

}  // namespace seahop::ocp::internal

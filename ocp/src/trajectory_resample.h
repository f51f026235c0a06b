#pragma once
// Moving a stance motion onto another mesh. Private to the ocp module.
#include <vector>

#include "seahop/ocp/stance_ocp.h"

namespace seahop::ocp::internal {

// g on the mesh tau (normalised knot times): knot states linear in normalised time between the old knots,
// controls linear within the old interval (their first-order hold), so that a refined mesh starts from the
// same motion. The multipliers are carried only when the mesh is g's own.
StanceTrajectory resample(const StanceTrajectory& g, const std::vector<double>& tau);

}  // namespace seahop::ocp::internal

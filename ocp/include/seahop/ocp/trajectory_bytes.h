#pragma once
// A stance motion as bytes, bit for bit, for the results of solves that run in worker processes
// (seahop/parallel/forked_batch.h): one field list serves both directions.
#include "seahop/ocp/stance_ocp.h"
#include "seahop/parallel/forked_batch.h"

namespace seahop::detail {

// The stance motion every OCP task returns.
template <class IO>
void trajectory_fields(IO& io, ocp::StanceTrajectory& t) {
  io.raw(t.limits);
  io.raw(t.duration);
  io.vec(t.tau);
  io.vec(t.z);
  io.vec(t.u);
  io.raw(t.takeoff_jump_to);
  io.vec(t.duals.z_lower);
  io.vec(t.duals.z_upper);
  io.vec(t.duals.lambda);
}

}  // namespace seahop::detail

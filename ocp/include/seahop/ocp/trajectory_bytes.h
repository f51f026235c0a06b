#pragma once
// A stance motion on the wire (seahop/parallel/wire.h), bit for bit, for the results of solves that run in
// worker processes.
#include "seahop/ocp/stance_ocp.h"
#include "seahop/parallel/wire.h"

namespace seahop::ocp {

// The stance motion every OCP task returns.
struct TrajectoryCodec {
  template <class IO, class T>
  static void fields(IO& io, T& t) {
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
};

}  // namespace seahop::ocp

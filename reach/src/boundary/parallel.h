#pragma once
// Parallel solves for the boundary tracers: batches of forked worker processes (seahop/parallel/batch.h says
// why processes and why the results do not depend on their number), each task's Attempted solves sent back
// bit for bit through AttemptedCodec.
#include <functional>
#include <string>
#include <vector>

#include "solve.h"

namespace seahop::boundary_detail {

// A task's results: one or more solves (a chain of warm-started rays is one task).
using Results = std::vector<Attempted>;

// Runs task(0..n-1) on `workers` processes (1: in this process) and returns the results in task order.
// on_done(done, n) is called in this process after each finished task (progress). A worker that dies: the
// tasks it did not deliver run here.
std::vector<Results> run_batch(int n, int workers, const std::function<Results(int)>& task,
                               const std::function<void(int, int)>& on_done = {});

// Bit-exact serialisation of one task's results (exposed for the round-trip test).
std::string serialise(const Results& a);
Results deserialise(const std::string& bytes);

}  // namespace seahop::boundary_detail

#pragma once
// Parallel solves for the boundary tracers, in worker processes.
//
// Why processes, not threads: Ipopt 3.11 and Debian's MUMPS are not safe to call from several threads at
// once (MUMPS keeps Fortran state and its sequential MPI stub is global; Ipopt only became thread-safe in
// later versions, and Ipopt 3.14 still serialises MUMPS calls for that reason). Serialising only MUMPS would
// serialise the factorisations, which are most of the time. So each batch of independent solves is
// forked: worker w of W runs tasks w, w + W, ... on a copy-on-write image of the parent (the problem, the
// guesses), and sends each result back through a pipe, bit for bit (doubles as raw bytes).
//
// Why the results do not depend on the number of workers: a task depends only on its inputs, which the
// parent fixes before the batch (never on another task of the batch or on completion order), and the
// parent uses the results in task order. One worker runs the tasks in the parent process itself; the
// arithmetic is the same.
#include <functional>
#include <string>
#include <vector>

#include "boundary_solve.h"

namespace seahop::boundary_detail {

// A task's results: one or more solves (a chain of warm-started rays is one task).
using Results = std::vector<Attempted>;

// Runs task(0..n-1) on `workers` processes (1: in this process) and returns the results in task order.
// on_done(done, n) is called in this process after each finished task (progress). A worker that dies is
// replaced by running its remaining tasks here.
std::vector<Results> run_batch(int n, int workers, const std::function<Results(int)>& task,
                               const std::function<void(int, int)>& on_done = {});

// Bit-exact serialisation of one task's results (exposed for the round-trip test).
std::string serialise(const Results& a);
Results deserialise(const std::string& bytes);

}  // namespace seahop::boundary_detail

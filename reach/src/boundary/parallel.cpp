// Batches of boundary solves in forked workers (parallel.h): the wire codec of a task's results.
#include "parallel.h"

#include "seahop/ocp/trajectory_bytes.h"
#include "seahop/parallel/batch.h"

namespace seahop::boundary_detail {

namespace {

// One attempted solve: its record, the solution and the coarse apex. One field list for both directions.
struct AttemptedCodec {
  template <class IO, class A>
  static void fields(IO& io, A& a) {
    auto& r = a.record;
    io.str(r.role);
    io.raw(r.index);
    io.raw(r.angle);
    io.raw(r.ok);
    io.str(r.status);
    io.str(r.guess);
    io.raw(r.attempts);
    io.strings(r.failed_attempts);
    io.raw(r.iterations);
    io.raw(r.time_s);
    io.raw(r.apex);
    io.raw(r.apex_error);
    io.raw(r.limit_violation);
    io.raw(r.constraint_violation);
    io.raw(r.error_estimate);
    io.raw(r.intervals);
    io.raw(r.refinements);
    io.raw(r.refine_solves);
    io.str(r.accuracy_note);
    io.str(r.structure);
    auto& s = a.solution;
    io.raw(s.summary.status);
    io.str(s.summary.ipopt_status);
    io.raw(s.summary.iterations);
    io.raw(s.summary.time_s);
    io.raw(s.summary.constraint_violation);
    io.raw(s.summary.objective);
    io.template with<ocp::TrajectoryCodec>(s.trajectory);
    io.raw(s.apex);
    io.raw(s.takeoff_vy);
    io.raw(s.spring_margin);
    auto& v = s.verification;
    io.raw(v.ran);
    io.raw(v.status);
    io.raw(v.apex);
    io.raw(v.apex_error);
    io.raw(v.min_spring_length);
    io.raw(v.stance_time);
    io.raw(v.violation);
    io.raw(a.coarse_apex);
  }
};

struct ResultsCodec {
  template <class IO, class R>
  static void fields(IO& io, R& results) {
    io.template list<AttemptedCodec>(results);
  }
};

}  // namespace

std::string serialise(const Results& a) { return wire::encode<ResultsCodec>(a); }

Results deserialise(const std::string& bytes) { return wire::decode<ResultsCodec, Results>(bytes); }

std::vector<Results> run_batch(int n, int workers, const std::function<Results(int)>& task,
                               const std::function<void(int, int)>& on_done) {
  return parallel::map_in_processes<ResultsCodec>(n, workers, task, on_done);
}

}  // namespace seahop::boundary_detail

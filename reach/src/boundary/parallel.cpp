// Batches of boundary solves in forked workers (parallel.h): the bytes of a task's results.
#include "parallel.h"

#include "seahop/ocp/trajectory_bytes.h"

namespace seahop::boundary_detail {

namespace {

// One field list for both directions.
template <class IO, class A>
void fields(IO& io, A& a) {
  auto& r = a.record;
  io.str(r.role);
  io.raw(r.index);
  io.raw(r.angle);
  io.raw(r.ok);
  io.str(r.status);
  io.str(r.guess);
  io.raw(r.attempts);
  uint64_t nf = r.failed_attempts.size();
  io.raw(nf);
  r.failed_attempts.resize(nf);
  for (auto& f : r.failed_attempts) io.str(f);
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
  auto& s = a.solution;
  io.raw(s.summary.status);
  io.str(s.summary.ipopt_status);
  io.raw(s.summary.iterations);
  io.raw(s.summary.time_s);
  io.raw(s.summary.constraint_violation);
  io.raw(s.summary.objective);
  detail::trajectory_fields(io, s.trajectory);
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

}  // namespace

std::string serialise(const Results& a) {
  detail::ByteWriter w;
  w.raw(static_cast<uint64_t>(a.size()));
  for (const Attempted& x : a) fields(w, const_cast<Attempted&>(x));  // Writer only reads
  return std::move(w.out);
}

Results deserialise(const std::string& bytes) {
  detail::ByteReader r{bytes};
  uint64_t n;
  r.raw(n);
  Results a(n);
  for (Attempted& x : a) fields(r, x);
  return a;
}

std::vector<Results> run_batch(int n, int workers, const std::function<Results(int)>& task,
                               const std::function<void(int, int)>& on_done) {
  const std::vector<std::string> bytes =
      detail::run_forked_batch(n, workers, [&](int i) { return serialise(task(i)); }, on_done);
  std::vector<Results> out;
  out.reserve(n);
  for (const std::string& b : bytes) out.push_back(deserialise(b));
  return out;
}

}  // namespace seahop::boundary_detail

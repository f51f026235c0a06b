// One Ipopt solve of an Nlp: the adapter (block_tnlp.h) under the options of SolverOptions
// (ipopt_options.h), with every failure turned into a status (ipopt_status.h).
#include "seahop/ocp/ipopt_solver.h"

#include <chrono>
#include <cmath>
#include <exception>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <IpIpoptApplication.hpp>
#include <IpSolveStatistics.hpp>

#include "block_tnlp.h"
#include "ipopt_options.h"
#include "ipopt_status.h"

namespace seahop::ocp {

void retain_freed_heap_memory() {
#if defined(__GLIBC__)
  constexpr int kBytes = 256 << 20;
  mallopt(M_MMAP_THRESHOLD, kBytes);
  mallopt(M_TRIM_THRESHOLD, kBytes);
  mallopt(M_TOP_PAD, 64 << 20);
#endif
}

Summary solve(const Nlp& nlp, const SolverOptions& opt, std::vector<double>* x, Multipliers* duals,
              const Multipliers* warm) {
  Summary sum;
  const auto t0 = std::chrono::steady_clock::now();
  if (warm && !warm->fits(nlp)) warm = nullptr;
  try {
    internal::FinalPoint final_point;
    Ipopt::SmartPtr<Ipopt::TNLP> tnlp = internal::make_block_tnlp(nlp, opt, warm, &final_point);
    Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
    app->RethrowNonIpoptException(false);
    internal::set_ipopt_options(*app->Options(), opt, warm != nullptr);
    // Initialize("") reads no ipopt.opt from the working directory: results do not depend on where one runs.
    Ipopt::ApplicationReturnStatus st = app->Initialize("");
    if (st == Ipopt::Solve_Succeeded) st = app->OptimizeTNLP(tnlp);
    sum.ipopt_status = internal::status_name(st);
    sum.status = internal::map_status(st);
    if (IsValid(app->Statistics())) sum.iterations = app->Statistics()->IterationCount();
    if (!final_point.x.empty()) {
      sum.objective = final_point.objective;
      sum.constraint_violation = nlp.max_violation(final_point.x.data());
      if (x) *x = final_point.x;
      if (duals) *duals = final_point.duals;
    } else {
      sum.objective = NAN;
      sum.constraint_violation = NAN;
      if (sum.success()) sum.status = SolveStatus::numerical_error;
    }
  } catch (const std::exception& e) {
    sum.status = SolveStatus::numerical_error;
    sum.ipopt_status = std::string("exception: ") + e.what();
  } catch (...) {  // Ipopt's own exceptions do not derive from std::exception
    sum.status = SolveStatus::numerical_error;
    sum.ipopt_status = "exception";
  }
  sum.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return sum;
}

}  // namespace seahop::ocp

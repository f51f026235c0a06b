#pragma once
// Solves an Nlp (nlp.h) with Ipopt through a TNLP adapter: sparse Jacobian and Hessian assembled from the
// blocks' dense AD derivatives. Options in, Summary out (the Ceres pattern); a failed solve is a status in
// the Summary, never an exception or a crash.
#include <string>
#include <vector>

#include "seahop/ocp/nlp.h"

namespace seahop::ocp {

enum class HessianMode {
  exact,  // exact Hessian of the Lagrangian by nested-Jet AD of every block (default)
  lbfgs,  // Ipopt's limited-memory quasi-Newton approximation
};
enum class JacobianMode {
  autodiff,           // Jet AD of every block (default)
  finite_difference,  // central differences of every block (benchmark reference)
};

struct SolverOptions {
  HessianMode hessian = HessianMode::exact;
  JacobianMode jacobian = JacobianMode::autodiff;
  double tol = 1e-10;              // Ipopt tol (scaled NLP error)
  double constr_viol_tol = 1e-10;  // absolute constraint violation at convergence
  double acceptable_tol = 1e-7;
  int max_iter = 300;
  // Iterative refinement steps per KKT solve that Ipopt takes even when the first solution's residual is
  // already below its residual_ratio_max (1e-10); it refines further when it is not. Ipopt's default 1
  // costs one more MUMPS solve per right-hand side, and a MUMPS solve call has a fixed cost of its own
  // (a quarter of a boundary's time is in MUMPS' solve phase). 0: the same iterates and vertices (16-ray
  // boundaries, accel, ramp and unit limits) in 6-9 % less CPU, measured side by side.
  int min_refinement_steps = 0;
  double max_cpu_time_s = 30;
  std::string linear_solver = "mumps";  // set explicitly; Debian's Ipopt 3.11 ships MUMPS
  // MUMPS fill-reducing ordering (Ipopt mumps_pivot_order): 6 = QAMD, made for matrices with quasi-dense
  // rows. The free stance duration T enters every collocation interval, so its row and column of the KKT
  // matrix are dense; QAMD needs 14 % fewer instructions per boundary than MUMPS' automatic choice (7)
  // with the same iterates (callgrind, 16-ray boundary).
  int mumps_pivot_order = 6;
  // MUMPS workspace beyond its own estimate, in per cent (Ipopt mumps_mem_percent, default 1000). 20 gives
  // the same iterates and boundaries (byte-identical JSON on a 16-ray boundary) in 14 % less memory; Ipopt
  // doubles it and refactorises should MUMPS ever ask for more. Under AddressSanitizer, whose allocator
  // maps every block above 128 KB afresh, it cuts a boundary's system time by about a quarter.
  int mumps_mem_percent = 20;
  // MUMPS' column permutation and scaling at the analysis (Ipopt mumps_permuting_scaling, default 7: chosen
  // by MUMPS). 0 (none) gives the same iterates and vertices; side by side on the two cores, a 16-ray
  // boundary took 10-13 % less CPU with accelerated limits and the same with ramp limits. Ipopt's own
  // gradient-based NLP scaling still applies.
  int mumps_permuting_scaling = 0;
  int print_level = 0;                  // 0: silent (the banner is suppressed too)
  std::string nlp_scaling = "gradient-based";  // Ipopt nlp_scaling_method
  // Ipopt relaxes variable bounds by bound_relax_factor (1e-8 relative) while iterating and, by default,
  // clips the final point back onto them, which breaks equality constraints (a defect changes by the
  // clipped amount / h^2). We keep the point Ipopt converged at: bounds then hold to 1e-8 relative and
  // the constraints to constr_viol_tol.
  bool honor_original_bounds = false;
  double bound_relax_factor = 1e-10;  // Ipopt's default 1e-8 would let a_max = 60 be exceeded by 6e-7
  bool warm_start = false;              // smaller initial barrier for an initial guess near the solution
  double mu_init = 1e-4;                // barrier when warm_start
  // Without multipliers to start from: bound multipliers mu_init / slack (on the central path of a start
  // near the optimum) instead of Ipopt's constant 1.
  bool bound_mult_init_mu_based = false;
};

enum class SolveStatus {
  solved,              // Ipopt: Solve_Succeeded
  acceptable,          // Solved_To_Acceptable_Level
  infeasible,          // Infeasible_Problem_Detected
  max_iterations,      // Maximum_Iterations_Exceeded / Maximum_CpuTime_Exceeded
  restoration_failed,  // Restoration_Failed
  numerical_error,     // anything else (step too small, invalid number, exceptions, ...)
};
std::string to_string(SolveStatus s);

struct Summary {
  SolveStatus status = SolveStatus::numerical_error;
  std::string ipopt_status;           // Ipopt's ApplicationReturnStatus name
  int iterations = 0;
  double time_s = 0;                  // wall time of the solve
  double constraint_violation = 0;    // max bound/constraint violation of the returned point
  double objective = 0;
  bool success() const { return status == SolveStatus::solved || status == SolveStatus::acceptable; }
};

// Bound and constraint multipliers of a solution, to warm-start a neighbouring problem of the same shape.
struct Multipliers {
  std::vector<double> z_lower, z_upper, lambda;
  bool fits(const Nlp& nlp) const {
    return static_cast<int>(z_lower.size()) == nlp.num_variables() &&
           static_cast<int>(lambda.size()) == nlp.num_constraints();
  }
};

// Ipopt with MUMPS allocates and frees the factor workspace (a few MB) at every iteration; with glibc's
// defaults each such block is mmap'ed and unmapped again, or trimmed off the heap top, so every iteration
// pays page faults (measured: 23,000 minor faults and ~10 % of a 64-point boundary's time). This keeps freed
// memory in the process instead (mmap and trim thresholds raised to 256 MiB). It changes a process-wide
// allocator setting, so the library never calls it by itself: the seahop CLI and the benchmarks call it
// once at start-up, and a program of one's own may. No-op without glibc.
void retain_freed_heap_memory();

// Solves from nlp.initial(); *x receives the final iterate (also after a failure, if Ipopt returned one),
// *duals (if given) its multipliers. With `warm` multipliers that fit the problem, Ipopt starts from them
// (warm_start_init_point): a neighbouring problem then needs a few iterations instead of tens.
Summary solve(const Nlp& nlp, const SolverOptions& options, std::vector<double>* x, Multipliers* duals = nullptr,
              const Multipliers* warm = nullptr);

}  // namespace seahop::ocp

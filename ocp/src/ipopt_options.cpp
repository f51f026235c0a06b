#include "ipopt_options.h"

namespace seahop::ocp::internal {

void set_ipopt_options(Ipopt::OptionsList& o, const SolverOptions& opt, bool warm) {
  o.SetStringValue("sb", "yes");  // no banner
  o.SetIntegerValue("print_level", opt.print_level);
  o.SetStringValue("linear_solver", opt.linear_solver);
  if (opt.linear_solver == "mumps") {
    o.SetIntegerValue("mumps_pivot_order", opt.mumps_pivot_order);
    o.SetIntegerValue("mumps_mem_percent", opt.mumps_mem_percent);
    o.SetIntegerValue("mumps_permuting_scaling", opt.mumps_permuting_scaling);
  }
  o.SetNumericValue("tol", opt.tol);
  o.SetNumericValue("constr_viol_tol", opt.constr_viol_tol);
  o.SetNumericValue("acceptable_tol", opt.acceptable_tol);
  o.SetIntegerValue("max_iter", opt.max_iter);
  o.SetIntegerValue("min_refinement_steps", opt.min_refinement_steps);
  o.SetStringValue("nlp_scaling_method", opt.nlp_scaling);
  o.SetStringValue("honor_original_bounds", opt.honor_original_bounds ? "yes" : "no");
  o.SetNumericValue("bound_relax_factor", opt.bound_relax_factor);
  o.SetNumericValue("max_cpu_time", opt.max_cpu_time_s);
  o.SetStringValue("hessian_approximation", opt.hessian == HessianMode::exact ? "exact" : "limited-memory");
  if (opt.warm_start || warm) {
    o.SetNumericValue("mu_init", opt.mu_init);
    o.SetNumericValue("bound_push", 1e-6);
    o.SetNumericValue("bound_frac", 1e-6);
    if (!warm && opt.bound_mult_init_mu_based) o.SetStringValue("bound_mult_init_method", "mu-based");
  }
  if (warm) {  // primal-dual warm start from a neighbouring solution
    o.SetStringValue("warm_start_init_point", "yes");
    o.SetNumericValue("warm_start_bound_push", 1e-9);
    o.SetNumericValue("warm_start_bound_frac", 1e-9);
    o.SetNumericValue("warm_start_slack_bound_push", 1e-9);
    o.SetNumericValue("warm_start_slack_bound_frac", 1e-9);
    o.SetNumericValue("warm_start_mult_bound_push", 1e-9);
  }
}

}  // namespace seahop::ocp::internal

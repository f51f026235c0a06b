#pragma once
// SolverOptions (ipopt_solver.h) as Ipopt options. Private to the ocp module.
#include <IpOptionsList.hpp>

#include "seahop/ocp/ipopt_solver.h"

namespace seahop::ocp::internal {

// `warm`: the solve starts from multipliers of a neighbouring solution (warm_start_init_point).
void set_ipopt_options(Ipopt::OptionsList& o, const SolverOptions& opt, bool warm);

}  // namespace seahop::ocp::internal

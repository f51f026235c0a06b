#pragma once
// Ipopt's return status in the solver's own terms. Private to the ocp module.
#include <string>

#include <IpReturnCodes.hpp>

#include "seahop/ocp/ipopt_solver.h"

namespace seahop::ocp::internal {

// The enumerator's name, as Ipopt spells it (Summary::ipopt_status).
std::string status_name(Ipopt::ApplicationReturnStatus s);
SolveStatus map_status(Ipopt::ApplicationReturnStatus s);

}  // namespace seahop::ocp::internal

#pragma once
// The Ipopt TNLP adapter of an Nlp (nlp.h). Private to the ocp module.
#include <cmath>
#include <vector>

#include <IpSmartPtr.hpp>
#include <IpTNLP.hpp>

#include "seahop/ocp/ipopt_solver.h"
#include "seahop/ocp/nlp.h"

namespace seahop::ocp::internal {

// What Ipopt handed to the adapter at the end of a solve.
struct FinalPoint {
  std::vector<double> x;  // empty: Ipopt never got that far
  Multipliers duals;
  double objective = NAN;
};

// An adapter that solves `nlp` from nlp.initial() (and from `warm` multipliers, if given; they must fit nlp)
// and writes the final point into *out. nlp, warm and out must outlive it.
Ipopt::SmartPtr<Ipopt::TNLP> make_block_tnlp(const Nlp& nlp, const SolverOptions& opt, const Multipliers* warm,
                                             FinalPoint* out);

}  // namespace seahop::ocp::internal

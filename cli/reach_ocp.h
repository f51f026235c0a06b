#pragma once
// `seahop reach --method ocp`: the true reachable-apex boundary by optimal control (reach/boundary.h).
// cmd_reach.cpp lists both functions as the "ocp" method of `reach`, so it dispatches `--method ocp` here
// without knowing about the OCP.

namespace CLI {
class App;
}

namespace seahop::cli {

struct ReachArgs;

// Adds the OCP options to the `reach` subcommand: --limits accel|ramp|unit, --trace rays|sweep|both, --points N, --intervals N,
// --scheme hermite-simpson|trapezoid, --hessian exact|lbfgs, --probe on|off, --compare-grid N_T0xN_A,
// --step-length on|off, --refine on|off, --refine-budget N. (--spring-limit, --apex, --alpha-td, --out,
// --json and the parameter options are the shared ones of `reach`.)
void add_reach_ocp_options(CLI::App* reach_cmd);

// Traces the boundary and writes DIR/boundary.json and DIR/boundary.svg. Bad options throw InputError
// naming the option (exit code 2); numerical failures are statuses inside boundary.json.
void run_reach_ocp(const ReachArgs& args);

}  // namespace seahop::cli

#pragma once
// Current-step response of Hopper B standing on the ground (paper Fig. 14). At rest the frame sits on the
// ball screw's lower end stop (L_a = 0, no current) with the spring carrying the sprung mass; a current step
// drives the actuator up for `duration`, then the current returns to zero and the frame's momentum pulls
// the spring to its stop: the short airborne phase. Both ends of the screw travel are inelastic stops.
#include <string>
#include <vector>

#include "seahop/models/hopper_b/dynamics.h"

namespace seahop {

struct HopperBStepOptions {
  double current = 5.0;     // step height [A] (zero before and after)
  double duration = 0.2;    // how long the step is applied [s]
  double total_time = 0.5;  // simulated time [s]
  double dt = 1e-5;         // RK4 step [s]; the step's end is a breakpoint the integrator stops at
  double output_dt = 5e-4;  // sample spacing of the returned trajectory [s]
  HopperBForm form = HopperBForm::lagrangian;
};

struct HopperBSample {
  double t = 0;            // [s]
  double La = 0, q = 0;    // ball-screw travel, nut height (= spring length in stance) [m]
  double La_dot = 0, q_dot = 0;  // [m/s]
  double body = 0;         // frame height relative to standing with La = 0 and the spring on its stop [m]
  double foot = 0;         // foot height above the ground [m] (> 0 airborne)
  double current = 0;      // delivered current after the voltage and drive limits [A]
  double energy = 0;       // T + V [J]
};

// integration_failed: the state became non-finite (the samples stop before it); invalid_options also covers
// a run longer than kMaxHopperBSteps RK4 steps (the step budget: no run spins for minutes).
enum class HopperBStepStatus { ok, bottomed_out, invalid_options, integration_failed };
constexpr double kMaxHopperBSteps = 2e7;
const char* to_string(HopperBStepStatus s);

struct HopperBStepResult {
  HopperBStepStatus status = HopperBStepStatus::ok;
  double holding_current = 0;  // M_T g / (N_bs eta K_t): the least current that lifts the frame [A]
  double airborne_time = 0;    // total time with the foot off the ground [s]
  double peak_La_dot = 0;      // [m/s]
  double max_foot = 0;         // highest foot clearance [m]
  std::vector<HopperBSample> samples;
};

// Static standing equilibrium: L_a = 0, spring carrying M1 g (returns the state; q may be below L_kmin).
// With zero current the screw's lower stop holds the frame; with holding_current the actuator does.
HopperBState<double> hopper_b_standing(const HopperBParams& p);
double hopper_b_holding_current(const HopperBParams& p);

HopperBStepResult hopper_b_step(const HopperBParams& p, const HopperBStepOptions& opt);

// d/dt of the state with the screw's end stops: a stop takes whatever would drive L_a past it (L_a locked,
// q'' = Q_q / M1 from the mass matrix's second row).
HopperBState<double> hopper_b_rhs_with_stops(const HopperBState<double>& s, double i_cmd, const HopperBParams& p,
                                             HopperBForm form = HopperBForm::lagrangian);
// Puts L_a back inside [0, La_max] after a step; an arrival is inelastic on L_a, keeping the generalised
// momentum of q (M_T L_a' + M1 q'), so q' jumps by (M_T / M1) L_a'. Returns true at an arrival.
bool hopper_b_apply_stops(HopperBState<double>& s, const HopperBParams& p);

}  // namespace seahop

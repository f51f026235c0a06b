#pragma once
// SLIP actuator limits derived from the Hopper B hardware (motor, ball screw, supply): the bridge from the
// parts list (Table IV) to the reachability presets' v_max and a_max (Table II, "worst case").
#include <nlohmann/json_fwd.hpp>

#include "seahop/models/hopper_b/params.h"

namespace seahop {

struct HopperBLimits {
  double force_max = 0;         // N_bs eta K_t i_max [N]
  double v_no_load = 0;         // eta_mc V_s / (K_t N_bs): speed where the back-EMF eats the supply [m/s]
  // Speed up to which the drive still delivers i_max: R_m i_max + K_t N_bs v = eta_mc V_s [m/s].
  double v_max = 0;
  // L_a'' at v_max, full current, spring fully compressed (largest opposing spring force), friction
  // opposing: the acceleration the actuator achieves "regardless of the spring compression" [m/s^2].
  double a_max = 0;
  double spring_force_max = 0;  // k (L_k0 - L_kmin) [N]
};

HopperBLimits hopper_b_limits(const HopperBParams& p);
nlohmann::json to_json(const HopperBLimits& l);

}  // namespace seahop

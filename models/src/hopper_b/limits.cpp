#include "seahop/models/hopper_b/limits.h"

#include <nlohmann/json.hpp>

#include "seahop/models/hopper_b/dynamics.h"

namespace seahop {

HopperBLimits hopper_b_limits(const HopperBParams& p) {
  HopperBLimits l;
  l.force_max = p.force_per_amp() * p.i_max;
  l.v_no_load = p.eta_mc * p.V_s / (p.K_t * p.N_bs());
  l.v_max = (p.eta_mc * p.V_s - p.R_m * p.i_max) / (p.K_t * p.N_bs());
  if (l.v_max < 0) l.v_max = 0;  // the supply cannot even push i_max at stall
  l.spring_force_max = p.k * (p.L_k0 - p.Lk_min());
  // The worst state from the one set of equations: most compressed spring, moving at v_max (so friction
  // opposes and the voltage limit just allows i_max).
  HopperBState<double> s;
  s << 0.0, p.Lk_min(), l.v_max, 0.0;
  l.a_max = hopper_b_rhs(s, p.i_max, p)[kLaDot];
  return l;
}

nlohmann::json to_json(const HopperBLimits& l) {
  return {{"force_max_N", l.force_max},
          {"v_no_load_m_per_s", l.v_no_load},
          {"v_max", l.v_max},
          {"a_max", l.a_max},
          {"spring_force_max_N", l.spring_force_max}};
}

}  // namespace seahop

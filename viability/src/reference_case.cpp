// The passive SLIP reference case (reference_case.h).
#include "seahop/viability/reference_case.h"

#include <cmath>

#include "seahop/models/simulator.h"

namespace seahop::viability {

Params reference_slip() {
  Params p = preset("initial");
  set_param(p, "M", 80);
  set_param(p, "m_f", 0);
  set_param(p, "k", 8200);
  set_param(p, "L0", 1);
  set_param(p, "L_f", 0);
  set_param(p, "L_k0", 1);
  set_param(p, "La_min", 0);
  set_param(p, "g", 9.81);
  set_param(p, "t_max", 5);  // the reference gives each phase up to 5 s
  validate(p, "the reference SLIP");
  return p;
}

ViabilityOptions reference_slip_options(const Params& p) {
  ViabilityOptions o;
  o.coords = Coords::energy;
  o.axis0 = {apex_energy(p, 5.5, 0.85)};
  o.axis1 = linspace(0.1, 1, 181);
  o.axis1.pop_back();
  for (double aoa : linspace(-10.0 / 180 * M_PI, 70.0 / 180 * M_PI, 161)) o.alpha_td.push_back(M_PI / 2 + aoa);
  o.motion = MotionClass::none;
  o.edges = EdgeRule::clamp;
  o.spring_limit = false;
  return o;
}

}  // namespace seahop::viability

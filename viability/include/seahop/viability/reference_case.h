#pragma once
// The passive SLIP case of Heim & Sprowitz ("Beyond Basins of Attraction: quantifying robustness of natural
// dynamics", IEEE Trans. Robotics 2019), as their grid code's regression case sets it up: mass 80 kg,
// stiffness 8200 N/m, leg 1 m, no foot mass, no actuator; the states are s = m g y / E on
// linspace(0.1, 1, 181) without its last value, at the apex energy of 0.85 m and 5.5 m/s; the actions are 161
// angles of attack from -10 to 70 deg from the vertical (alpha_td = 90 deg + the angle); a next state beyond
// the grid counts as the edge node; no terrain. The test and the benchmark of the viability module run it.
#include "seahop/models/params.h"
#include "seahop/viability/viability.h"

namespace seahop::viability {

Params reference_slip();
ViabilityOptions reference_slip_options(const Params& p);

}  // namespace seahop::viability

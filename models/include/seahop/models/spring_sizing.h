#pragma once
// Design sizing (paper Sec. III, eq. 8): the spring stores the potential energy of a vertical hop,
//     M_s g (dX_hop + dL_max) = 1/2 k dL_max^2   ->   k = 2 M_s g (dX_hop + dL_max) / dL_max^2.
// Any one of the four design quantities can be solved for from the other three.
#include <optional>
#include <string>

#include <nlohmann/json_fwd.hpp>

namespace seahop {

// Eq. (8) as an energy balance [J]: zero when the spring (rate k, deflected by dL) holds exactly the
// potential energy of lifting the sprung mass Ms through hop + dL. The one definition the solvers are checked by.
template <class T>
T spring_sizing_balance(const T& Ms, const T& g, const T& hop, const T& dL, const T& k) {
  return Ms * g * (hop + dL) - 0.5 * k * dL * dL;
}

struct SpringSizing {
  std::optional<double> sprung_mass;  // M_s [kg]
  std::optional<double> hop;          // dX_hop [m]
  std::optional<double> deflection;   // dL_max [m]
  std::optional<double> rate;         // k [N/m]
  double g = 9.81;                    // [m/s^2]
};

struct SpringSizingResult {
  double sprung_mass = 0, hop = 0, deflection = 0, rate = 0, g = 0;
  std::string solved_for;  // "rate" | "sprung_mass" | "hop" | "deflection"
  double stored_energy = 0;  // 1/2 k dL^2 [J]
};

// Exactly one of the four must be missing (given values: positive and finite, hop >= 0); throws InputError
// naming the option otherwise (`--rate`, `--sprung-mass`, `--hop`, `--deflection`, `--g`).
SpringSizingResult size_spring(const SpringSizing& in);

nlohmann::json to_json(const SpringSizingResult& r);

}  // namespace seahop

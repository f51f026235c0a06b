#pragma once
// Parameters of the actuated lossy SLIP (paper Tables I-III, conventions in docs/model.md §1-3).
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

namespace seahop {

struct Params {
  double M = 7.5;        // body mass [kg]
  double m_f = 1.0;      // foot mass [kg]
  double k = 2000.0;     // spring stiffness [N/m]
  double L0 = 0.5;       // flight leg length (L_a = 0, spring on its stop) [m]
  double L_f = 0.37;     // fixed part of the leg [m]
  double L_k0 = 0.13;    // spring rest length [m]
  double g = 9.81;       // gravity [m/s^2]
  double v_max = 0.5;    // actuator speed limit [m/s]
  double a_max = 10.0;   // actuator acceleration limit [m/s^2]
  double La_min = -0.1;  // actuator travel, lower end [m]
  double La_max = 0.1;   // actuator travel, upper end [m]
  double Lk_min = 0.0;   // spring-travel limit (shortest spring) [m]
  double t_max = 2.0;    // longest stance before "stance_timeout" [s]

  // The spring's hard stop: the resting leg with L_a = 0 is L0 long.
  double Lk_max() const { return L0 - L_f; }
  // p = L_k0 - L_kmax (docs/model.md §1).
  double precompression() const { return L_k0 - Lk_max(); }
  double total_mass() const { return M + m_f; }
};

// Preset names: "initial", "new", "symmetry", "hopper-b" (the SLIP view of Hopper B, Tables IV-V).
const std::vector<std::string>& preset_names();
// Throws InputError naming the preset and listing the known ones.
Params preset(const std::string& name);

// The settable keys, in the order of the documentation (plus "precompression").
const std::vector<std::string>& param_keys();
// "KEY [LO, HI] UNIT, ..." for --help and the docs: the range each key accepts.
std::string param_key_help();
// Sets one key; "precompression" sets L_k0 = L0 - L_f + value. Throws InputError for an unknown key or a
// value outside the key's range (non-finite values included).
void set_param(Params& p, const std::string& key, double value);
double get_param(const Params& p, const std::string& key);
// The SI unit of a parameter key ("kg", "N/m", "m", ...; "" for an unknown key), for labels.
const char* param_unit(const std::string& key);

// Throws InputError naming the first offending key: non-positive masses/stiffness/lengths, L_f >= L0,
// La_min > La_max, Lk_min >= L_kmax, NaN, ... `where` prefixes the message (a file name, "--set", ...).
void validate(const Params& p, const std::string& where = "parameters");

nlohmann::json to_json(const Params& p);

}  // namespace seahop

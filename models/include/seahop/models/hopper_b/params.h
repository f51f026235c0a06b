#pragma once
// Parameters of Hopper B, the ball-screw series-elastic leg constrained to vertical motion (paper Sec. III,
// Tables IV and V; conventions in docs/model.md §5). SI units throughout; the pitch is in metres per revolution.
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "seahop/models/params.h"

namespace seahop {

struct HopperBParams {
  // Table IV (expected properties). M_Fr is set so that the sprung mass M_T + M_n equals Table V's
  // identified 8.6 kg (Table IV's components add up to 7.946 kg; cables and encoders make the difference).
  double M_m = 0.30;     // motor mass [kg]
  double M_c = 0.022;    // coupler mass [kg]
  double M_Fr = 7.894;   // frame mass [kg] (Table IV: 7.310; see above)
  double M_bs = 0.084;   // ball-screw mass [kg]
  double M_n = 0.30;     // nut mass [kg] (Table V's identified 0.3; Table IV expected 0.23)
  double J_m = 3.33e-6;  // motor inertia [kg m^2]
  double J_c = 1.18e-6;  // coupler inertia [kg m^2]
  double J_bs = 0.65e-6; // ball-screw inertia [kg m^2]
  double pitch = 0.002;  // ball-screw lead [m/rev] (2 or 5 mm)
  double K_t = 0.0276;   // torque constant [N m/A]
  double R_m = 0.386;    // motor resistance [ohm]
  double eta = 0.9;      // ball-screw efficiency [-]
  double V_s = 37.6;     // supply voltage used in all tests [V] (Sec. IV)
  double eta_mc = 0.9;   // motor voltage efficiency [-]
  double i_max = 10.0;   // drive current limit [A] (not in the paper: an assumption, see docs/hopper_b.md)
  // Table V (identified) and the spring.
  double k = 985.0;             // spring stiffness [N/m]
  double L_k0 = 0.20;           // spring free length [m] (the 20 cm spring of most tests)
  double precompression = 0.025;// L_k0 - L_kmax [m]
  double travel = 0.16;         // largest leg displacement (spring travel from its stop) [m]
  double L0 = 0.46;             // leg length with L_a = 0 and the spring on its stop [m]
  double La_max = 0.2;          // ball-screw travel, from its lower end stop L_a = 0 [m] (an assumption)
  // Friction: viscous + Coulomb on each coordinate. The spring values give Table V's zeta = 0.13; the
  // actuator values are assumptions (the paper gives none).
  double c_k = 23.9;   // spring viscous damping [N s/m]
  double F_k = 2.0;    // spring Coulomb friction [N]
  double c_a = 10.0;   // actuator (ball-screw) viscous friction [N s/m]
  double F_a = 5.0;    // actuator Coulomb friction [N]
  double added_mass = 0.0;  // load on the frame over the base configuration [kg]
  double g = 9.81;          // gravity [m/s^2]

  double N_bs() const;             // ball-screw ratio 2 pi / P [rad/m]
  double M_T() const;              // everything that moves with L_a + L_k: M_m + M_c + M_Fr + M_bs + load [kg]
  double J_reflected() const;      // N_bs^2 (J_m + J_c + J_bs): rotor inertia seen on L_a [kg]
  double M1() const;               // M_T + M_n [kg]
  double M2() const;               // M_T + N_bs^2 (J_m + J_c + J_bs) [kg]
  double Lk_max() const { return L_k0 - precompression; }  // the spring's stop [m]
  double Lk_min() const { return Lk_max() - travel; }      // most compressed spring [m]
  double force_per_amp() const;    // F_A / i = N_bs eta K_t [N/A]
};

// Preset "hopper-b" with the 2 mm (default) or 5 mm pitch; throws InputError for any other pitch.
HopperBParams hopper_b_preset(double pitch_mm = 2.0);

// "KEY [LO, HI] UNIT, ..." for --help and the docs: the range each key accepts.
std::string hopper_b_key_help();
// The settable keys (YAML / --set), in declaration order.
const std::vector<std::string>& hopper_b_keys();
void set_hopper_b_param(HopperBParams& p, const std::string& key, double value);  // InputError if unknown
double get_hopper_b_param(const HopperBParams& p, const std::string& key);
// Reads a YAML mapping of keys (any subset) over `base`. InputError names the file, line and key.
HopperBParams load_hopper_b_config(const std::string& path, const HopperBParams& base);
// The preset of `pitch_mm`, then the YAML file `config` (if any), then KEY=VALUE overrides, then
// `added_mass` on top of the configured one, validated: the one entry point of the hopper-b commands.
HopperBParams resolve_hopper_b_params(double pitch_mm, const std::string& config,
                                      const std::vector<std::string>& overrides, double added_mass);
// InputError naming the first bad key (non-positive masses, pitch, supply, negative friction, ...).
void validate(const HopperBParams& p, const std::string& where = "hopper-b parameters");
nlohmann::json to_json(const HopperBParams& p);

// The SLIP parameters this hardware corresponds to (docs/model.md §3 `hopper-b`): M = sprung mass, the spring,
// the leg geometry, and v_max / a_max from hopper_b_limits(). No foot mass (Table IV: TBD).
Params hopper_b_slip_params(const HopperBParams& p);

}  // namespace seahop

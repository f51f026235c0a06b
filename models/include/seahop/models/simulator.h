#pragma once
// One apex-to-apex step of the actuated lossy SLIP (docs/model.md §1): flight to touchdown, the event-located
// stance under a prescribed L_a(t), take-off and flight to the next apex.
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "seahop/models/actuator.h"
#include "seahop/models/dynamics.h"
#include "seahop/models/params.h"

namespace seahop {

enum class StepStatus { ok, no_touchdown, fell, stance_timeout, no_flight };
std::string to_string(StepStatus s);

struct StepOptions {
  double rtol = 1e-10;          // relative tolerance of the adaptive integrator
  double atol = 1e-12;          // absolute tolerance
  double event_tol = 1e-13;     // event times located to this [s]
  bool record_trajectory = false;
};

// Touchdown from an apex [xdot, y] of the system COM with leg angle alpha_td [rad].
struct Touchdown {
  bool ok = false;              // false: the apex is below the touchdown height (no_touchdown)
  Vec4<double> state;           // stance state [L, L', alpha, alpha'] just after touchdown
  double flight_time = 0;       // apex -> touchdown [s]
  double x_com_from_apex = 0;   // horizontal COM travel apex -> touchdown [m]
  double energy_lost = 0;       // 1/2 m_f |v_TD|^2 [J]
};
Touchdown touchdown(const Params& p, double xdot, double y, double alpha_td);

struct StanceSample {
  double t, L, Ldot, alpha, alphadot, La, Lk;
};

struct StepResult {
  StepStatus status = StepStatus::ok;
  double alpha_td = 0;                    // [rad]
  double xdot_in = 0, y_in = 0;           // apex in [m/s], [m]
  double x = 0, xdot = 0, y = 0;          // next apex (x from the TD foothold) [m], [m/s], [m]
  Vec4<double> td_state = Vec4<double>::Zero();  // stance state at TD
  Vec4<double> to_state = Vec4<double>::Zero();  // stance state at TO (body)
  double La_takeoff = 0;                  // L_a at take-off [m]
  bool takeoff_by_jump = false;           // an actuator jump put the spring past its stop
  double stance_time = 0;                 // [s]
  double min_spring_length = 0;           // min L_k over the stance [m]
  bool bottomed_out = false;              // min L_k < Lk_min
  double lost_touchdown = 0, lost_takeoff = 0, actuator_work = 0;  // [J]
  int rhs_evaluations = 0;
  std::vector<StanceSample> trajectory;   // when StepOptions::record_trajectory
};

// Mechanical energy of the system at an apex [J] (COM speed xdot, height y).
double apex_energy(const Params& p, double xdot, double y);

StepResult apex_step(const Params& p, double xdot, double y, double alpha_td, const ActuatorProfile& La,
                     const StepOptions& opt = {});

// The JSON contract of `seahop apex --json` (angles in degrees).
nlohmann::json to_json(const StepResult& r);
// Stance trajectory as CSV (header: t_s,L_m,Ldot_mps,alpha_deg,alphadot_degps,La_m,Lk_m).
std::string trajectory_csv(const StepResult& r);

// Neutral touchdown angle: with L_a = 0 the next apex speed equals xdot (bracketed root solve).
struct NeutralResult {
  bool ok = false;
  double alpha_td = 0;  // [rad]
  std::string message;  // why not, when !ok
};
NeutralResult neutral_touchdown_angle(const Params& p, double xdot, double y, double tol_rad = 1e-10);

}  // namespace seahop

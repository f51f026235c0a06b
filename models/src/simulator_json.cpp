// The JSON contract of one apex-to-apex step (`seahop apex --json`, docs/json.md); scripts depend on these keys.
#include <nlohmann/json.hpp>

#include "seahop/base/io.h"
#include "seahop/models/simulator.h"

namespace seahop {

namespace {
nlohmann::json state_json(const Vec4<double>& s) {
  return {{"L", s[kL]}, {"Ldot", s[kLdot]}, {"alpha_deg", s[kAlpha] * 180 / M_PI},
          {"alphadot_deg_per_s", s[kAlphaDot] * 180 / M_PI}};
}
}  // namespace

nlohmann::json to_json(const StepResult& r) {
  nlohmann::json j;
  const bool ok = r.status == StepStatus::ok;
  const bool had_stance = r.status != StepStatus::no_touchdown;
  j["status"] = to_string(r.status);
  j["alpha_td_deg"] = r.alpha_td * 180 / M_PI;
  j["apex_in"] = {{"xdot", r.xdot_in}, {"y", r.y_in}};
  j["apex_out"] = ok ? nlohmann::json{{"x", r.x}, {"xdot", r.xdot}, {"y", r.y}}
                     : nlohmann::json{{"x", nullptr}, {"xdot", nullptr}, {"y", nullptr}};
  j["stance_time"] = had_stance ? finite_or_null(r.stance_time) : nlohmann::json();
  j["min_spring_length"] = had_stance ? finite_or_null(r.min_spring_length) : nlohmann::json();
  j["bottomed_out"] = had_stance && r.bottomed_out;
  j["energy"] = {{"lost_touchdown", had_stance ? finite_or_null(r.lost_touchdown) : nlohmann::json()},
                 {"lost_takeoff", ok || r.status == StepStatus::no_flight ? finite_or_null(r.lost_takeoff)
                                                                          : nlohmann::json()},
                 {"actuator_work", had_stance ? finite_or_null(r.actuator_work) : nlohmann::json()}};
  if (had_stance) {
    j["touchdown_state"] = state_json(r.td_state);
    j["takeoff_state"] = state_json(r.to_state);
    j["La_takeoff"] = r.La_takeoff;
    j["takeoff_by_jump"] = r.takeoff_by_jump;
  }
  return j;
}

}  // namespace seahop

#include "seahop/models/hopper_b/params.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "seahop/base/input_file.h"
#include "seahop/base/errors.h"
#include "seahop/models/hopper_b/limits.h"
#include "seahop/base/validate.h"

namespace seahop {
namespace {

struct HopperBField {
  const char* key;
  double HopperBParams::*member;
  Range range;  // physically meaningful values for a ball-screw series-elastic leg
};

// One table drives set/get/json/ranges.
const HopperBField kHopperBFields[] = {
    {"M_m", &HopperBParams::M_m, {0.0, 1e3, "kg"}},
    {"M_c", &HopperBParams::M_c, {0.0, 1e3, "kg"}},
    {"M_Fr", &HopperBParams::M_Fr, {0.0, 1e4, "kg"}},
    {"M_bs", &HopperBParams::M_bs, {0.0, 1e3, "kg"}},
    {"M_n", &HopperBParams::M_n, {0.0, 1e3, "kg"}},
    {"J_m", &HopperBParams::J_m, {0.0, 1.0, "kg m^2"}},
    {"J_c", &HopperBParams::J_c, {0.0, 1.0, "kg m^2"}},
    {"J_bs", &HopperBParams::J_bs, {0.0, 1.0, "kg m^2"}},
    {"pitch", &HopperBParams::pitch, {1e-4, 0.1, "m/rev"}},
    {"K_t", &HopperBParams::K_t, {1e-4, 10.0, "N m/A"}},
    {"R_m", &HopperBParams::R_m, {1e-4, 1e3, "ohm"}},
    {"eta", &HopperBParams::eta, {0.0, 1.0, "", true}},
    {"V_s", &HopperBParams::V_s, {0.0, 1e4, "V", true}},
    {"eta_mc", &HopperBParams::eta_mc, {0.0, 1.0, "", true}},
    {"i_max", &HopperBParams::i_max, {0.0, 1e3, "A", true}},
    {"k", &HopperBParams::k, {1.0, 1e7, "N/m"}},
    {"L_k0", &HopperBParams::L_k0, {0.0, 10.0, "m", true}},
    {"precompression", &HopperBParams::precompression, {0.0, 10.0, "m"}},
    {"travel", &HopperBParams::travel, {0.0, 10.0, "m", true}},
    {"L0", &HopperBParams::L0, {0.0, 10.0, "m", true}},
    {"La_max", &HopperBParams::La_max, {0.0, 10.0, "m", true}},
    {"c_k", &HopperBParams::c_k, {0.0, 1e5, "N s/m"}},
    {"F_k", &HopperBParams::F_k, {0.0, 1e5, "N"}},
    {"c_a", &HopperBParams::c_a, {0.0, 1e5, "N s/m"}},
    {"F_a", &HopperBParams::F_a, {0.0, 1e5, "N"}},
    {"added_mass", &HopperBParams::added_mass, {0.0, 1e4, "kg"}},
    {"g", &HopperBParams::g, {0.1, 100.0, "m/s^2"}},
};

std::string known_hopper_b_keys() {
  std::string s;
  for (const auto& f : kHopperBFields) s += std::string(s.empty() ? "" : ", ") + f.key;
  return s + ", M (sprung mass, sets M_Fr)";
}

}  // namespace

double HopperBParams::N_bs() const { return 2.0 * M_PI / pitch; }
double HopperBParams::M_T() const { return M_m + M_c + M_Fr + M_bs + added_mass; }
double HopperBParams::J_reflected() const { return N_bs() * N_bs() * (J_m + J_c + J_bs); }
double HopperBParams::M1() const { return M_T() + M_n; }
double HopperBParams::M2() const { return M_T() + J_reflected(); }
double HopperBParams::force_per_amp() const { return N_bs() * eta * K_t; }

HopperBParams hopper_b_preset(double pitch_mm) {
  if (!(pitch_mm == 2.0 || pitch_mm == 5.0))
    throw InputError("hopper-b: ball-screw pitch " + format_value(pitch_mm) + " mm: expected 2 or 5 (Table IV)");
  HopperBParams p;
  p.pitch = pitch_mm * 1e-3;
  return p;
}

const std::vector<std::string>& hopper_b_keys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> k;
    for (const auto& f : kHopperBFields) k.emplace_back(f.key);
    k.emplace_back("M");
    return k;
  }();
  return keys;
}

std::string hopper_b_key_help() {
  std::string s;
  for (const auto& f : kHopperBFields) s += std::string(s.empty() ? "" : ", ") + f.key + " " + f.range.text();
  return s;
}

void set_hopper_b_param(HopperBParams& p, const std::string& key, double value) {
  if (key == "M") {  // the sprung mass (the SLIP's M, a drop fit's M): set through the frame mass
    check_range(value, "hopper-b parameter 'M'", {1e-3, 1e4, "kg"});
    p.M_Fr = value - (p.M_m + p.M_c + p.M_bs + p.M_n);
    if (p.M_Fr < 0)
      throw InputError("hopper-b parameter 'M' = " + format_value(value) + " kg: expected at least the motor, "
                       "coupler, screw and nut masses (" + format_value(value - p.M_Fr) + " kg)");
    return;
  }
  for (const auto& f : kHopperBFields)
    if (key == f.key) {
      p.*(f.member) = check_range(value, "hopper-b parameter '" + key + "'", f.range);
      return;
    }
  throw InputError("unknown hopper-b parameter '" + printable(key) + "' (expected one of: " + known_hopper_b_keys() + ")");
}

double get_hopper_b_param(const HopperBParams& p, const std::string& key) {
  if (key == "M") return p.M_m + p.M_c + p.M_Fr + p.M_bs + p.M_n;
  for (const auto& f : kHopperBFields)
    if (key == f.key) return p.*(f.member);
  throw InputError("unknown hopper-b parameter '" + printable(key) + "' (expected one of: " + known_hopper_b_keys() + ")");
}

HopperBParams load_hopper_b_config(const std::string& path, const HopperBParams& base) {
  HopperBParams p = base;
  for (const auto& e : read_yaml_mapping(path, "hopper-b parameter keys to numbers")) {
    if (e.key == "preset") {  // fitted.yaml names the preset it refines; hopper-b has only its own
      if (e.value != "hopper-b") throw InputError(e.where + ": '" + e.value + "': hopper-b reads only preset hopper-b");
      continue;
    }
    apply_yaml_entry(e, [&] { set_hopper_b_param(p, e.key, parse_number(e.value, e.where)); });
  }
  return p;
}

void validate(const HopperBParams& p, const std::string& where) {
  auto fail = [&](const std::string& key, const std::string& expected) {
    throw InputError(where + ": parameter '" + key + "' = " + format_value(get_hopper_b_param(p, key)) +
                     ": expected " + expected);
  };
  for (const auto& f : kHopperBFields)
    if (!f.range.contains(p.*(f.member))) fail(f.key, "a value in " + f.range.text());
  for (const char* key : {"M_m", "M_c", "M_Fr", "M_bs", "M_n", "J_m", "J_c", "J_bs", "added_mass", "c_k", "F_k",
                          "c_a", "F_a"})
    if (get_hopper_b_param(p, key) < 0) fail(key, "a non-negative value");
  for (const char* key : {"pitch", "K_t", "R_m", "eta", "V_s", "eta_mc", "i_max", "k", "L_k0", "travel", "L0", "La_max", "g"})
    if (get_hopper_b_param(p, key) <= 0) fail(key, "a positive value");
  if (p.M_T() <= 0) fail("M_Fr", "a positive frame mass (M_T > 0)");
  // SI units: a lead or a length given in mm would pass the sign checks and silently give nonsense.
  if (p.pitch > 0.05) fail("pitch", "a ball-screw lead in (0, 0.05] m/rev (SI units: 2 mm is 0.002)");
  for (const char* key : {"L_k0", "travel", "L0", "La_max", "precompression"})
    if (get_hopper_b_param(p, key) > 5) fail(key, "a length in metres, at most 5 m (SI units: 20 mm is 0.02)");
  if (p.eta > 1) fail("eta", "an efficiency in (0, 1]");
  if (p.eta_mc > 1) fail("eta_mc", "an efficiency in (0, 1]");
  if (p.precompression < 0 || p.precompression >= p.L_k0) fail("precompression", "0 <= precompression < L_k0");
  if (p.travel >= p.Lk_max()) fail("travel", "travel < L_k0 - precompression (the spring cannot go below zero)");
  if (p.L0 <= p.Lk_max()) fail("L0", "L0 > L_k0 - precompression (room for the fixed leg part)");
}

nlohmann::json to_json(const HopperBParams& p) {
  nlohmann::json j;
  for (const auto& f : kHopperBFields) j[f.key] = p.*(f.member);
  j["N_bs"] = p.N_bs();
  j["M_T"] = p.M_T();
  j["M1"] = p.M1();
  j["M2"] = p.M2();
  return j;
}

Params hopper_b_slip_params(const HopperBParams& hb) {
  Params p;
  p.M = hb.M1();  // the sprung mass carried by the spring
  p.m_f = 0.0;    // foot mass: TBD in Table IV
  p.k = hb.k;
  p.L0 = hb.L0;
  p.L_f = hb.L0 - hb.Lk_max();
  p.L_k0 = hb.L_k0;
  p.g = hb.g;
  p.Lk_min = hb.Lk_min();
  const HopperBLimits lim = hopper_b_limits(hb);
  p.v_max = lim.v_max;
  p.a_max = lim.a_max;
  return p;
}

HopperBParams resolve_hopper_b_params(double pitch_mm, const std::string& config,
                                      const std::vector<std::string>& overrides, double added_mass) {
  HopperBParams p = hopper_b_preset(pitch_mm);
  if (!config.empty()) p = load_hopper_b_config(config, p);
  apply_key_value_overrides(overrides, [&](const std::string& key, double value) { set_hopper_b_param(p, key, value); });
  p.added_mass += added_mass;
  validate(p, config.empty() ? "hopper-b parameters" : config);
  return p;
}

}  // namespace seahop

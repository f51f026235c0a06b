#include "seahop/models/params.h"

#include <cmath>
#include <nlohmann/json.hpp>

#include "seahop/base/errors.h"
#include "seahop/models/hopper_b/params.h"
#include "seahop/base/validate.h"

namespace seahop {
namespace {

struct Field {
  const char* key;
  double Params::*member;
  Range range;  // physically meaningful values (a toy hopper to a large legged machine)
};

// One table drives set/get/json/ranges so a new parameter is added in one place.
const Field kFields[] = {
    {"M", &Params::M, {1e-3, 1e4, "kg"}},
    {"m_f", &Params::m_f, {0.0, 1e4, "kg"}},
    {"k", &Params::k, {1.0, 1e7, "N/m"}},
    {"L0", &Params::L0, {1e-2, 10.0, "m"}},
    {"L_f", &Params::L_f, {0.0, 10.0, "m"}},
    {"L_k0", &Params::L_k0, {0.0, 10.0, "m"}},
    {"g", &Params::g, {0.1, 100.0, "m/s^2"}},
    {"v_max", &Params::v_max, {0.0, 100.0, "m/s", true}},
    {"a_max", &Params::a_max, {0.0, 1e5, "m/s^2", true}},
    {"La_min", &Params::La_min, {-10.0, 0.0, "m"}},
    {"La_max", &Params::La_max, {0.0, 10.0, "m"}},
    {"Lk_min", &Params::Lk_min, {0.0, 10.0, "m"}},
    {"t_max", &Params::t_max, {0.0, 100.0, "s", true}},
};
const Range kPrecompressionRange{-10.0, 10.0, "m"};

const Range& range_of(const std::string& key) {
  for (const auto& f : kFields)
    if (key == f.key) return f.range;
  return kPrecompressionRange;
}

std::string known_keys() {
  std::string s;
  for (const auto& f : kFields) s += std::string(s.empty() ? "" : ", ") + f.key;
  return s + ", precompression";
}

}  // namespace

const char* param_unit(const std::string& key) {
  for (const auto& f : kFields)
    if (key == f.key) return f.range.unit;
  return key == "precompression" ? kPrecompressionRange.unit : "";
}

const std::vector<std::string>& preset_names() {
  static const std::vector<std::string> names{"initial", "new", "symmetry", "hopper-b"};
  return names;
}

Params preset(const std::string& name) {
  Params p;  // the defaults are Table I + the initial set of Table II
  if (name == "initial") return p;
  if (name == "new") {  // Table II, new set: p = 0.237 - 0.2 = 0.037 m
    p.L_f = 0.3;
    p.v_max = 1.5;
    p.a_max = 60.0;
    p.L_k0 = 0.237;
    return p;
  }
  if (name == "symmetry") {  // Table III (Sec. II-C): no foot mass, actuator speed limit 2 m/s
    p.m_f = 0.0;
    p.L_f = 0.3;
    p.L_k0 = 0.25;
    p.v_max = 2.0;
    p.a_max = 60.0;  // not used by the symmetry analysis; the new set's value
    return p;
  }
  if (name == "hopper-b") return hopper_b_slip_params(hopper_b_preset(2.0));  // Tables IV-V, 2 mm pitch
  std::string known;
  for (const auto& n : preset_names()) known += (known.empty() ? "" : ", ") + n;
  throw InputError("unknown preset '" + name + "' (expected one of: " + known + ")");
}

const std::vector<std::string>& param_keys() {
  static const std::vector<std::string> keys = [] {
    std::vector<std::string> k;
    for (const auto& f : kFields) k.emplace_back(f.key);
    k.emplace_back("precompression");
    return k;
  }();
  return keys;
}

std::string param_key_help() {
  std::string s;
  for (const auto& f : kFields) s += std::string(s.empty() ? "" : ", ") + f.key + " " + f.range.text();
  return s + ", precompression " + kPrecompressionRange.text();
}

void set_param(Params& p, const std::string& key, double value) {
  get_param(p, key);  // unknown key first
  check_range(value, "parameter '" + key + "'", range_of(key));
  if (key == "precompression") {
    p.L_k0 = p.L0 - p.L_f + value;
    return;
  }
  for (const auto& f : kFields)
    if (key == f.key) {
      p.*(f.member) = value;
      return;
    }
  throw InputError("unknown parameter '" + printable(key) + "' (expected one of: " + known_keys() + ")");
}

double get_param(const Params& p, const std::string& key) {
  if (key == "precompression") return p.precompression();
  for (const auto& f : kFields)
    if (key == f.key) return p.*(f.member);
  throw InputError("unknown parameter '" + printable(key) + "' (expected one of: " + known_keys() + ")");
}

void validate(const Params& p, const std::string& where) {
  auto fail = [&](const std::string& key, const std::string& expected) {
    throw InputError(where + ": parameter '" + key + "' = " + format_value(get_param(p, key)) +
                     ": expected " + expected);
  };
  for (const auto& f : kFields)
    if (!f.range.contains(p.*(f.member))) fail(f.key, "a value in " + f.range.text());
  if (p.M <= 0) fail("M", "a positive body mass");
  if (p.m_f < 0) fail("m_f", "a non-negative foot mass");
  if (p.k <= 0) fail("k", "a positive stiffness");
  if (p.L0 <= 0) fail("L0", "a positive leg length");
  if (p.L_f < 0) fail("L_f", "a non-negative fixed leg length");
  if (p.L_f >= p.L0) fail("L_f", "L_f < L0 (the spring needs room: L_kmax = L0 - L_f)");
  if (p.L_k0 < p.Lk_max()) fail("L_k0", "L_k0 >= L0 - L_f (a spring cannot be pre-stretched against its stop)");
  if (p.g <= 0) fail("g", "positive gravity");
  if (p.v_max <= 0) fail("v_max", "a positive actuator speed limit");
  if (p.a_max <= 0) fail("a_max", "a positive actuator acceleration limit");
  if (p.La_min > 0) fail("La_min", "La_min <= 0 (L_a = 0 at touchdown must be inside the travel)");
  if (p.La_max < 0) fail("La_max", "La_max >= 0 (L_a = 0 at touchdown must be inside the travel)");
  if (p.La_min > p.La_max) fail("La_min", "La_min <= La_max");
  if (p.Lk_min < 0) fail("Lk_min", "a non-negative spring length");
  if (p.Lk_min >= p.Lk_max()) fail("Lk_min", "Lk_min < L0 - L_f (the spring's stop)");
  // A spring compressed on its stop by more than it can travel from there: a length in the wrong unit
  // (centimetres), not a design.
  const double travel = p.Lk_max() - p.Lk_min;
  if (p.precompression() > travel) {
    const double cm = p.precompression() / 100;  // a whole number of centimetres, typically
    fail("precompression", "metres, at most the spring's travel L0 - L_f - Lk_min = " + format_value(travel) + " m" +
                               (p.precompression() >= 1 && cm <= travel ? " (" + format_value(p.precompression()) + " looks like centimetres: " +
                                                   format_value(cm) + " m)"
                                             : ""));
  }
  if (p.t_max <= 0) fail("t_max", "a positive stance-time limit");
}

nlohmann::json to_json(const Params& p) {
  nlohmann::json j;
  for (const auto& f : kFields) j[f.key] = p.*(f.member);
  j["precompression"] = p.precompression();
  return j;
}

}  // namespace seahop

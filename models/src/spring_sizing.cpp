#include "seahop/models/spring_sizing.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "seahop/base/errors.h"
#include "seahop/base/validate.h"

namespace seahop {
namespace {

void check(const std::optional<double>& v, const char* option, bool allow_zero) {
  if (!v) return;
  if (!std::isfinite(*v) || *v < 0 || (!allow_zero && *v == 0))
    throw InputError(std::string(option) + " " + format_value(*v) + ": expected a " +
                     (allow_zero ? "non-negative" : "positive") + " finite value");
}

}  // namespace

SpringSizingResult size_spring(const SpringSizing& in) {
  check(in.sprung_mass, "--sprung-mass", false);
  check(in.hop, "--hop", true);
  check(in.deflection, "--deflection", false);
  check(in.rate, "--rate", false);
  if (!std::isfinite(in.g) || in.g <= 0) throw InputError("--g: expected positive gravity [m/s^2]");
  const int missing = !in.sprung_mass + !in.hop + !in.deflection + !in.rate;
  if (missing != 1)
    throw InputError(std::string("design spring: give exactly three of --sprung-mass, --hop, --deflection, --rate (") +
                     std::to_string(4 - missing) + " given)");
  SpringSizingResult r;
  r.g = in.g;
  const double g = in.g;
  if (!in.rate) {
    r.solved_for = "rate";
    r.sprung_mass = *in.sprung_mass, r.hop = *in.hop, r.deflection = *in.deflection;
    r.rate = 2 * r.sprung_mass * g * (r.hop + r.deflection) / (r.deflection * r.deflection);
  } else if (!in.sprung_mass) {
    r.solved_for = "sprung_mass";
    r.rate = *in.rate, r.hop = *in.hop, r.deflection = *in.deflection;
    r.sprung_mass = 0.5 * r.rate * r.deflection * r.deflection / (g * (r.hop + r.deflection));
  } else if (!in.hop) {
    r.solved_for = "hop";
    r.rate = *in.rate, r.sprung_mass = *in.sprung_mass, r.deflection = *in.deflection;
    r.hop = 0.5 * r.rate * r.deflection * r.deflection / (r.sprung_mass * g) - r.deflection;
    if (r.hop < 0)
      throw InputError("design spring: --rate " + format_value(r.rate) +
                       " cannot even hold the sprung mass over --deflection (hop would be negative)");
  } else {
    r.solved_for = "deflection";
    r.rate = *in.rate, r.sprung_mass = *in.sprung_mass, r.hop = *in.hop;
    // Positive root of 1/2 k L^2 - W L - W hop = 0, W = M_s g.
    const double W = r.sprung_mass * g;
    r.deflection = (W + std::sqrt(W * W + 2 * r.rate * W * r.hop)) / r.rate;
  }
  r.stored_energy = 0.5 * r.rate * r.deflection * r.deflection;
  return r;
}

nlohmann::json to_json(const SpringSizingResult& r) {
  return {{"equation", "M_s g (hop + deflection) = 1/2 k deflection^2 (paper eq. 8)"},
          {"solved_for", r.solved_for},
          {"spring_rate_N_per_m", r.rate},
          {"sprung_mass_kg", r.sprung_mass},
          {"hop_m", r.hop},
          {"deflection_m", r.deflection},
          {"g_mps2", r.g},
          {"stored_energy_J", r.stored_energy}};
}

}  // namespace seahop

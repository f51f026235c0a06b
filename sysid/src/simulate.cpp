#include "seahop/sysid/simulate.h"

#include <cmath>
#include <cstdio>
#include <fstream>

#include "seahop/base/input_file.h"
#include "seahop/base/errors.h"
#include "seahop/models/hopper_b/drop.h"
#include "seahop/base/validate.h"
#include "seahop/base/yaml_strict.h"
#include "seahop/base/random.h"

namespace seahop::sysid {

namespace {
// The drop rig's physically meaningful values (Hopper B is k ~ 1e3 N/m, 8.6 kg).
const Range kTruthK{1.0, 1e7, "N/m"}, kTruthPre{-1.0, 1.0, "m"}, kTruthMass{1e-3, 1e4, "kg"},
    kTruthDamping{0.0, 1e5, "N s/m"}, kTruthFriction{0.0, 1e5, "N"}, kTruthG{0.1, 100.0, "m/s^2"},
    kTruthZeta{0.0, 10.0, ""};
// Synthetic-log options.
const Range kSimAddedMass{0.0, 1e3, "kg"}, kSimRate{1.0, 1e6, "Hz"}, kSimSensor{0.0, 0.01, "m"},
    kSimLength{0.0, 3600.0, "s", true};

// A reading rounded to the encoder's resolution q (0: none). Where v / q exceeds 2^52 every double is already
// a multiple of q's scale and rounding changes nothing; past the double range (a resolution of 1e-320 divides
// to inf) it would write inf, so such readings stay as they are.
double quantize(double v, double q) {
  if (!(q > 0)) return v;
  const double steps = v / q;
  return std::fabs(steps) < 0x1p52 ? q * std::round(steps) : v;
}
}  // namespace

void validate(const DropTruth& t, const std::string& where) {
  check_range(t.k, where + ": key 'k'", kTruthK);
  check_range(t.precompression, where + ": key 'precompression'", kTruthPre);
  check_range(t.mass, where + ": key 'M'", kTruthMass);
  check_range(t.damping, where + ": key 'c_k'", kTruthDamping);
  check_range(t.friction, where + ": key 'F_k'", kTruthFriction);
  check_range(t.g, where + ": key 'g'", kTruthG);
  auto fail = [&](const std::string& key, double v, const std::string& expected) {
    throw InputError(where + ": key '" + key + "' = " + format_value(v) + ": expected " + expected);
  };
  if (!(t.k > 0)) fail("k", t.k, "a positive stiffness [N/m]");
  if (!(t.mass > 0)) fail("M", t.mass, "a positive mass [kg]");
  if (!(t.damping >= 0)) fail("c_k", t.damping, "a non-negative damping [N s/m]");
  if (!(t.friction >= 0)) fail("F_k", t.friction, "a non-negative Coulomb friction [N]");
  if (!(t.g > 0)) fail("g", t.g, "positive gravity [m/s^2]");
  if (!std::isfinite(t.precompression)) fail("precompression", t.precompression, "a finite length [m]");
}

DropTruth load_drop_truth(const std::string& path) {
  const std::string name = printable(path, 200);
  const YAML::Node root = load_yaml_strict(read_input_file(path, "truth file", limits::kMaxYamlBytes), name);
  if (!root.IsMap())
    throw InputError(name + ": expected a mapping of k, precompression, M, c_k or zeta, F_k, g");
  DropTruth t;
  bool has_damping = false, has_zeta = false;
  double zeta = 0;
  for (const auto& kv : root) {
    const std::string key = kv.first.Scalar();  // load_yaml_strict: plain scalar keys
    const std::string where = name + ":" + yaml_line(kv.first) + ": key '" + printable(key) + "'";
    if (!kv.second.IsScalar()) throw InputError(where + ": expected a number");
    const double v = parse_number(kv.second.Scalar(), where);
    if (key == "k") t.k = v;
    else if (key == "precompression") t.precompression = v;
    else if (key == "M") t.mass = v;
    else if (key == "c_k") { t.damping = v; has_damping = true; }
    else if (key == "zeta") { zeta = v; has_zeta = true; }
    else if (key == "F_k") t.friction = v;
    else if (key == "g") t.g = v;
    else throw InputError(where + ": unknown key (expected k, precompression, M, c_k or zeta, F_k, g)");
    if (key == "M" && v <= 0) throw InputError(where + ": mass " + kv.second.Scalar() + " kg: expected > 0");
  }
  if (has_damping && has_zeta) throw InputError(path + ": give either 'c_k' or 'zeta', not both");
  if (has_zeta) {
    check_range(zeta, name + ": key 'zeta'", kTruthZeta);
    t.damping = 2.0 * zeta * std::sqrt(t.k * t.mass);
  }
  validate(t, path);
  return t;
}

void validate(const SimulateOptions& o) {
  auto fail = [](const std::string& what) { throw InputError(what); };
  if (o.drops_per_mass < 1) fail("--drops " + std::to_string(o.drops_per_mass) + ": expected at least 1 drop per mass");
  if (o.added_masses.empty()) fail("--added-masses: expected at least one added mass [kg]");
  for (double m : o.added_masses) check_range(m, "--added-masses", kSimAddedMass);
  const double drops = double(o.drops_per_mass) * double(o.added_masses.size());
  if (drops > limits::kMaxDrops)
    fail("--drops x --added-masses: " + format_value(drops) + " logs exceeds the cap of " +
         std::to_string(limits::kMaxDrops));
  check_range(o.rate, "--rate", kSimRate);
  check_range(o.quantization, "--quantization", kSimSensor);
  check_range(o.noise, "--noise", kSimSensor);
  if (!(o.spikes >= 0 && o.spikes < 1)) fail("--spikes: expected a fraction in [0, 1)");
  if (!(o.hold_min > 0 && o.hold_max >= o.hold_min)) fail("hold time: expected 0 < min <= max [s]");
  if (!(o.length_min > o.hold_max && o.length_max >= o.length_min))
    fail("--duration: log lengths " + format_value(o.length_min) + " to " + format_value(o.length_max) +
         " s: expected lengths longer than the hold before release (up to " + format_value(o.hold_max) + " s)");
  check_range(o.length_max, "log length (--duration + 0.5)", kSimLength);
  if (o.length_max * o.rate > 1e6) fail("--duration x --rate: more than 1e6 samples per log");
  if (drops * o.length_max * o.rate > 2e7)
    fail("--drops x --added-masses x --duration x --rate: " + format_value(drops * o.length_max * o.rate) +
         " samples exceeds the cap of 2e7 (about 1 GB of CSV)");
}

std::vector<SimulatedDrop> simulate_drops(const DropTruth& truth, const SimulateOptions& opt) {
  validate(truth, "truth");
  validate(opt);
  Rng rng(opt.seed);
  std::vector<SimulatedDrop> out;
  const double dt = 1.0 / opt.rate;
  auto measure = [&](double v) {
    v += opt.noise * rng.normal();
    if (opt.spikes > 0 && rng.uniform() < opt.spikes)
      v += (rng.uniform() < 0.5 ? -1.0 : 1.0) * rng.uniform(opt.spike_min, opt.spike_max);
    return quantize(v, opt.quantization);
  };
  int index = 0;
  for (double added : opt.added_masses) {
    for (int d = 0; d < opt.drops_per_mass; ++d, ++index) {
      SimulatedDrop s;
      s.t_release = rng.uniform(opt.hold_min, opt.hold_max);
      s.height_offset = rng.uniform(opt.height_min, opt.height_max);
      const double length = rng.uniform(opt.length_min, opt.length_max);
      const size_t n = size_t(std::floor(length / dt)) + 1;
      s.log.t.resize(n);
      for (size_t j = 0; j < n; ++j) s.log.t[j] = double(j) * dt;
      DropParams<double> p{truth.k, truth.precompression, truth.mass + added, truth.damping, truth.friction, truth.g};
      const std::vector<double> x = drop_compression(s.log.t, s.t_release, p);
      s.log.body_height.resize(n);
      s.log.leg_compression.resize(n);
      for (size_t j = 0; j < n; ++j) {
        s.log.body_height[j] = measure(s.height_offset - x[j]);
        s.log.leg_compression[j] = measure(x[j]);
      }
      char name[32];
      std::snprintf(name, sizeof name, "drop_%02d.csv", index);
      s.log.file = name;
      s.log.added_mass = added;
      out.push_back(std::move(s));
    }
  }
  return out;
}

}  // namespace seahop::sysid

#pragma once
// Synthetic drop-test logs from a known truth (docs/model.md §6): release from full extension after a random
// hold, settle to rest, random log lengths, sensor noise and quantisation, optional outlier spikes.
#include <cstdint>
#include <string>
#include <vector>

#include "seahop/sysid/drop_log.h"

namespace seahop::sysid {

// The passive drop parameters (base configuration, no added mass).
struct DropTruth {
  double k = 985.0;              // [N/m]   Table V
  double precompression = 0.025; // [m]     Table V
  double mass = 8.6;             // [kg]    Table V sprung mass
  double damping = 23.93;        // [N s/m] zeta = 0.13 with k and mass above
  double friction = 2.0;         // [N]     Coulomb ("a few N")
  double g = 9.81;               // [m/s^2]
};

// YAML mapping with keys k, precompression, mass, friction, g and one of damping [N s/m] or zeta [-].
// InputError names the file, line and key (unknown key, non-number, negative mass, ...).
DropTruth load_drop_truth(const std::string& path);
void validate(const DropTruth& t, const std::string& where);

struct SimulateOptions {
  int drops_per_mass = 25;
  std::vector<double> added_masses{0.0, 1.5};  // [kg]
  double rate = 1000.0;          // sample rate [Hz]
  double quantization = 15e-6;   // encoder resolution [m] (0 = none)
  double noise = 5e-6;           // Gaussian noise sigma on each channel [m]
  std::uint64_t seed = 1;
  double hold_min = 0.1, hold_max = 0.5;          // time before the release [s]
  double length_min = 2.5, length_max = 3.5;      // log length [s]
  double height_min = 0.40, height_max = 0.50;    // body_height reading at full extension [m]
  double spikes = 0.0;                            // fraction of samples (per channel) hit by a spike
  double spike_min = 0.5e-3, spike_max = 5e-3;    // spike size, random sign [m]
};
// InputError naming the option for a bad value (no drops, rate <= 0, negative noise, spikes outside [0,1) ...).
void validate(const SimulateOptions& o);

struct SimulatedDrop {
  DropLog log;               // file = drop_NN.csv
  double t_release = 0;      // true release time [s]
  double height_offset = 0;  // true body_height at full extension [m]
};

// drops_per_mass drops for each added mass, in that order; deterministic for a given seed.
std::vector<SimulatedDrop> simulate_drops(const DropTruth& truth, const SimulateOptions& opt);

}  // namespace seahop::sysid

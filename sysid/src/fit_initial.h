#pragma once
// Starting point of the drop fit, read off the data (private to sysid/src).
#include <vector>

#include "seahop/sysid/drop_log.h"

namespace seahop::sysid {

struct InitialGuess {
  double k, p, M, c, F_c;
  std::vector<double> t_release, height_offset;  // per log
};

// From each log: the release (first clear rise of the median-filtered compression), the first turnaround
// (half a damped period after it), the rest compression and the body-height offset; then 1/omega^2 against
// the added mass gives M/k and 1/k. One added mass only: M = nominal_mass.
InitialGuess initial_guess(const std::vector<DropLog>& logs, double noise, double g, double nominal_mass);

// Each log's 1/omega^2 [s^2] read off its turnarounds alone (as initial_guess does): (M + added mass) / k
// for a log that is what its manifest says.
std::vector<double> inverse_omega_squared(const std::vector<DropLog>& logs, double noise);

// Running median over `width` samples (odd), to make the start robust to spikes.
std::vector<double> median_filter(const std::vector<double>& x, int width);
double median(std::vector<double> v);

}  // namespace seahop::sysid

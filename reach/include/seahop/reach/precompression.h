#pragma once
// Spring precompression against reachable area (paper Figs. 5-6): the sampled families at each of several
// precompressions p = L_k0 - (L0 - L_f), each from the same apex at its own neutral touchdown angle, and the
// smallest precompression for which the passive jump keeps the spring off its travel limit.
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "seahop/base/progress.h"
#include "seahop/plot/svg.h"
#include "seahop/reach/families.h"

namespace seahop {

struct PrecompressionOptions {
  std::vector<double> values{0, 0.02, 0.04, 0.06, 0.08};  // precompressions [m]
  double xdot = 1.0, y = 0.7;                              // apex start [m/s, m]
  std::vector<MotionClass> motions{MotionClass::unit, MotionClass::ramp, MotionClass::accel};
  FamilyGrid grid;   // each family's (t0, A) grid and workers
  Progress progress; // "families": one per value and class
};

enum class PrecompressionStatus { ok, no_neutral_angle };
std::string to_string(PrecompressionStatus s);

struct PrecompressionValue {
  double precompression = 0;  // [m]
  PrecompressionStatus status = PrecompressionStatus::ok;
  double alpha_td = 0;        // [rad] the neutral touchdown angle at this precompression
  std::vector<FamilyRegions> families;  // in the order of PrecompressionOptions::motions (none without an angle)
};

struct PrecompressionResult {
  std::vector<PrecompressionValue> values;
  double min_precompression_passive = 0;  // [m] of the base parameters; NaN if none (min_precompression_passive)
};

// `base` with each precompression in turn (set_param "precompression"). The parameters of every value must
// be valid (validate them first to name the value in a message).
PrecompressionResult precompression_regions(const Params& base, const PrecompressionOptions& o);

// precompression.json's values and min_precompression_passive: per value its status, angle [deg], the
// concave-hull areas of every class and, of the class `drawn`, the regions.
nlohmann::json to_json(const PrecompressionResult& r, MotionClass drawn);

// The figure: one colour per value, the region of `drawn` without the spring limit dashed, with it filled.
SvgPlot precompression_figure(const PrecompressionResult& r, MotionClass drawn, const std::string& title);

}  // namespace seahop

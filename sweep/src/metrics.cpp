// The sweep's metrics. Each one calls the library exactly as its command does (same functions, same
// defaults, same option checks), so a sweep value is the command's figure for that design; the CLI tests
// compare them. Options are read by the names of the command's options (dashes as underscores).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>

#include "seahop/base/input_file.h"
#include "seahop/base/errors.h"
#include "seahop/models/simulator.h"
#include "seahop/sweep/sweep.h"
#include "metric_base.h"

namespace seahop {

using namespace sweep_detail;

void SweepMetric::check(const SweepDesign&) const {}

const std::vector<std::string>& sweep_metric_names() {
  static const std::vector<std::string> names{"neutral_alpha_td", "min_precompression_passive", "family_area",
                                              "ocp_area", "deadbeat_dh", "symmetry_feasible_fraction",
                                              "passive_bottoms_out"};
  return names;
}

std::shared_ptr<const SweepMetric> make_sweep_metric(const std::string& name, const nlohmann::json& options,
                                                     const Where& where) {
  MetricOptions o(options, where);
  if (name == "neutral_alpha_td") return make_neutral_alpha_metric(o);
  if (name == "min_precompression_passive") return make_min_precompression_metric(o);
  if (name == "family_area") return make_family_area_metric(o);
  if (name == "ocp_area") return make_ocp_area_metric(o);
  if (name == "deadbeat_dh") return make_deadbeat_metric(o);
  if (name == "symmetry_feasible_fraction") return make_symmetry_metric(o);
  if (name == "passive_bottoms_out") return make_passive_bottoms_out_metric(o);
  std::string list;
  for (const auto& n : sweep_metric_names()) list += (list.empty() ? "" : ", ") + n;
  throw InputError(where("") + ": unknown metric '" + name + "' (expected one of: " + list + ")");
}

SweepResult evaluate_design(const SweepSpec& spec, const SweepDesign& d) {
  const auto t0 = std::chrono::steady_clock::now();
  SweepResult out;
  out.index = d.index;
  out.status.clear();
  for (const auto& m : spec.metrics) {
    MetricResult r;
    try {
      r = m->evaluate(d);
    } catch (const std::exception& e) {
      // A numerical routine that throws is a failed metric for this design, not a failed sweep.
      r = MetricResult{m->name(), "error", m->columns(), nlohmann::json::array()};
      for (size_t i = 0; i < r.columns.size(); ++i) r.values.push_back(nullptr);
    }
    if (r.status != "ok") out.status += (out.status.empty() ? "" : ";") + r.name + ":" + r.status;
    out.metrics.push_back(std::move(r));
  }
  if (out.status.empty()) out.status = "ok";
  out.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

}  // namespace seahop

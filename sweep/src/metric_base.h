#pragma once
// What every sweep metric shares (metrics.cpp lists them; each metric is defined in the file of the module
// whose command it mirrors): the reader of a metric's options, the design's touchdown angle, the base class.
#include <algorithm>
#include <array>
#include <cmath>
#include <functional>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "seahop/base/errors.h"
#include "seahop/base/input_file.h"
#include "seahop/base/validate.h"
#include "seahop/models/simulator.h"
#include "seahop/sweep/sweep.h"

namespace seahop::sweep_detail {

using Where = std::function<std::string(const std::string&)>;

// The options of one metric: values are YAML scalars (as strings) or lists of them. Every read marks the key
// as known; check_all_known() then rejects the rest, naming the key's line.
class MetricOptions {
 public:
  MetricOptions(const nlohmann::json& j, Where where) : j_(j), where_(std::move(where)) {}

  bool has(const std::string& k) {
    known_.insert(k);
    return j_.contains(k);
  }
  std::string text(const std::string& k, const std::string& def) {
    if (!has(k)) return def;
    if (!j_[k].is_string()) throw InputError(where_(k) + ": expected a single value");
    return j_[k].get<std::string>();
  }
  double number(const std::string& k, double def) {
    return has(k) ? parse_number(text(k, ""), where_(k)) : def;
  }
  // A count, read as the command line reads its counts (parse_count: digits only, in [lo, hi]).
  int integer(const std::string& k, int def, int lo, int hi) {
    return has(k) ? static_cast<int>(parse_count(text(k, ""), where_(k), lo, hi)) : def;
  }
  std::string choice(const std::string& k, const std::string& def, const std::vector<std::string>& allowed) {
    const std::string v = text(k, def);
    if (std::find(allowed.begin(), allowed.end(), v) == allowed.end()) {
      std::string list;
      for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
      throw InputError(where_(k) + ": '" + v + "': expected one of " + list);
    }
    return v;
  }
  bool on_off(const std::string& k, bool def) {
    // YAML 1.1 reads a bare `on`/`off` as a boolean; both spellings are accepted.
    const std::string v = choice(k, def ? "on" : "off", {"on", "off", "true", "false"});
    return v == "on" || v == "true";
  }
  // [A, B] or "A,B".
  std::array<double, 2> pair(const std::string& k, std::array<double, 2> def) {
    if (!has(k)) return def;
    std::vector<std::string> items;
    if (j_[k].is_array()) {
      for (const auto& e : j_[k])
        if (e.is_string()) items.push_back(e.get<std::string>());
        else throw InputError(where_(k) + ": expected [A, B]");
    } else {
      const std::string s = text(k, "");
      const auto c = s.find(',');
      if (c != std::string::npos) items = {trim(s.substr(0, c)), trim(s.substr(c + 1))};
    }
    if (items.size() != 2) throw InputError(where_(k) + ": expected two numbers [A, B]");
    return {parse_number(items[0], where_(k)), parse_number(items[1], where_(k))};
  }
  // "NxM" or [N, M], whole numbers >= 1 (parse_count, as the command line's --grid) with N*M <= max_nodes.
  std::pair<int, int> grid(const std::string& k, std::pair<int, int> def, long max_nodes) {
    if (!has(k)) return def;
    std::pair<long, long> n;
    if (j_[k].is_array()) {
      const auto& a = j_[k];
      if (a.size() != 2 || !a[0].is_string() || !a[1].is_string()) throw InputError(where_(k) + ": expected [N, M]");
      n = {parse_count(a[0].get<std::string>(), where_(k) + " N", 1, max_nodes),
           parse_count(a[1].get<std::string>(), where_(k) + " M", 1, max_nodes)};
    } else {
      n = parse_grid_size(text(k, ""), where_(k), "N", "M", max_nodes);
    }
    if (n.first * n.second > max_nodes)
      throw InputError(where_(k) + ": " + std::to_string(n.first) + "x" + std::to_string(n.second) +
                       ": expected two positive whole numbers NxM (at most " + std::to_string(max_nodes) + " nodes)");
    return {static_cast<int>(n.first), static_cast<int>(n.second)};
  }
  std::string where(const std::string& k) const { return where_(k); }
  void check_all_known(const std::string& metric) const {
    for (auto it = j_.begin(); it != j_.end(); ++it)
      if (!known_.count(it.key())) {
        std::string list;
        for (const auto& k : known_) list += (list.empty() ? "" : ", ") + k;
        throw InputError(where_(it.key()) + ": unknown option of " + metric +
                         (list.empty() ? " (it has none)" : " (expected one of: " + list + ")"));
      }
  }

 private:
  const nlohmann::json& j_;
  Where where_;
  std::set<std::string> known_;
};

// The touchdown angle of a design: `alpha_td` of the spec in degrees, or the neutral angle. The same
// expression as the command line's --alpha-td (cli/common.cpp), so the angle is bit-identical.
inline bool design_alpha(const SweepDesign& d, double* alpha, MetricResult* r) {
  if (!d.alpha_neutral) {
    *alpha = d.alpha_td_deg * M_PI / 180;
    return true;
  }
  const NeutralResult n = neutral_touchdown_angle(d.p, d.xdot, d.y);
  if (!n.ok) {
    r->status = "no_neutral_angle";
    return false;
  }
  *alpha = n.alpha_td;
  return true;
}

class MetricBase : public SweepMetric {
 public:
  MetricBase(std::string name, std::vector<std::string> columns) : name_(std::move(name)), columns_(std::move(columns)) {}
  std::string name() const override { return name_; }
  std::vector<std::string> columns() const override { return columns_; }
  nlohmann::json options_json() const override { return options_; }

 protected:
  // A result with every column null; fill() sets them when the metric succeeds.
  MetricResult blank() const {
    MetricResult r;
    r.name = name_;
    r.columns = columns_;
    r.values = nlohmann::json::array();
    for (size_t i = 0; i < columns_.size(); ++i) r.values.push_back(nullptr);
    return r;
  }
  static void set(MetricResult& r, size_t i, double v) {
    if (std::isfinite(v)) r.values[i] = v;
    else if (r.status == "ok") r.status = "non_finite";
  }
  std::string name_;
  std::vector<std::string> columns_;
  nlohmann::json options_ = nlohmann::json::object();
};

// One factory per metric (metrics.cpp dispatches on the name).
std::shared_ptr<const SweepMetric> make_neutral_alpha_metric(MetricOptions& o);
std::shared_ptr<const SweepMetric> make_min_precompression_metric(MetricOptions& o);
std::shared_ptr<const SweepMetric> make_family_area_metric(MetricOptions& o);
std::shared_ptr<const SweepMetric> make_ocp_area_metric(MetricOptions& o);
std::shared_ptr<const SweepMetric> make_passive_bottoms_out_metric(MetricOptions& o);
std::shared_ptr<const SweepMetric> make_deadbeat_metric(MetricOptions& o);
std::shared_ptr<const SweepMetric> make_symmetry_metric(MetricOptions& o);

}  // namespace seahop::sweep_detail

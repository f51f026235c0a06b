// The sweep's metrics. Each one calls the library exactly as its command does (same functions, same
// defaults, same option checks), so a sweep value is the command's figure for that design; the CLI tests
// compare them. Options are read by the names of the command's options (dashes as underscores).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>

#include "seahop/models/actuator.h"
#include "seahop/base/input_file.h"
#include "seahop/base/errors.h"
#include "seahop/models/simulator.h"
#include "seahop/reach/boundary.h"
#include "seahop/reach/boundary_compare.h"
#include "seahop/deadbeat/deadbeat.h"
#include "seahop/deadbeat/deadbeat_ocp.h"
#include "seahop/reach/families.h"
#include "seahop/symmetry/symmetry.h"
#include "seahop/sweep/sweep.h"

namespace seahop {
namespace {

using Where = std::function<std::string(const std::string&)>;

// The options of one metric: values are YAML scalars (as strings) or lists of them. Every read marks the key
// as known; check_all_known() then rejects the rest, naming the key's line.
class Options {
 public:
  Options(const nlohmann::json& j, Where where) : j_(j), where_(std::move(where)) {}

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
  int integer(const std::string& k, int def, int lo, int hi) {
    if (!has(k)) return def;
    const double v = number(k, def);
    if (v != std::floor(v) || v < lo || v > hi)
      throw InputError(where_(k) + ": expected a whole number " + std::to_string(lo) + ".." + std::to_string(hi));
    return static_cast<int>(v);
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
  // "NxM" or [N, M], whole numbers >= 1 with N*M <= max_nodes.
  std::pair<int, int> grid(const std::string& k, std::pair<int, int> def, double max_nodes) {
    if (!has(k)) return def;
    std::array<double, 2> n{};
    if (j_[k].is_array()) {
      n = pair(k, {0, 0});
    } else {
      const std::string s = text(k, "");
      const auto x = s.find('x');
      if (x == std::string::npos) throw InputError(where_(k) + ": '" + s + "': expected NxM, e.g. 41x41");
      n = {parse_number(s.substr(0, x), where_(k)), parse_number(s.substr(x + 1), where_(k))};
    }
    if (n[0] < 1 || n[1] < 1 || n[0] != std::floor(n[0]) || n[1] != std::floor(n[1]) || n[0] * n[1] > max_nodes)
      throw InputError(where_(k) + ": expected two positive whole numbers NxM (at most " +
                       std::to_string(static_cast<long>(max_nodes)) + " nodes)");
    return {static_cast<int>(n[0]), static_cast<int>(n[1])};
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
bool design_alpha(const SweepDesign& d, double* alpha, MetricResult* r) {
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

// `seahop neutral`: the touchdown angle of the passive step that keeps the apex speed [deg].
class NeutralAlphaMetric : public MetricBase {
 public:
  explicit NeutralAlphaMetric(Options& o) : MetricBase("neutral_alpha_td", {"neutral_alpha_td"}) {
    o.check_all_known(name_);
  }
  MetricResult evaluate(const SweepDesign& d) const override {
    MetricResult r = blank();
    const NeutralResult n = neutral_touchdown_angle(d.p, d.xdot, d.y);
    if (!n.ok) r.status = "no_neutral_angle";
    else set(r, 0, n.alpha_td * 180 / M_PI);
    return r;
  }
};

// `seahop precompression`'s min_precompression_passive [m].
class MinPrecompressionMetric : public MetricBase {
 public:
  explicit MinPrecompressionMetric(Options& o) : MetricBase("min_precompression_passive", {"min_precompression_passive"}) {
    o.check_all_known(name_);
  }
  MetricResult evaluate(const SweepDesign& d) const override {
    MetricResult r = blank();
    const double v = min_precompression_passive(d.p, d.xdot, d.y);
    if (std::isfinite(v)) set(r, 0, v);
    else r.status = "not_found";  // bottoms out even at the largest precompression, or no neutral angle
    return r;
  }
};

// `seahop reach --method sample`: concave-hull area of each class's sampled region, without and with the
// spring limit [m^2/s].
class FamilyAreaMetric : public MetricBase {
 public:
  explicit FamilyAreaMetric(Options& o) : MetricBase("family_area", {}) {
    const std::string motion = o.choice("motion", "all", {"unit", "ramp", "accel", "all"});
    motions_ = motion == "all" ? std::vector<MotionClass>{MotionClass::unit, MotionClass::ramp, MotionClass::accel}
                               : std::vector<MotionClass>{parse_motion_class(motion)};
    const std::string limit = o.choice("spring_limit", "both", {"on", "off", "both"});
    if (limit != "on") limits_.push_back(0);
    if (limit != "off") limits_.push_back(1);
    std::tie(grid_.n_t0, grid_.n_A) = o.grid("grid", {41, 41}, 4e6);
    const auto amp = o.pair("amp_range", {-0.1, 0.1});
    if (amp[0] > amp[1]) throw InputError(o.where("amp_range") + ": expected A_MIN <= A_MAX [m]");
    grid_.A_min = amp[0];
    grid_.A_max = amp[1];
    amp_where_ = o.where("amp_range");
    if (o.has("t0_range")) {
      const auto t = o.pair("t0_range", {0, 0});
      if (t[0] < 0 || t[0] > t[1]) throw InputError(o.where("t0_range") + ": expected 0 <= A <= B [s]");
      grid_.t0_min = t[0];
      grid_.t0_max = t[1];
    }
    o.check_all_known(name_);
    for (MotionClass m : motions_)
      for (int l : limits_) columns_.push_back(name_ + "." + to_string(m) + (l ? ".limit" : ".no_limit"));
    options_ = {{"motion", motion}, {"spring_limit", limit}, {"grid", {grid_.n_t0, grid_.n_A}},
                {"amp_range", {grid_.A_min, grid_.A_max}},
                {"t0_range", grid_.t0_max < 0 ? nlohmann::json("touchdown .. passive take-off")
                                              : nlohmann::json({grid_.t0_min, grid_.t0_max})}};
  }
  void check(const SweepDesign& d) const override {
    // As --amp-range: inside the actuator travel of the design.
    if (grid_.A_min < d.p.La_min - 1e-12 || grid_.A_max > d.p.La_max + 1e-12)
      throw InputError(amp_where_ + ": [" + shortest_number(grid_.A_min) + ", " + shortest_number(grid_.A_max) +
                       "] is outside the actuator travel [La_min, La_max] = [" + shortest_number(d.p.La_min) +
                       ", " + shortest_number(d.p.La_max) + "] m of design " + std::to_string(d.index));
  }
  MetricResult evaluate(const SweepDesign& d) const override {
    MetricResult r = blank();
    double alpha = 0;
    if (!design_alpha(d, &alpha, &r)) return r;
    const ApexStart start{d.xdot, d.y, alpha};
    size_t c = 0;
    for (const FamilyRegions& f : family_regions(d.p, start, motions_, grid_))
      for (int l : limits_) set(r, c++, f.concave[l].area());
    return r;
  }

 private:
  std::vector<MotionClass> motions_;
  std::vector<int> limits_;
  FamilyGrid grid_;
  std::string amp_where_;
};

// `seahop reach --method ocp`: area of the true boundary [m^2/s] (and, where the trace is both, of the sweep tracer
// that cross-checks it). The same steps as the command: sampled families of the admissible classes give the
// refinement targets, the sweep runs first and feeds its vertices to the rays.
class OcpAreaMetric : public MetricBase {
 public:
  explicit OcpAreaMetric(Options& o) : MetricBase("ocp_area", {}) {
    // One line per option; an option the boundary gains is added here under the command's name.
    const std::string limits = o.choice("limits", "accel", {"accel", "ramp", "unit"});
    o_.ocp.limits = ocp::parse_limits(limits, o.where("limits"));
    o_.ocp.spring_limit = o.on_off("spring_limit", false);
    const std::string trace = o.choice("trace", "auto", {"rays", "sweep", "both", "auto"});
    trace_ = resolve_trace(trace, o_.ocp.limits);
    o_.points = o.integer("points", 64, 3, 4096);
    o_.ocp.intervals = o.integer("intervals", 32, 4, 1000);
    o_.accuracy.tol = o.number("tol", 1e-5);
    if (!(o_.accuracy.tol > 0 && o_.accuracy.tol < 1))
      throw InputError(o.where("tol") + ": expected a number in (0, 1) [m, m/s]");
    const std::string mesh = o.choice("mesh", "adaptive", {"adaptive", "uniform"});
    o_.accuracy.mode = ocp::parse_mesh_mode(mesh, o.where("mesh"));
    const std::string scheme = o.choice("scheme", "hermite-simpson", {"hermite-simpson", "trapezoid"});
    o_.ocp.scheme = ocp::parse_scheme(scheme, o.where("scheme"));
    const std::string hessian = o.choice("hessian", "exact", {"exact", "lbfgs"});
    o_.ocp.solver.hessian = hessian == "exact" ? ocp::HessianMode::exact : ocp::HessianMode::lbfgs;
    o_.probe = o.on_off("probe", true);
    std::tie(grid_.n_t0, grid_.n_A) = o.grid("compare_grid", {41, 41}, 1e6);
    refine_ = o.on_off("refine", true);
    o_.refine_budget = o.integer("refine_budget", 64, 0, 100000);
    o.check_all_known(name_);
    // The boundary's own accuracy: the largest estimated discretisation error of its vertices [m, m/s].
    columns_ = {name_ + ".area", name_ + ".max_error_estimate"};
    if (trace_ == "both") columns_.push_back(name_ + ".area_sweep");
    options_ = {{"limits", limits}, {"spring_limit", o_.ocp.spring_limit ? "on" : "off"}, {"trace", trace},
                {"points", o_.points}, {"intervals", o_.ocp.intervals}, {"tol", o_.accuracy.tol}, {"mesh", mesh},
                {"scheme", scheme}, {"hessian", hessian},
                {"probe", o_.probe ? "on" : "off"}, {"compare_grid", {grid_.n_t0, grid_.n_A}},
                {"refine", refine_ ? "on" : "off"}, {"refine_budget", o_.refine_budget}};
  }
  MetricResult evaluate(const SweepDesign& d) const override {
    MetricResult r = blank();
    BoundaryOptions o = o_;
    o.xdot = d.xdot;
    o.y = d.y;
    if (!design_alpha(d, &o.alpha_td, &r)) return r;
    const ApexStart start{o.xdot, o.y, o.alpha_td};
    if (refine_)
      for (MotionClass m : admissible_families(o.ocp.limits)) {
        const FamilyRegions f = family_regions(d.p, start, m, grid_);
        for (const Point2& q : admitted_apexes(f.points, o.ocp.spring_limit)) o.refine_targets.push_back(q);
      }
    const TracedBoundary traced = run_tracers(d.p, o, trace_, refine_);
    const BoundaryResult& b = traced.boundary;
    r.status = b.status;
    if (b.status != "ok") return r;
    set(r, 0, b.area);
    if (std::isfinite(b.accuracy.max_error_estimate)) r.values[1] = b.accuracy.max_error_estimate;
    else r.status = "no_error_estimate";  // the area stands; some vertex has no estimate (docs/ocp.md)
    if (trace_ == "both") set(r, 2, traced.sweep.area);
    return r;
  }
  bool thread_safe() const override { return false; }

 private:
  // The sampled classes whose motions satisfy the limits (as the command's inclusion check).
  static std::vector<MotionClass> admissible_families(ocp::ActuatorLimits l) {
    switch (l) {
      case ocp::ActuatorLimits::accel: return {MotionClass::accel};
      case ocp::ActuatorLimits::ramp: return {MotionClass::ramp, MotionClass::accel};
      case ocp::ActuatorLimits::unit: return {MotionClass::unit, MotionClass::ramp, MotionClass::accel};
    }
    return {};
  }
  BoundaryOptions o_;
  std::string trace_;
  bool refine_ = true;
  FamilyGrid grid_;
};

// `seahop deadbeat`: the largest unsensed drop dh_min and rise dh_max the deadbeat controller absorbs [m].
// The dh grid of the command is not computed: the edges do not depend on it.
class DeadbeatMetric : public MetricBase {
 public:
  explicit DeadbeatMetric(Options& o) : MetricBase("deadbeat_dh", {"deadbeat_dh.dh_min", "deadbeat_dh.dh_max"}) {
    motion_ = o.choice("motion", "accel", {"unit", "ramp", "accel", "ocp"});
    opt_.motion = motion_ == "ocp" ? MotionClass::accel : parse_motion_class(motion_);
    opt_.spring_limit = o.on_off("spring_limit", true);
    if (o.has("target")) {
      const auto t = o.pair("target", {0, 0});
      if (!(t[1] > 0)) throw InputError(o.where("target") + ": expected an apex height > 0");
      target_ = {t[0], t[1]};
      has_target_ = true;
    }
    const std::string limits = o.choice("limits", "accel", {"accel", "ramp", "unit"});
    oo_.ocp.limits = ocp::parse_limits(limits, o.where("limits"));
    oo_.ocp.intervals = o.integer("intervals", 32, 4, 400);
    opt_.tol = o.number("tol", 1e-9);
    if (!(opt_.tol > 0 && opt_.tol < 1e-2)) throw InputError(o.where("tol") + ": expected a tolerance in (0, 1e-2)");
    topt_.bisect_tol = o.number("bisect_tol", 1e-4);
    if (!(topt_.bisect_tol > 0 && topt_.bisect_tol < 0.1)) throw InputError(o.where("bisect_tol") + ": expected (0, 0.1) m");
    topt_.search_limit = o.number("search_limit", 0.5);
    if (!(topt_.search_limit > 0 && topt_.search_limit <= 5)) throw InputError(o.where("search_limit") + ": expected (0, 5] m");
    o.check_all_known(name_);
    oo_.ocp.spring_limit = opt_.spring_limit;
    topt_.search_step = motion_ == "ocp" ? std::min(0.01, topt_.search_limit) : std::min(topt_.search_step, topt_.search_limit);
    topt_.grid_count = 0;
    options_ = {{"motion", motion_}, {"spring_limit", opt_.spring_limit ? "on" : "off"},
                {"target", has_target_ ? nlohmann::json(target_) : nlohmann::json("the design's apex")},
                {"limits", limits}, {"intervals", oo_.ocp.intervals}, {"tol", opt_.tol},
                {"bisect_tol", topt_.bisect_tol}, {"search_limit", topt_.search_limit}};
  }
  MetricResult evaluate(const SweepDesign& d) const override {
    MetricResult r = blank();
    const double xt = has_target_ ? target_[0] : d.xdot, yt = has_target_ ? target_[1] : d.y;
    ToleranceEdges t;
    if (motion_ == "ocp") t = terrain_tolerance_ocp(d.p, xt, yt, oo_, topt_);
    else t = terrain_tolerance(d.p, xt, yt, opt_, topt_);
    r.status = to_string(t.status);
    if (t.status != DeadbeatStatus::ok) return r;
    set(r, 0, t.dh_min);
    set(r, 1, t.dh_max);
    return r;
  }
  bool thread_safe() const override { return motion_ != "ocp"; }

 private:
  std::string motion_;
  DeadbeatOptions opt_;
  DeadbeatOcpOptions oo_;
  ToleranceOptions topt_;
  std::array<double, 2> target_{1.0, 0.7};
  bool has_target_ = false;
};

// `seahop symmetry`: the fraction of the apex-start grid whose enforced-symmetry stance is feasible.
class SymmetryMetric : public MetricBase {
 public:
  explicit SymmetryMetric(Options& o) : MetricBase("symmetry_feasible_fraction", {"symmetry_feasible_fraction"}) {
    std::tie(grid_.n_xdot, grid_.n_y) = o.grid("grid", {35, 29}, 4e6);
    const auto xr = o.pair("xdot_range", {0.5, 1.2});
    const auto yr = o.pair("y_range", {0.53, 0.70});
    if (!(xr[0] <= xr[1])) throw InputError(o.where("xdot_range") + ": expected LO <= HI");
    if (!(yr[0] <= yr[1] && yr[0] > 0)) throw InputError(o.where("y_range") + ": expected 0 < LO <= HI");
    grid_.xdot_lo = xr[0];
    grid_.xdot_hi = xr[1];
    grid_.y_lo = yr[0];
    grid_.y_hi = yr[1];
    const double alpha_deg = o.number("alpha_td", 100.0);
    if (!(alpha_deg > 0 && alpha_deg < 180)) throw InputError(o.where("alpha_td") + ": expected degrees in (0, 180)");
    grid_.alpha_td = alpha_deg * M_PI / 180;
    if (o.has("vmax")) {
      vmax_ = o.number("vmax", 0);
      if (!(vmax_ > 0)) throw InputError(o.where("vmax") + ": expected a positive speed [m/s]");
    }
    opt_.curve_samples = o.integer("samples", 41, 2, 10000);
    o.check_all_known(name_);
    options_ = {{"grid", {grid_.n_xdot, grid_.n_y}}, {"xdot_range", {xr[0], xr[1]}}, {"y_range", {yr[0], yr[1]}},
                {"alpha_td", alpha_deg}, {"vmax", std::isnan(vmax_) ? nlohmann::json("the design's v_max") : nlohmann::json(vmax_)},
                {"samples", opt_.curve_samples}};
  }
  MetricResult evaluate(const SweepDesign& d) const override {
    MetricResult r = blank();
    SymmetryOptions opt = opt_;
    opt.v_max = std::isnan(vmax_) ? d.p.v_max : vmax_;
    const SymmetrySummary s = symmetry_grid(d.p, grid_, opt);
    set(r, 0, static_cast<double>(s.feasible_count) / s.total);
    return r;
  }

 private:
  SymmetryGrid grid_;
  SymmetryOptions opt_;
  double vmax_ = NAN;
};

// `seahop apex` with no actuator motion: does the passive step bottom the spring out (1/0), and its shortest
// spring length [m].
class PassiveBottomsOutMetric : public MetricBase {
 public:
  explicit PassiveBottomsOutMetric(Options& o)
      : MetricBase("passive_bottoms_out", {"passive_bottoms_out.bottomed_out", "passive_bottoms_out.min_spring_length"}) {
    o.check_all_known(name_);
  }
  MetricResult evaluate(const SweepDesign& d) const override {
    MetricResult r = blank();
    double alpha = 0;
    if (!design_alpha(d, &alpha, &r)) return r;
    StepOptions opt;  // the defaults of `seahop apex` (rtol 1e-10)
    const StepResult s =
        apex_step(d.p, d.xdot, d.y, alpha, ActuatorProfile::step(MotionClass::none, 0, 0, d.p.v_max, d.p.a_max), opt);
    if (s.status == StepStatus::no_touchdown) {
      r.status = to_string(s.status);
      return r;
    }
    set(r, 0, s.bottomed_out ? 1.0 : 0.0);
    set(r, 1, s.min_spring_length);
    if (s.status != StepStatus::ok) r.status = to_string(s.status);  // the stance happened, the step failed
    return r;
  }
};

}  // namespace

void SweepMetric::check(const SweepDesign&) const {}

const std::vector<std::string>& sweep_metric_names() {
  static const std::vector<std::string> names{"neutral_alpha_td", "min_precompression_passive", "family_area",
                                              "ocp_area", "deadbeat_dh", "symmetry_feasible_fraction",
                                              "passive_bottoms_out"};
  return names;
}

std::shared_ptr<const SweepMetric> make_sweep_metric(const std::string& name, const nlohmann::json& options,
                                                     const Where& where) {
  Options o(options, where);
  if (name == "neutral_alpha_td") return std::make_shared<NeutralAlphaMetric>(o);
  if (name == "min_precompression_passive") return std::make_shared<MinPrecompressionMetric>(o);
  if (name == "family_area") return std::make_shared<FamilyAreaMetric>(o);
  if (name == "ocp_area") return std::make_shared<OcpAreaMetric>(o);
  if (name == "deadbeat_dh") return std::make_shared<DeadbeatMetric>(o);
  if (name == "symmetry_feasible_fraction") return std::make_shared<SymmetryMetric>(o);
  if (name == "passive_bottoms_out") return std::make_shared<PassiveBottomsOutMetric>(o);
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

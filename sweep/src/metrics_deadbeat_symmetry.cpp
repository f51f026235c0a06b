// The sweep metrics of `seahop deadbeat` (terrain tolerance) and `seahop symmetry` (enforced-symmetry
// feasibility), each with its command's library call and defaults.
#include "metric_base.h"

#include "seahop/base/validate.h"
#include "seahop/deadbeat/deadbeat.h"
#include "seahop/deadbeat/deadbeat_ocp.h"
#include "seahop/symmetry/symmetry.h"

namespace seahop::sweep_detail {
namespace {

// `seahop deadbeat`: the largest unsensed drop dh_min and rise dh_max the deadbeat controller absorbs [m].
// The dh grid of the command is not computed: the edges do not depend on it.
class DeadbeatMetric : public MetricBase {
 public:
  explicit DeadbeatMetric(MetricOptions& o) : MetricBase("deadbeat_dh", {"deadbeat_dh.dh_min", "deadbeat_dh.dh_max"}) {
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
    if (motion_ == "ocp") t = terrain_tolerance_ocp(d.p, xt, yt, {topt_, oo_});
    else t = terrain_tolerance(d.p, xt, yt, {topt_, opt_});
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
  explicit SymmetryMetric(MetricOptions& o) : MetricBase("symmetry_feasible_fraction", {"symmetry_feasible_fraction"}) {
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
    check_touchdown_deg(alpha_deg, o.where("alpha_td"));
    grid_.alpha_td = alpha_deg * M_PI / 180;
    if (o.has("vmax")) {
      vmax_ = o.number("vmax", 0);
      if (!(vmax_ > 0)) throw InputError(o.where("vmax") + ": expected a positive speed [m/s]");
    }
    grid_.point.curve_samples = o.integer("samples", 41, 2, 10000);
    o.check_all_known(name_);
    options_ = {{"grid", {grid_.n_xdot, grid_.n_y}}, {"xdot_range", {xr[0], xr[1]}}, {"y_range", {yr[0], yr[1]}},
                {"alpha_td", alpha_deg}, {"vmax", std::isnan(vmax_) ? nlohmann::json("the design's v_max") : nlohmann::json(vmax_)},
                {"samples", grid_.point.curve_samples}};
  }
  MetricResult evaluate(const SweepDesign& d) const override {
    MetricResult r = blank();
    SymmetryGrid grid = grid_;
    grid.point.v_max = std::isnan(vmax_) ? d.p.v_max : vmax_;
    const SymmetrySummary s = symmetry_grid(d.p, grid);
    set(r, 0, static_cast<double>(s.feasible_count) / s.total);
    return r;
  }

 private:
  SymmetryGrid grid_;
  double vmax_ = NAN;
};

}  // namespace

std::shared_ptr<const SweepMetric> make_deadbeat_metric(MetricOptions& o) { return std::make_shared<DeadbeatMetric>(o); }
std::shared_ptr<const SweepMetric> make_symmetry_metric(MetricOptions& o) { return std::make_shared<SymmetryMetric>(o); }

}  // namespace seahop::sweep_detail

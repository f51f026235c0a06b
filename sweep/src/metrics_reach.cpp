// The sweep metrics of the apex step and the reachable sets: `seahop neutral`, `precompression`'s
// smallest passive precompression, `reach --method sample` and `--method ocp`, and the passive step's
// bottoming out. Each calls its command's library function with the command's defaults.
#include "metric_base.h"

#include "seahop/models/actuator.h"
#include "seahop/reach/families.h"
#include "seahop/reach/true_boundary.h"

namespace seahop::sweep_detail {
namespace {

// `seahop neutral`: the touchdown angle of the passive step that keeps the apex speed [deg].
class NeutralAlphaMetric : public MetricBase {
 public:
  explicit NeutralAlphaMetric(MetricOptions& o) : MetricBase("neutral_alpha_td", {"neutral_alpha_td"}) {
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
  explicit MinPrecompressionMetric(MetricOptions& o) : MetricBase("min_precompression_passive", {"min_precompression_passive"}) {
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
  explicit FamilyAreaMetric(MetricOptions& o) : MetricBase("family_area", {}) {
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

// `seahop reach --method ocp`: area of the true boundary [m^2/s] (and, where the trace is both, of the
// epsilon-constraint tracer that cross-checks it): the command's library call, true_boundary, with the same
// options, less the family comparisons and step lengths that this metric does not report.
class OcpAreaMetric : public MetricBase {
 public:
  explicit OcpAreaMetric(MetricOptions& o) : MetricBase("ocp_area", {}) {
    // One line per option; an option the boundary gains is added here under the command's name.
    const std::string limits = o.choice("limits", "accel", {"accel", "ramp", "unit"});
    o_.boundary.ocp.limits = ocp::parse_limits(limits, o.where("limits"));
    o_.boundary.ocp.spring_limit = o.on_off("spring_limit", false);
    const std::string trace = o.choice("trace", "auto", {"rays", "sweep", "both", "auto"});
    o_.trace = trace;
    o_.boundary.points = o.integer("points", 64, 3, 4096);
    o_.boundary.ocp.intervals = o.integer("intervals", 32, 4, 1000);
    o_.boundary.accuracy.tol = o.number("tol", 1e-5);
    if (!(o_.boundary.accuracy.tol > 0 && o_.boundary.accuracy.tol < 1))
      throw InputError(o.where("tol") + ": expected a number in (0, 1) [m, m/s]");
    const std::string mesh = o.choice("mesh", "adaptive", {"adaptive", "uniform"});
    o_.boundary.accuracy.mode = ocp::parse_mesh_mode(mesh, o.where("mesh"));
    const std::string vertices = o.choice("vertices", "collocation", {"collocation", "structure"});
    o_.boundary.structure_vertices = vertices == "structure";
    if (o_.boundary.structure_vertices && o_.boundary.ocp.limits == ocp::ActuatorLimits::unit)
      throw InputError(o.where("vertices") + ": structure has no effect with limits unit (the switching "
                       "structure covers accel and ramp limits)");
    const std::string scheme = o.choice("scheme", "hermite-simpson", {"hermite-simpson", "trapezoid"});
    o_.boundary.ocp.scheme = ocp::parse_scheme(scheme, o.where("scheme"));
    const std::string hessian = o.choice("hessian", "exact", {"exact", "lbfgs"});
    o_.boundary.ocp.solver.hessian = hessian == "exact" ? ocp::HessianMode::exact : ocp::HessianMode::lbfgs;
    o_.boundary.probe = o.on_off("probe", true);
    std::tie(o_.compare_grid.n_t0, o_.compare_grid.n_A) = o.grid("compare_grid", {41, 41}, 1e6);
    o_.refine = o.on_off("refine", true);
    o_.compare = false;  // the families only as refinement targets
    o_.step_length = false;
    o_.boundary.refine_budget = o.integer("refine_budget", 64, 0, 100000);
    o.check_all_known(name_);
    // The boundary's own accuracy: the larger of its vertices' estimated error and its chord sag [m, m/s].
    columns_ = {name_ + ".area", name_ + ".max_error_estimate"};
    if (resolve_trace(trace, o_.boundary.ocp.limits) == "both") columns_.push_back(name_ + ".area_sweep");
    options_ = {{"limits", limits}, {"spring_limit", o_.boundary.ocp.spring_limit ? "on" : "off"}, {"trace", trace},
                {"points", o_.boundary.points}, {"intervals", o_.boundary.ocp.intervals}, {"tol", o_.boundary.accuracy.tol}, {"mesh", mesh}, {"vertices", vertices},
                {"scheme", scheme}, {"hessian", hessian},
                {"probe", o_.boundary.probe ? "on" : "off"}, {"compare_grid", {o_.compare_grid.n_t0, o_.compare_grid.n_A}},
                {"refine", o_.refine ? "on" : "off"}, {"refine_budget", o_.boundary.refine_budget}};
  }
  MetricResult evaluate(const SweepDesign& d) const override {
    MetricResult r = blank();
    TrueBoundaryOptions o = o_;
    o.boundary.xdot = d.xdot;
    o.boundary.y = d.y;
    if (!design_alpha(d, &o.boundary.alpha_td, &r)) return r;
    const TrueBoundaryResult t = true_boundary(d.p, o);
    const BoundaryResult& b = t.traced.boundary;
    r.status = to_string(b.status);
    if (b.status != BoundaryStatus::ok) return r;
    set(r, 0, b.area);
    if (std::isfinite(b.accuracy.max_error_estimate)) r.values[1] = b.accuracy.max_error_estimate;
    else r.status = "no_error_estimate";  // the area stands; some vertex has no estimate (docs/ocp.md)
    if (t.trace_used == "both") set(r, 2, t.traced.slices.area);
    return r;
  }
  bool thread_safe() const override { return false; }

 private:
  TrueBoundaryOptions o_;  // as the command's, without its comparisons and step lengths
};

// `seahop apex` with no actuator motion: does the passive step bottom the spring out (1/0), and its shortest
// spring length [m].
class PassiveBottomsOutMetric : public MetricBase {
 public:
  explicit PassiveBottomsOutMetric(MetricOptions& o)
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

std::shared_ptr<const SweepMetric> make_neutral_alpha_metric(MetricOptions& o) { return std::make_shared<NeutralAlphaMetric>(o); }
std::shared_ptr<const SweepMetric> make_min_precompression_metric(MetricOptions& o) { return std::make_shared<MinPrecompressionMetric>(o); }
std::shared_ptr<const SweepMetric> make_family_area_metric(MetricOptions& o) { return std::make_shared<FamilyAreaMetric>(o); }
std::shared_ptr<const SweepMetric> make_ocp_area_metric(MetricOptions& o) { return std::make_shared<OcpAreaMetric>(o); }
std::shared_ptr<const SweepMetric> make_passive_bottoms_out_metric(MetricOptions& o) { return std::make_shared<PassiveBottomsOutMetric>(o); }

}  // namespace seahop::sweep_detail

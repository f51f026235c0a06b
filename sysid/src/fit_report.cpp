#include <algorithm>
#include <cmath>

#include <nlohmann/json.hpp>

#include "seahop/models/io.h"
#include "seahop/models/svg.h"
#include "seahop/sysid/fit.h"

namespace seahop::sysid {
namespace {

nlohmann::json estimate(const Estimate& e) {
  return {{"value", finite_or_null(e.value)}, {"sigma", finite_or_null(e.sigma)}};
}

}  // namespace

nlohmann::json to_json(const FitResult& r) {
  nlohmann::json j;
  j["k"] = estimate(r.k);
  j["precompression"] = estimate(r.precompression);
  j["mass"] = estimate(r.mass);
  j["damping"] = estimate(r.damping);
  j["friction"] = estimate(r.friction);
  j["omega_n"] = estimate(r.omega_n);
  j["zeta"] = estimate(r.zeta);
  j["units"] = {{"k", "N/m"},      {"precompression", "m"}, {"mass", "kg"}, {"damping", "N s/m"},
                {"friction", "N"}, {"omega_n", "rad/s"},    {"zeta", "1"}};
  j["parameter_order"] = {"k", "precompression", "mass", "damping", "friction"};
  if (r.covariance_status == CovarianceStatus::ok) {
    nlohmann::json m = nlohmann::json::array();
    for (int a = 0; a < 5; ++a) {
      nlohmann::json row = nlohmann::json::array();
      for (int b = 0; b < 5; ++b) row.push_back(finite_or_null(r.correlation(a, b)));
      m.push_back(row);
    }
    j["correlation"] = m;
  } else {
    j["correlation"] = nullptr;
  }
  j["logs"] = nlohmann::json::array();
  for (const LogFit& l : r.logs)
    j["logs"].push_back({{"file", l.file},
                         {"added_mass", l.added_mass},
                         {"fit_percent", finite_or_null(l.fit_percent)},
                         {"rms", finite_or_null(l.rms)},
                         {"t_release", finite_or_null(l.t_release)},
                         {"height_offset", finite_or_null(l.height_offset)}});
  j["solver"] = {{"status", to_string(r.status)},
                 {"iterations", r.iterations},
                 {"time", r.time},
                 {"covariance", to_string(r.covariance_status)},
                 {"covariance_time", r.covariance_time},
                 {"covariance_model", r.covariance_model},
                 {"white_noise_sigmas",
                  {{"k", finite_or_null(r.white_sigmas[0].sigma)},
                   {"precompression", finite_or_null(r.white_sigmas[1].sigma)},
                   {"mass", finite_or_null(r.white_sigmas[2].sigma)},
                   {"damping", finite_or_null(r.white_sigmas[3].sigma)},
                   {"friction", finite_or_null(r.white_sigmas[4].sigma)}}},
                 {"final_cost", finite_or_null(r.final_cost)},
                 {"residuals", r.residuals},
                 {"message", r.message}};
  j["noise"] = {{"sigma", finite_or_null(r.noise)},
                {"source", r.noise_given ? "given" : "estimated"},
                {"quantization", r.quantization},
                {"quantization_sigma", r.quantization_sigma},
                {"residual_scale", finite_or_null(r.residual_scale)}};
  return j;
}

std::string fit_plot_svg(const std::vector<DropLog>& logs, const FitResult& r, double g) {
  SvgPlot fit("Drop tests: measured vs fitted leg compression", "t - t_release [s]", "leg compression [mm]");
  SvgPlot res("Residuals (model - measured)", "t - t_release [s]", "residual [um]");
  const char* colors[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd"};
  // A few logs: the first two at the lightest and the first two at the heaviest added mass.
  std::vector<size_t> pick;
  if (!logs.empty() && logs.size() == r.logs.size()) {
    double lo = logs[0].added_mass, hi = lo;
    for (const auto& l : logs) lo = std::min(lo, l.added_mass), hi = std::max(hi, l.added_mass);
    for (double m : {lo, hi})
      for (size_t i = 0, n = 0; i < logs.size() && n < 2; ++i)
        if (logs[i].added_mass == m && std::find(pick.begin(), pick.end(), i) == pick.end()) pick.push_back(i), ++n;
  }
  for (size_t c = 0; c < pick.size(); ++c) {
    const DropLog& log = logs[pick[c]];
    const LogFit& lf = r.logs[pick[c]];
    const std::vector<double> x = fitted_compression(log, lf, r, g);
    const size_t every = std::max<size_t>(1, log.size() / 600);
    std::vector<Point2> meas, model, resid;
    for (size_t j = 0; j < log.size(); j += every) {
      const double tt = log.t[j] - lf.t_release;
      meas.push_back({tt, 1e3 * log.leg_compression[j]});
      model.push_back({tt, 1e3 * x[j]});
      resid.push_back({tt, 1e6 * (x[j] - log.leg_compression[j])});
    }
    char label[96];
    std::snprintf(label, sizeof label, "%s (+%.2f kg)", lf.file.c_str(), lf.added_mass);
    fit.points(meas, colors[c], 1.2, std::string(label) + " measured");
    fit.line(model, colors[c], 1.2, "fitted");
    res.points(resid, colors[c], 1.0, label);
  }
  return svg_document({fit, res});
}

}  // namespace seahop::sysid

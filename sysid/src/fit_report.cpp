#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "seahop/base/io.h"
#include "seahop/plot/svg.h"
#include "seahop/sysid/fit.h"

namespace seahop::sysid {
namespace {

nlohmann::json estimate(const Estimate& e) {
  return {{"value", finite_or_null(e.value)}, {"sigma", finite_or_null(e.sigma)}};
}

// "" where the fit or its covariance stopped before a model was chosen.
std::string covariance_model_text(const FitResult& r) {
  return r.covariance_model ? to_string(*r.covariance_model) : "";
}

}  // namespace

nlohmann::json to_json(const FitResult& r) {
  nlohmann::json j;
  j["k"] = estimate(r.k);
  j["precompression"] = estimate(r.precompression);
  j["M"] = estimate(r.mass);
  j["c_k"] = estimate(r.damping);
  j["F_k"] = estimate(r.friction);
  j["omega_n"] = estimate(r.omega_n);
  j["zeta"] = estimate(r.zeta);
  j["units"] = {{"k", "N/m"}, {"precompression", "m"}, {"M", "kg"}, {"c_k", "N s/m"},
                {"F_k", "N"}, {"omega_n", "rad/s"},    {"zeta", "1"}};
  j["parameter_order"] = {"k", "precompression", "M", "c_k", "F_k"};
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
                 {"covariance_model", covariance_model_text(r)},
                 {"white_noise_sigmas",
                  {{"k", finite_or_null(r.white_sigmas[0].sigma)},
                   {"precompression", finite_or_null(r.white_sigmas[1].sigma)},
                   {"M", finite_or_null(r.white_sigmas[2].sigma)},
                   {"c_k", finite_or_null(r.white_sigmas[3].sigma)},
                   {"F_k", finite_or_null(r.white_sigmas[4].sigma)}}},
                 {"final_cost", finite_or_null(r.final_cost)},
                 {"residuals", r.residuals},
                 {"message", r.message}};
  if (!r.suspect_log.empty()) j["solver"]["suspect_log"] = r.suspect_log;
  j["noise"] = {{"sigma", finite_or_null(r.noise)},
                {"source", r.noise_given ? "given" : "estimated"},
                {"quantization", r.quantization},
                {"quantization_sigma", r.quantization_sigma},
                {"residual_scale", finite_or_null(r.residual_scale)}};
  return j;
}

namespace {

// "name = value ± sigma unit" with sigma to two significant digits and the value rounded to the same
// decimal place (a value is not rounded more coarsely than its uncertainty).
std::string estimate_text(const char* name, const Estimate& e, double scale, const char* unit) {
  char b[160];
  const double v = e.value * scale, sd = e.sigma * scale;
  const std::string u = *unit ? std::string(" ") + unit : "";
  if (!std::isfinite(v)) {
    std::snprintf(b, sizeof b, "%s: no value", name);
  } else if (std::isfinite(sd) && sd > 0) {
    const int decimals = std::clamp(1 - int(std::floor(std::log10(sd))), 0, 12);
    std::snprintf(b, sizeof b, "%s = %.*f \u00b1 %.*f%s", name, decimals, v, decimals, sd, u.c_str());
  } else {
    std::snprintf(b, sizeof b, "%s = %.4g%s (no sigma)", name, v, u.c_str());
  }
  return b;
}

}  // namespace

std::string fit_plot_svg(const std::vector<DropLog>& logs, const FitResult& r, double g, const FigureOptions& fig) {
  // A few logs: the first two at the lightest and the first two at the heaviest added mass.
  std::vector<size_t> pick;
  if (!logs.empty() && logs.size() == r.logs.size()) {
    double lo = logs[0].added_mass, hi = lo;
    for (const auto& l : logs) lo = std::min(lo, l.added_mass), hi = std::max(hi, l.added_mass);
    for (double m : {lo, hi})
      for (size_t i = 0, n = 0; i < logs.size() && n < 2; ++i)
        if (logs[i].added_mass == m && std::find(pick.begin(), pick.end(), i) == pick.end()) pick.push_back(i), ++n;
  }
  char title[160];
  std::snprintf(title, sizeof title, "Drop tests: measured (markers) vs fitted model (lines), %zu of %zu logs shown",
                pick.size(), logs.size());
  SvgPlot fit(title, "t - t_release [s]", "leg compression [mm]");
  SvgPlot res("Residuals (model - measured)", "t - t_release [s]", "residual [\u00b5m]");
  for (size_t c = 0; c < pick.size(); ++c) {
    const DropLog& log = logs[pick[c]];
    const LogFit& lf = r.logs[pick[c]];
    const std::vector<double> x = fitted_compression(log, lf, r, g);
    // Markers are thinned (every sample of a 3 s log at 1 kHz would hide the line), each log's at its own
    // phase of the thinning, so that two logs of one mass, which lie on each other, interleave their
    // markers instead of hiding one another; the line is not thinned.
    const size_t every = std::max<size_t>(1, log.size() / 60), every_line = std::max<size_t>(1, log.size() / 800);
    std::vector<Point2> meas, model, resid;
    for (size_t j = (c % 2) * every / 2; j < log.size(); j += every) {
      const double tt = log.t[j] - lf.t_release;
      meas.push_back({tt, 1e3 * log.leg_compression[j]});
      resid.push_back({tt, 1e6 * (x[j] - log.leg_compression[j])});
    }
    for (size_t j = 0; j < log.size(); j += every_line) model.push_back({log.t[j] - lf.t_release, 1e3 * x[j]});
    char label[96];
    std::snprintf(label, sizeof label, "%s (+%.2f kg)", lf.file.c_str(), lf.added_mass);
    // Logs of one mass lie on each other: each log its own colour and marker, the second of a mass paler,
    // and its fitted line dashed.
    Style pts = series_style(c, 1.6);
    pts.opacity = c % 2 ? 0.35 : 0.85;
    Style ln = series_style(6, 0.7);
    ln.dash = c % 2 ? "3,2" : "";
    fit.points(meas, pts, label);
    fit.line(model, ln, c + 1 == pick.size() ? "fitted model (dashed: 2nd log of a mass)" : "");
    res.points(resid, pts);
  }
  fit.caption({estimate_text("k", r.k, 1, "N/m"), estimate_text("precompression", r.precompression, 1e3, "mm"),
               estimate_text("M", r.mass, 1, "kg"), estimate_text("c_k", r.damping, 1, "N s/m"),
               estimate_text("F_k", r.friction, 1, "N"), estimate_text("omega_n", r.omega_n, 1, "rad/s"),
               estimate_text("zeta", r.zeta, 1, ""),
               std::string("fit ") + to_string(r.status) + ", 1 sigma (" + covariance_model_text(r) + ")"});
  return svg_document({fit, res}, fig);
}

}  // namespace seahop::sysid

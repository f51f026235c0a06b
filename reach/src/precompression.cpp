// Reachable regions over spring precompressions (precompression.h).
#include "seahop/reach/precompression.h"

#include <cmath>

#include <nlohmann/json.hpp>

#include "seahop/base/io.h"
#include "seahop/reach/plots.h"
#include "seahop/region/region_io.h"

namespace seahop {

std::string to_string(PrecompressionStatus s) {
  return s == PrecompressionStatus::ok ? "ok" : "no_neutral_angle";
}

PrecompressionResult precompression_regions(const Params& base, const PrecompressionOptions& o) {
  PrecompressionResult r;
  const long families = static_cast<long>(o.motions.size() * o.values.size());
  long done = 0;
  for (const double pc : o.values) {
    Params p = base;
    set_param(p, "precompression", pc);
    PrecompressionValue v;
    v.precompression = pc;
    const NeutralResult n = neutral_touchdown_angle(p, o.xdot, o.y);
    if (!n.ok) {
      v.status = PrecompressionStatus::no_neutral_angle;
      report(o.progress, "families", done += static_cast<long>(o.motions.size()), families);
    } else {
      v.alpha_td = n.alpha_td;
      for (MotionClass m : o.motions) {
        v.families.push_back(family_regions(p, {o.xdot, o.y, n.alpha_td}, m, o.grid));
        report(o.progress, "families", ++done, families);
      }
    }
    r.values.push_back(std::move(v));
  }
  r.min_precompression_passive = min_precompression_passive(base, o.xdot, o.y);
  return r;
}

nlohmann::json to_json(const PrecompressionResult& r, MotionClass drawn) {
  nlohmann::json j;
  j["values"] = nlohmann::json::array();
  for (const PrecompressionValue& v : r.values) {
    nlohmann::json e{{"precompression", v.precompression}, {"status", to_string(v.status)}};
    if (v.status != PrecompressionStatus::ok) {
      e["alpha_td_deg"] = nullptr;
    } else {
      e["alpha_td_deg"] = v.alpha_td * 180 / M_PI;
      for (const FamilyRegions& f : v.families) {
        e["areas"][to_string(f.motion)] = {{"no_limit", f.concave[0].area()}, {"limit", f.concave[1].area()}};
        if (f.motion == drawn) e["regions"] = {{"no_limit", to_json(f.concave[0])}, {"limit", to_json(f.concave[1])}};
      }
    }
    j["values"].push_back(e);
  }
  j["min_precompression_passive"] = finite_or_null(r.min_precompression_passive);
  return j;
}

SvgPlot precompression_figure(const PrecompressionResult& r, MotionClass drawn, const std::string& title) {
  SvgPlot plot = apex_plot(title);
  // Each value's region over the ones before it: the regions shrink and move as p grows, and a region's
  // lobes may lie inside an earlier region that is smaller in all, so that largest-first fills would tint
  // them with the other value's colour.
  plot.fills_in_order();
  for (size_t index = 0; index < r.values.size(); ++index) {
    const PrecompressionValue& v = r.values[index];
    if (v.status != PrecompressionStatus::ok) {
      plot.note(precompression_label(v.precompression) + ": no neutral touchdown angle");
      continue;
    }
    for (const FamilyRegions& f : v.families)
      if (f.motion == drawn) draw_precompression(plot, index, v.precompression, f.concave[0], f.concave[1]);
  }
  return plot;
}

}  // namespace seahop

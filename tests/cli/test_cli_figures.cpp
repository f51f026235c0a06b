// Every SVG the commands write, read back: each panel's legend lies inside its frame and lists every
// labelled series exactly once, and the figures carry what they promise (one legend entry per
// precompression, a phase panel in bode.svg, the fitted values in fit.svg, gaps and axis markers for
// failed nodes in deadbeat.svg).
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "../plot/svg_check.h"
#include "cli_run.h"

namespace {

using seahop::svgcheck::Panel;

std::vector<Panel> checked_panels(const std::string& path) {
  const std::string svg = slurp(path);
  EXPECT_FALSE(svg.empty()) << path;
  const auto ps = seahop::svgcheck::panels(svg);
  EXPECT_FALSE(ps.empty()) << path;
  for (size_t i = 0; i < ps.size(); ++i) {
    const Panel& p = ps[i];
    EXPECT_EQ(p.entries, p.series) << path << " panel " << i << ": legend entries vs labelled series";
    if (!p.entries.empty()) {
      EXPECT_TRUE(p.has_legend) << path << " panel " << i;
      EXPECT_TRUE(p.legend.inside(p.frame)) << path << " panel " << i << ": legend outside the frame";
    }
    if (p.has_caption) {
      EXPECT_TRUE(p.caption.inside(p.frame)) << path << " panel " << i;
    }
  }
  return ps;
}

size_t count_with(const std::vector<std::string>& v, const std::string& part) {
  return size_t(std::count_if(v.begin(), v.end(), [&](const std::string& s) { return s.find(part) != std::string::npos; }));
}

}  // namespace

TEST(CliFigures, EverySvgHasItsLegendInsideTheFrameAndOneEntryPerSeries) {
  const std::string d = ::testing::TempDir() + "figures_" + std::to_string(::getpid());
  auto run = [&](const std::string& args) { EXPECT_EQ(run_seahop(args).code, 0) << args; };
  run("reach --preset new --grid 9x9 --out " + d + "/reach");
  run("precompression --values 0,0.04,0.08 --grid 7x7 --out " + d + "/pc");
  run("deadbeat --preset new --target 1.0,0.7 --motion accel --dh-range -0.15,0.15 --dh-count 31 --out " + d + "/db");
  run("hopper-b step --out " + d + "/step");
  run("hopper-b bode --points 40 --out " + d + "/bode");
  run("symmetry --preset symmetry --grid 8x6 --out " + d + "/sym");
  run("run --preset new --random-terrain 0.03 --steps 5 --seed 1 --out " + d + "/run");
  run("sysid simulate --drops 2 --added-masses 0,1.5 --duration 1.5 --seed 3 --out " + d + "/drops");
  run("sysid fit " + d + "/drops/manifest.yaml --out " + d + "/fit");

  int files = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(d))
    if (e.path().extension() == ".svg") {
      checked_panels(e.path().string());
      ++files;
    }
  EXPECT_EQ(files, 10);

  // Regions: the settings with and without the spring limit are distinct entries for every class.
  const auto region = checked_panels(d + "/reach/region.svg");
  for (const char* c : {"unit", "ramp", "accel"}) {
    EXPECT_EQ(count_with(region[0].entries, std::string(c) + " (spring limit)"), 1u) << c;
    EXPECT_EQ(count_with(region[0].entries, std::string(c) + " (no spring limit)"), 1u) << c;
  }
  // Precompression: each value named in the legend (a region or "empty" note per setting).
  const auto pc = checked_panels(d + "/pc/precompression.svg");
  for (const char* v : {"p = 0 cm", "p = 4 cm", "p = 8 cm"}) EXPECT_EQ(count_with(pc[0].entries, v), 2u) << v;
  // Bode: magnitude and phase.
  EXPECT_EQ(checked_panels(d + "/bode/bode.svg").size(), 2u);
  // fit.svg: the fitted values with their sigmas in a caption box.
  const std::string fit = slurp(d + "/fit/fit.svg");
  EXPECT_TRUE(checked_panels(d + "/fit/fit.svg")[0].has_caption);
  for (const char* k : {"k = ", "precompression = ", "M = ", "c_k = ", "F_k = "}) EXPECT_NE(fit.find(k), std::string::npos) << k;
  // deadbeat.svg: the failed nodes of deadbeat.json are gaps and axis markers, in both panels.
  const auto db = nlohmann::json::parse(slurp(d + "/db/deadbeat.json"));
  int failed = 0;
  for (const auto& g : db["grid"]) failed += g["status"] != "ok";
  const auto dbp = checked_panels(d + "/db/deadbeat.svg");
  ASSERT_EQ(dbp.size(), 2u);
  if (failed > 0)
    for (const auto& p : dbp) {
      EXPECT_EQ(count_with(p.entries, "no command"), 1u);
      EXPECT_GE(p.polylines, 2) << "a gap splits the curve";
    }
  // Symmetry: the +-v_max and travel lines are in the legends.
  EXPECT_EQ(count_with(checked_panels(d + "/sym/symmetry_fig7.svg")[1].entries, "v_max"), 1u);
  EXPECT_EQ(count_with(checked_panels(d + "/sym/symmetry_fig8.svg")[0].entries, "actuator travel"), 1u);
}

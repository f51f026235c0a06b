// Every figure the commands write, read back: each is sized in inches with text of at least 7 pt at the
// figure's width, each panel's legend lies inside its frame (or below it) and hides no data, each axis runs
// at most 15 % of the data's span beyond the data (tests/plot/svg_check.h: paper_checks), every labelled
// series has one legend entry; and each figure carries what it promises. The figure options: the formats
// come out, a bad width or format exits 2 naming the option.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "../plot/svg_check.h"
#include "cli_run.h"

namespace {

using seahop::svgcheck::Panel;

// Runs one command (small grids) into a fresh folder named for the test; returns the folder. Each test runs
// its own command: ctest runs every test in a process of its own.
std::string run_into(const std::string& name, const std::string& args) {
  const std::string d = fresh_dir("figures_" + name);
  const CliResult r = run_seahop(args + " --out " + d);
  EXPECT_EQ(r.code, 0) << args << "\n" << r.err;
  return d;
}

// The figure's panels, after the paper checks and the legend-entry check.
std::vector<Panel> checked(const std::string& path) {
  const std::string svg = slurp(path);
  EXPECT_FALSE(svg.empty()) << path;
  for (const std::string& why : seahop::svgcheck::paper_checks(svg)) ADD_FAILURE() << path << ": " << why;
  const auto ps = seahop::svgcheck::panels(svg);
  EXPECT_FALSE(ps.empty()) << path;
  for (size_t i = 0; i < ps.size(); ++i) {
    EXPECT_EQ(ps[i].entries, ps[i].series) << path << " panel " << i << ": legend entries vs labelled series";
    if (!ps[i].entries.empty()) EXPECT_TRUE(ps[i].has_legend) << path << " panel " << i;
  }
  return ps;
}

size_t count_with(const std::vector<std::string>& v, const std::string& part) {
  return size_t(std::count_if(v.begin(), v.end(), [&](const std::string& s) { return s.find(part) != std::string::npos; }));
}

size_t count_starting(const std::vector<std::string>& v, const std::string& prefix) {
  return size_t(std::count_if(v.begin(), v.end(), [&](const std::string& s) { return s.rfind(prefix, 0) == 0; }));
}

}  // namespace

TEST(CliFigures, RegionSvg) {
  const auto region = checked(run_into("reach", "reach --preset new --grid 9x9") + "/region.svg");
  // The settings with and without the spring limit are distinct entries for every class.
  for (const char* c : {"unit", "ramp", "accel"}) {
    EXPECT_EQ(count_with(region[0].entries, std::string(c) + " (spring limit)"), 1u) << c;
    EXPECT_EQ(count_with(region[0].entries, std::string(c) + " (no spring limit)"), 1u) << c;
  }
}

TEST(CliFigures, PrecompressionSvg) {
  const auto pc = checked(run_into("pc", "precompression --values 0,0.02,0.04,0.06,0.08 --grid 7x7") + "/precompression.svg");
  for (const char* v : {"p = 0 cm", "p = 2 cm", "p = 4 cm", "p = 8 cm"}) EXPECT_EQ(count_with(pc[0].entries, v), 2u) << v;
}

TEST(CliFigures, DeadbeatSvg) {
  // The failed nodes of deadbeat.json are gaps and axis markers, in both panels.
  const std::string d = run_into("db", "deadbeat --preset new --target 1.0,0.7 --motion accel --dh-count 21");
  const auto db = nlohmann::json::parse(slurp(d + "/deadbeat.json"));
  int failed = 0;
  for (const auto& g : db["grid"]) failed += g["status"] != "ok";
  const auto dbp = checked(d + "/deadbeat.svg");
  ASSERT_EQ(dbp.size(), 2u);
  // One legend, in the upper panel, for what both share.
  EXPECT_FALSE(dbp[1].has_legend);
  if (failed > 0) {
    EXPECT_EQ(count_with(dbp[0].entries, "no command"), 1u);
    for (const auto& p : dbp) {
      EXPECT_GE(p.axis_marks.size(), size_t(failed)) << "a marker per failed node";
      EXPECT_GE(p.polylines, 2) << "a gap splits the curve";
    }
  }
  // The curves run out to the edges found: dh_max is no further right than the last vertex of the A curve
  // (dh_max inside the figure's data, drawn as its line).
  ASSERT_EQ(dbp[0].ref_x.size(), 2u);
  double right = -1e300;
  for (const auto& c : dbp[0].curves)
    if (c.size() > 2)
      for (const auto& v : c) right = std::max(right, v.x);
  EXPECT_NEAR(right, std::max(dbp[0].ref_x[0], dbp[0].ref_x[1]), 0.2);
}

TEST(CliFigures, HopperBStepSvg) {
  const auto ps = checked(run_into("step", "hopper-b step") + "/step.svg");
  EXPECT_EQ(ps.size(), 3u) << "body height, foot clearance and actuator velocity on axes of their own";
}

TEST(CliFigures, HopperBBodeSvg) {
  const auto ps = checked(run_into("bode", "hopper-b bode --points 40") + "/bode.svg");
  ASSERT_EQ(ps.size(), 2u) << "magnitude and phase";
  EXPECT_TRUE(ps[0].has_legend);
  EXPECT_FALSE(ps[1].has_legend) << "one legend for both panels";
}

TEST(CliFigures, SymmetrySvgs) {
  const std::string d = run_into("sym", "symmetry --preset symmetry --grid 8x6");
  const auto f7 = checked(d + "/symmetry_fig7.svg"), f8 = checked(d + "/symmetry_fig8.svg");
  EXPECT_EQ(count_starting(f7[1].entries, "+-v_max"), 1u);
  EXPECT_EQ(count_starting(f8[0].entries, "actuator travel"), 1u);
  // A start within v_max that breaks a limit is not called feasible: Fig. 7a has a class of its own for it,
  // and a highlighted start's label names the limit it breaks, as symmetry.json's flags say.
  EXPECT_EQ(count_with(f7[0].entries, "feasible"), 0u);
  const auto j = nlohmann::json::parse(slurp(d + "/symmetry.json"));
  for (const auto& pt : j["points"]) {
    if (!pt["feasible"].get<bool>()) continue;
    char label[64];
    std::snprintf(label, sizeof label, "start %.2f m/s, %.3f m", pt["xdot"].get<double>(), pt["y"].get<double>());
    for (const auto& e : f8[0].entries)
      if (e.rfind(label, 0) == 0) {
        EXPECT_EQ(e.find("actuator travel") != std::string::npos, !pt["travel_ok"].get<bool>()) << e;
        EXPECT_EQ(e.find("spring limit") != std::string::npos, !pt["spring_ok"].get<bool>()) << e;
        EXPECT_EQ(e.find("spring stop") != std::string::npos, !pt["contact_ok"].get<bool>()) << e;
      }
  }
}

TEST(CliFigures, RunSvg) { checked(run_into("run", "run --preset new --random-terrain 0.03 --steps 5 --seed 1") + "/run.svg"); }

TEST(CliFigures, DropsAndFitSvg) {
  const std::string drops = run_into("drops", "sysid simulate --drops 2 --added-masses 0,1.5 --duration 1.5 --seed 3");
  checked(drops + "/drops.svg");
  const std::string d = run_into("fit", "sysid fit " + drops + "/manifest.yaml");
  const auto ps = checked(d + "/fit.svg");
  EXPECT_TRUE(ps[0].has_caption);
  const std::string fit = slurp(d + "/fit.svg");
  for (const char* k : {"k = ", "precompression = ", "M = ", "c_k = ", "F_k = "}) EXPECT_NE(fit.find(k), std::string::npos) << k;
  // Each value is rounded to its sigma's decimals, the sigma to two significant digits: against fit.json.
  const auto j = nlohmann::json::parse(slurp(d + "/fit.json"));
  const std::string k_line = fit.substr(fit.find("k = "), fit.find(" N/m") - fit.find("k = "));
  const size_t pm = k_line.find(" \u00b1 ");
  ASSERT_NE(pm, std::string::npos) << k_line;
  const std::string value = k_line.substr(4, pm - 4), sigma = k_line.substr(pm + 4);
  auto decimals = [](const std::string& t) { return t.find('.') == std::string::npos ? 0 : t.size() - t.find('.') - 1; };
  EXPECT_EQ(decimals(value), decimals(sigma)) << k_line;
  const double s = j["k"]["sigma"].get<double>();
  EXPECT_NEAR(std::stod(sigma), s, 0.05 * s) << k_line;
  EXPECT_NEAR(std::stod(value), j["k"]["value"].get<double>(), s) << k_line;
  // How many logs the figure shows of how many were fitted.
  EXPECT_NE(fit.find("4 of " + std::to_string(j["logs"].size()) + " logs shown"), std::string::npos);
}

TEST(CliFigures, ViabilitySvg) {
  checked(run_into("via", "viability --preset new --grid 9x9 --alpha 95:110:4 --terrain-grid 3 --family-grid 3x3 --threads 2") +
          "/viability.svg");
}

TEST(CliFigureOptions, FormatsComeOutAtTheWidthGiven) {
  const std::string d = fresh_dir("figure_formats");
  const CliResult r = run_seahop("hopper-b bode --points 20 --figure-width 5 --figure-format svg,pdf,png --figure-dpi 100 --out " + d);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string svg = slurp(d + "/bode.svg"), pdf = slurp(d + "/bode.pdf"), png = slurp(d + "/bode.png");
  EXPECT_NEAR(seahop::svgcheck::page(svg).width_in, 5.0, 1e-9);
  EXPECT_EQ(pdf.rfind("%PDF-", 0), 0u);
  ASSERT_GT(png.size(), 24u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  uint32_t w = 0;
  for (int i = 16; i < 20; ++i) w = (w << 8) | static_cast<unsigned char>(png[i]);
  EXPECT_EQ(w, 500u);  // 5 in at 100 dpi
  // Only what was asked for.
  const std::string d2 = fresh_dir("figure_pdf_only");
  ASSERT_EQ(run_seahop("hopper-b bode --points 20 --figure-format pdf --out " + d2).code, 0);
  EXPECT_TRUE(std::filesystem::exists(d2 + "/bode.pdf"));
  EXPECT_FALSE(std::filesystem::exists(d2 + "/bode.svg"));
}

TEST(CliFigureOptions, BadValuesExitTwoNamingTheOption) {
  const std::string d = fresh_dir("figure_bad");
  write_file(d + "/bode.svg", "earlier");
  for (const auto& [arg, option] : std::vector<std::pair<std::string, std::string>>{
           {"--figure-width 0", "--figure-width"},
           {"--figure-width -3", "--figure-width"},
           {"--figure-width nan", "--figure-width"},
           {"--figure-width 25", "--figure-width"},
           {"--figure-format eps", "--figure-format"},
           {"--figure-format svg,svg", "--figure-format"},
           {"--figure-format svg,", "--figure-format"},
           {"--figure-dpi 0", "--figure-dpi"}}) {
    const CliResult r = run_seahop("hopper-b bode --points 20 " + arg + " --out " + d);
    EXPECT_EQ(r.code, 2) << arg;
    EXPECT_NE(r.err.find(option), std::string::npos) << arg << ": " << r.err;
  }
  EXPECT_EQ(slurp(d + "/bode.svg"), "earlier") << "nothing written over";
  // run --policy writes no figure: a figure option there has no effect and is an error.
  const CliResult r = run_seahop("run --policy " + d + "/viability.json --figure-width 3 --out " + d);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--figure-width"), std::string::npos) << r.err;
}

TEST(CliFigures, BoundarySvg) {
  checked(run_into("boundary", "reach --preset new --method ocp --limits unit --points 6 --compare-grid 5x5 --mesh uniform "
                               "--intervals 16 --refine off --step-length off --threads 2") +
          "/boundary.svg");
}

TEST(CliFigures, SweepSvgs) {
  const std::string spec = write_file(fresh_dir("figures_sweep_spec") + "/spec.yaml",
                                      "preset: initial\nvary:\n  k: [1800, 2000, 2200]\n"
                                      "metrics: [neutral_alpha_td, min_precompression_passive]\n");
  const std::string d = run_into("sweep", "sweep " + spec + " --threads 2 --no-time");
  for (const char* f : {"/sweep_neutral_alpha_td.svg", "/sweep_min_precompression_passive.svg"}) checked(d + f);
  // Two varied keys: a heat map, its colour key below the cells.
  const std::string spec2 = write_file(fresh_dir("figures_sweep_spec2") + "/spec.yaml",
                                       "preset: initial\nvary:\n  k: [1600, 2000, 2400]\n"
                                       "  precompression: {from: 0.0, to: 0.06, steps: 3}\ncombine: product\n"
                                       "metrics: [neutral_alpha_td]\n");
  const auto map = checked(run_into("sweep2", "sweep " + spec2 + " --threads 2 --no-time") + "/sweep_neutral_alpha_td.svg");
  ASSERT_FALSE(map.empty());
  EXPECT_TRUE(map[0].has_legend);
}

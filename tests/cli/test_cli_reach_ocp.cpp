// `seahop reach --method ocp`: the boundary.json layout (boundary, solves, verification, refinement,
// inclusion, area ratio), the picture, and bad input (exit code 2, nothing written).
#include <algorithm>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "cli_run.h"

TEST(CliReachOcp, BoundaryJsonLayout) {
  const std::string dir = out_dir("reach_ocp");
  const CliResult r = run_seahop(
      "reach --method ocp --points 8 --intervals 16 --limits accel --preset new --spring-limit off "
      "--compare-grid 9x9 --step-length off --mesh uniform --tol 1e-3 --refine-budget 4 --out " + dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(dir + "/boundary.json"));
  EXPECT_EQ(j["method"], "ocp");
  EXPECT_EQ(j["limits"], "accel");
  EXPECT_EQ(j["spring_limit"], "off");
  // Every solve succeeded. The default --trace auto runs the rays alone with accelerated limits: no sweep,
  // no cross-check (TraceBothWritesTheSweepAndACrossCheck has those).
  EXPECT_EQ(j["status"], "ok");
  EXPECT_EQ(j["options"]["trace_used"], "rays");
  EXPECT_FALSE(j.contains("uncertain_arcs"));
  ASSERT_TRUE(j["boundary"]["vertices"].is_array());
  EXPECT_GE(j["boundary"]["vertices"].size(), 8u);  // the rays plus the extremes they did not hit
  EXPECT_EQ(j["boundary"]["vertices"][0].size(), 2u);
  EXPECT_GT(j["boundary"]["area"].get<double>(), 0.0);
  ASSERT_TRUE(j["solves"].is_array());
  ASSERT_FALSE(j["solves"].empty());
  for (const char* key : {"role", "status", "ipopt_status", "attempts", "apex", "apex_error"})
    EXPECT_TRUE(j["solves"][0].contains(key)) << key;
  const auto& v = j["verification"];
  ASSERT_TRUE(v["max_apex_error"].is_number());
  ASSERT_TRUE(v["max_limit_violation"].is_number());
  EXPECT_LT(v["max_apex_error"].get<double>(), 1e-3);
  EXPECT_LT(v["max_limit_violation"].get<double>(), 1e-6);
  for (const char* key : {"extra_solves", "rounds", "rays", "outside_before", "outside_after"})
    EXPECT_TRUE(j["refinement"][key].is_number()) << key;
  // Accelerated limits: only the accelerated family is admissible.
  ASSERT_TRUE(j["inclusion"]["accel"].is_number());
  EXPECT_FALSE(j["inclusion"].contains("unit"));
  const double inc = j["inclusion"]["accel"].get<double>();
  EXPECT_GE(inc, 0.0);
  EXPECT_LE(inc, 1.0);
  ASSERT_TRUE(j["area_ratio"]["accel"].is_number());
  EXPECT_GT(j["area_ratio"]["accel"].get<double>(), 0.0);
  const std::string svg = slurp(dir + "/boundary.svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  // Accuracy: the fixed mesh's error estimated per vertex (the adaptive mesh: tests/reach, tests/ocp).
  const auto& acc = j["accuracy"];
  EXPECT_EQ(acc["method"], "uniform");
  EXPECT_EQ(acc["tol"].get<double>(), 1e-3);
  EXPECT_EQ(acc["intervals_min"], 16);
  EXPECT_GE(acc["intervals_max"].get<int>(), 16);  // refinement rays re-solve on 2x and 4x meshes
  ASSERT_TRUE(acc["max_error_estimate"].is_number());
  EXPECT_GT(acc["max_error_estimate"].get<double>(), 0.0);
  ASSERT_EQ(j["boundary"]["error_estimate"].size(), j["boundary"]["vertices"].size());
  double worst = 0;
  for (const auto& e : j["boundary"]["error_estimate"]) worst = std::max(worst, e.get<double>());
  EXPECT_EQ(worst, acc["max_vertex_error"].get<double>());
  // The polygon's estimate covers its edges too: the larger of the vertices' and the chord sag's.
  ASSERT_TRUE(acc["max_chord_sag"].is_number());
  EXPECT_EQ(acc["max_error_estimate"].get<double>(), std::max(worst, acc["max_chord_sag"].get<double>()));
}

// --trace both: the sweep runs too, its polygon is written beside the rays' with a cross-check, and the
// two areas agree.
TEST(CliReachOcp, TraceBothWritesTheSweepAndACrossCheck) {
  const std::string dir = out_dir("reach_ocp_both");
  const CliResult r = run_seahop(
      "reach --method ocp --trace both --points 12 --intervals 16 --limits accel --preset initial "
      "--spring-limit off --compare-grid 9x9 --step-length off --probe off --refine off --mesh uniform --out " + dir);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(dir + "/boundary.json"));
  EXPECT_EQ(j["trace"], "rays");
  ASSERT_TRUE(j.contains("sweep"));
  EXPECT_EQ(j["sweep"]["trace"], "sweep");
  EXPECT_EQ(j["sweep"]["status"], "ok");
  EXPECT_EQ(j["sweep"]["sweep_lines"].size(), 6u);  // --points / 2
  for (const char* key : {"area_rays", "area_sweep", "hausdorff", "rays_not_in_sweep_area", "sweep_not_in_rays_area"})
    EXPECT_TRUE(j["cross_check"][key].is_number()) << key;
  const double ar = j["cross_check"]["area_rays"], as = j["cross_check"]["area_sweep"];
  EXPECT_NEAR(ar / as, 1.0, 0.05);
  EXPECT_TRUE(j["sweep_check"]["monotone_in_xdot"].get<bool>());
  // Uncertain arcs are always listed with --trace both, and the status says whether there are any.
  ASSERT_TRUE(j["uncertain_arcs"].is_array());
  EXPECT_EQ(j["status"], j["uncertain_arcs"].empty() ? "ok" : "ok_with_uncertain_arcs");
  EXPECT_EQ(j["cross_check"]["arc_tol"], 1e-3);
  // An arc tolerance far above any disagreement leaves none; --arc-tol without --trace both is an error.
  const CliResult wide = run_seahop(
      "reach --method ocp --trace both --points 12 --intervals 16 --limits accel --preset initial "
      "--spring-limit off --compare-grid 9x9 --step-length off --probe off --refine off --mesh uniform --arc-tol 0.5 --json --out " + dir + "_wide");
  ASSERT_EQ(wide.code, 0) << wide.err;
  const auto w = nlohmann::json::parse(wide.out);
  EXPECT_TRUE(w["uncertain_arcs"].empty());
  EXPECT_EQ(w["status"], "ok");
  EXPECT_EQ(run_seahop("reach --method ocp --trace rays --arc-tol 0.01 --out " + dir + "_bad").code, 2);
}

// The default --trace auto: the rays alone for accelerated (and ramp) limits, both tracers for unit limits,
// whose local optima have several branches; options says what was asked for and what ran.
TEST(CliReachOcp, TraceAutoRunsBothTracersForUnitLimitsOnly) {
  const std::string common = "reach --method ocp --points 6 --intervals 12 --preset initial --spring-limit off "
                             "--compare-grid 5x5 --step-length off --probe off --refine off --mesh uniform --json ";
  const CliResult accel = run_seahop(common + "--limits accel --out " + out_dir("reach_ocp_auto_accel"));
  ASSERT_EQ(accel.code, 0) << accel.err;
  const auto a = nlohmann::json::parse(accel.out);
  EXPECT_EQ(a["options"]["trace"], "auto");
  EXPECT_EQ(a["options"]["trace_used"], "rays");
  EXPECT_FALSE(a.contains("sweep"));
  EXPECT_FALSE(a.contains("cross_check"));
  const CliResult unit = run_seahop(common + "--limits unit --out " + out_dir("reach_ocp_auto_unit"));
  ASSERT_EQ(unit.code, 0) << unit.err;
  const auto u = nlohmann::json::parse(unit.out);
  EXPECT_EQ(u["options"]["trace_used"], "both");
  ASSERT_TRUE(u.contains("sweep"));
  EXPECT_EQ(u["sweep"]["sweep_lines"].size(), 3u);
  EXPECT_TRUE(u["cross_check"]["hausdorff"].is_number());
  EXPECT_TRUE(u["uncertain_arcs"].is_array());
  // --arc-tol is accepted with auto (it applies where auto runs both tracers).
  EXPECT_EQ(run_seahop(common + "--limits accel --arc-tol 0.01 --out " + out_dir("reach_ocp_auto_arc")).code, 0);
}

TEST(CliReachOcp, BadInputExitsWithCode2) {
  const std::string dir = out_dir("reach_ocp_bad");
  const std::pair<std::string, std::string> cases[] = {
      {"reach --method ocp --limits fast --out " + dir, "--limits"},
      {"reach --method ocp --points 2 --out " + dir, "--points"},
      {"reach --method ocp --compare-grid 41 --out " + dir, "--compare-grid"},
      {"reach --method ocp --refine maybe --out " + dir, "--refine"},
      {"reach --method ocp --trace spiral --out " + dir, "--trace"},
      {"reach --method ocp --mesh fine --out " + dir, "--mesh"},
      {"reach --method ocp --tol -1 --out " + dir, "--tol"},
  };
  for (const auto& [args, needle] : cases) {
    const CliResult r = run_seahop(args);
    EXPECT_EQ(r.code, 2) << args;
    EXPECT_NE(r.err.find(needle), std::string::npos) << args << " -> " << r.err;
  }
  EXPECT_FALSE(std::filesystem::exists(dir + "/boundary.json"));
}

// --progress on: one updating line on stderr (stages, done/total, elapsed, ETA); stdout stays clean, and
// with --json it carries exactly the JSON written to boundary.json. --progress off: no progress line.
TEST(CliReachOcp, ProgressGoesToStderrAndStdoutStaysClean) {
  const std::string dir = out_dir("reach_ocp_progress");
  const std::string base =
      "reach --method ocp --trace rays --points 3 --intervals 16 --mesh uniform --probe off --refine off "
      "--step-length off --compare-grid 5x5 --threads 2 --out " + dir;
  const CliResult on = run_seahop(base + " --progress on");
  ASSERT_EQ(on.code, 0) << on.err;
  EXPECT_TRUE(on.out.empty()) << on.out;
  EXPECT_NE(on.err.find("boundary rays 3/3"), std::string::npos) << on.err;
  EXPECT_NE(on.err.find("ETA"), std::string::npos);
  EXPECT_NE(on.err.find('\r'), std::string::npos);  // rewritten in place
  const CliResult off = run_seahop(base + " --progress off --json");
  ASSERT_EQ(off.code, 0) << off.err;
  EXPECT_EQ(off.err.find("ETA"), std::string::npos) << off.err;
  const auto printed = nlohmann::json::parse(off.out);
  EXPECT_EQ(printed, nlohmann::json::parse(slurp(dir + "/boundary.json")));
  EXPECT_EQ(run_seahop(base + " --progress sometimes").code, 2);
}

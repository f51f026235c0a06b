// Results that chain: sysid fit -> fitted.yaml -> --config of the SLIP commands and hopper-b (the values
// arrive unchanged), and the strict options: an option of another method, a hopper-b value in the wrong
// unit, empty regions compared, a fallback, each said out loud.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "cli_run.h"

namespace {
nlohmann::json read_json(const std::string& path) { return nlohmann::json::parse(slurp(path)); }
}  // namespace

TEST(CliChain, FittedYamlFeedsTheSlipCommandsAndHopperB) {
  const std::string d = out_dir("chain");
  ASSERT_EQ(run_seahop("sysid simulate --drops 3 --added-masses 0,1.5 --duration 1.5 --seed 2 --out " + d + "/drops").code, 0);
  const CliResult fit = run_seahop("sysid fit " + d + "/drops/manifest.yaml --out " + d + "/fit");
  ASSERT_EQ(fit.code, 0) << fit.err;
  // 6 logs: the per-log covariance falls back to white, and says so.
  EXPECT_NE(fit.err.find("white"), std::string::npos) << fit.err;
  const auto f = read_json(d + "/fit/fit.json");
  EXPECT_EQ(f["solver"]["covariance_model"], "white");
  const double M = f["M"]["value"], k = f["k"]["value"], p = f["precompression"]["value"], c = f["c_k"]["value"];

  const CliResult reach = run_seahop("reach --config " + d + "/fit/fitted.yaml --apex 1.0,0.6 --grid 7x7 --motion unit --out " + d + "/reach");
  ASSERT_EQ(reach.code, 0) << reach.err;
  EXPECT_NE(reach.err.find("c_k"), std::string::npos) << "the skipped hopper-b keys are named: " << reach.err;
  const auto r = read_json(d + "/reach/region.json");
  EXPECT_NEAR(r["parameters"]["M"].get<double>(), M, 1e-7 * M);
  EXPECT_NEAR(r["parameters"]["k"].get<double>(), k, 1e-7 * k);
  EXPECT_NEAR(r["parameters"]["precompression"].get<double>(), p, 1e-9);
  EXPECT_GT(r["families"]["unit"]["no_limit"]["concave_hull"]["area"].get<double>(), 0);

  ASSERT_EQ(run_seahop("hopper-b step --config " + d + "/fit/fitted.yaml --out " + d + "/step").code, 0);
  const auto hb = read_json(d + "/step/step.json")["parameters"];
  const double sprung = hb["M_m"].get<double>() + hb["M_c"].get<double>() + hb["M_Fr"].get<double>() +
                        hb["M_bs"].get<double>() + hb["M_n"].get<double>();
  EXPECT_NEAR(sprung, M, 1e-7 * M);
  EXPECT_NEAR(hb["k"].get<double>(), k, 1e-7 * k);
  EXPECT_NEAR(hb["c_k"].get<double>(), c, 1e-7 * c);

  const CliResult json = run_seahop("reach --config " + d + "/fit/fit.json --out " + d + "/bad");
  EXPECT_EQ(json.code, 2);
  EXPECT_NE(json.err.find("fitted.yaml"), std::string::npos) << json.err;
}

TEST(CliChain, OptionsOfAnotherMethodAreErrors) {
  const std::string d = out_dir("strict");
  for (const char* opt : {"--motion unit", "--grid 5x5", "--amp-range -0.1,0.1"}) {
    const CliResult r = run_seahop(std::string("reach --method ocp ") + opt + " --out " + d);
    EXPECT_EQ(r.code, 2) << opt;
    EXPECT_NE(r.err.find("--method sample"), std::string::npos) << r.err;
  }
  const CliResult s = run_seahop("reach --method sample --limits unit --out " + d);
  EXPECT_EQ(s.code, 2);
  EXPECT_NE(s.err.find("--method ocp"), std::string::npos) << s.err;
  const CliResult db = run_seahop("deadbeat --motion accel --intervals 20");
  EXPECT_EQ(db.code, 2);
  EXPECT_NE(db.err.find("--motion ocp"), std::string::npos) << db.err;
}

TEST(CliChain, HopperBValuesInTheWrongUnitAreRejectedWithTheirRange) {
  const CliResult r = run_seahop("hopper-b limits --set pitch=5");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("pitch"), std::string::npos);
  EXPECT_NE(r.err.find("[0.0001, 0.1] m/rev"), std::string::npos) << r.err;  // the validated range
  EXPECT_EQ(run_seahop("hopper-b limits --set pitch=0.005").code, 0);
  EXPECT_EQ(run_seahop("hopper-b limits --set L0=460").code, 2);
}

TEST(CliChain, ComparingEmptyRegionsReportsAStatus) {
  const std::string d = out_dir("empty_cmp");
  // The initial set without precompression: every step bottoms out, the limited regions are empty.
  ASSERT_EQ(run_seahop("reach --preset initial --grid 5x5 --motion unit --out " + d).code, 0);
  const CliResult r = run_seahop("region compare " + d + "/region.json " + d + "/region.json --family unit --limit limit");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "both_empty");
  EXPECT_EQ(j["region_a_status"], "empty_spring_travel_exceeded");  // why: every completed step bottomed out
  EXPECT_NE(r.err.find("empty"), std::string::npos);
  const auto ok = nlohmann::json::parse(
      run_seahop("region compare " + d + "/region.json " + d + "/region.json --family unit").out);
  EXPECT_EQ(ok["status"], "ok");
}

TEST(CliChain, RegionCompareSaysWhichFamilyLimitAndHullItCompared) {
  const std::string d = out_dir("cmp_source");
  ASSERT_EQ(run_seahop("reach --preset new --grid 5x5 --motion all --out " + d).code, 0);
  const CliResult r = run_seahop("region compare " + d + "/region.json " + d +
                                 "/region.json --family ramp --family-b accel --limit-b limit");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  const auto file = nlohmann::json::parse(slurp(d + "/region.json"));
  const auto& a = j["region_a"];
  EXPECT_EQ(a["layout"], "families");
  EXPECT_EQ(a["family"], "ramp");
  EXPECT_EQ(a["limit"], "no_limit");
  EXPECT_EQ(a["hull"], "concave");
  EXPECT_EQ(a["key"], "families.ramp.no_limit.concave_hull");
  EXPECT_EQ(a["file"], d + "/region.json");
  const auto& hull_a = file["families"]["ramp"]["no_limit"]["concave_hull"];
  EXPECT_EQ(a["alpha"], hull_a["alpha"]);
  EXPECT_NEAR(j["area_a"].get<double>(), hull_a["area"].get<double>(), 1e-12);  // the region it names
  EXPECT_EQ(j["region_b"]["family"], "accel");
  EXPECT_EQ(j["region_b"]["limit"], "limit");
  EXPECT_EQ(j["region_b"]["key"], "families.accel.limit.concave_hull");
  EXPECT_NEAR(j["area_b"].get<double>(), file["families"]["accel"]["limit"]["concave_hull"]["area"].get<double>(), 1e-12);
  // An OCP boundary: its limit set and spring limit; a plain region: nothing of either.
  write_file(d + "/boundary.json",
             R"({"boundary": {"vertices": [[0,0],[1,0],[1,1],[0,1]]}, "limits": "ramp", "spring_limit": "on"})");
  write_file(d + "/plain.json", R"({"vertices": [[0,0],[1,0],[1,1],[0,1]]})");
  const auto k = nlohmann::json::parse(run_seahop("region compare " + d + "/boundary.json " + d + "/plain.json").out);
  EXPECT_EQ(k["region_a"]["layout"], "boundary");
  EXPECT_EQ(k["region_a"]["limits"], "ramp");
  EXPECT_EQ(k["region_a"]["limit"], "limit");
  EXPECT_FALSE(k["region_a"].contains("family") || k["region_a"].contains("hull"));  // what does not apply
  EXPECT_EQ(k["region_b"]["layout"], "vertices");
  EXPECT_EQ(k["region_b"].size(), 3u) << k["region_b"];  // file, layout, key
}

TEST(CliChain, RegionCsvAndSummary) {
  const std::string d = out_dir("export");
  ASSERT_EQ(run_seahop("reach --preset new --grid 6x5 --motion accel --format csv --out " + d).code, 0);
  const std::string csv = slurp(d + "/region.csv");
  ASSERT_EQ(csv.rfind("family,limit,kind,piece,ring,index,t0_s,A_m,xdot_mps,y_m,status\n", 0), 0u);
  size_t points = 0, pos = 0;
  while ((pos = csv.find(",point,", pos)) != std::string::npos) ++points, ++pos;
  EXPECT_EQ(points, 2u * 30u);  // every node, for both limit settings
  ASSERT_EQ(run_seahop("reach --preset new --grid 6x5 --motion accel --out " + d + "/full").code, 0);
  ASSERT_EQ(run_seahop("reach --preset new --grid 6x5 --motion accel --summary --out " + d + "/sum").code, 0);
  const auto full = read_json(d + "/full/region.json"), sum = read_json(d + "/sum/region.json");
  for (const char* lim : {"no_limit", "limit"}) {
    const auto& fs = full["families"]["accel"][lim];
    const auto& ss = sum["families"]["accel"][lim];
    EXPECT_FALSE(ss.contains("points"));
    EXPECT_EQ(ss["point_count"], fs["points"].size());
    EXPECT_EQ(ss["concave_hull"]["area"], fs["concave_hull"]["area"]);
    EXPECT_EQ(ss["concave_hull"]["vertex_count"], fs["concave_hull"]["vertices"].size());
  }
}

TEST(CliChain, BoundaryCarriesEachVertexMotion) {
  const std::string d = out_dir("boundary_export");
  const CliResult r = run_seahop("reach --method ocp --preset new --limits accel --points 6 --intervals 12 --trace rays "
                                 "--compare-grid 5x5 --step-length off --refine off --mesh uniform --trajectory " + d + "/traj --out " + d);
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = read_json(d + "/boundary.json");
  const auto& v = j["boundary"]["vertices"];
  const auto& m = j["boundary"]["vertex_motions"];
  ASSERT_EQ(m.size(), v.size());
  for (size_t i = 0; i < m.size(); ++i) {
    if (m[i]["t_s"].empty()) continue;
    // The true sets start at rest (docs/model.md §2): L_a(0) = L_a'(0) = 0, and the knots span the stance.
    EXPECT_NEAR(m[i]["La_m"][0].get<double>(), 0.0, 1e-9);
    EXPECT_NEAR(m[i]["dLa_mps"][0].get<double>(), 0.0, 1e-9);
    EXPECT_NEAR(m[i]["t_s"].back().get<double>(), m[i]["duration_s"].get<double>(), 1e-12);
    const std::string csv = slurp(d + "/traj/vertex_" + std::string(i < 10 ? "00" : "0") + std::to_string(i) + ".csv");
    EXPECT_EQ(csv.rfind("t_s,L_m,Ldot_mps,alpha_deg,alphadot_degps,La_m,dLa_mps\n", 0), 0u);
  }
  ASSERT_EQ(run_seahop("reach --method ocp --preset new --limits accel --points 6 --intervals 12 --trace rays "
                       "--compare-grid 5x5 --step-length off --refine off --mesh uniform --format csv --out " + d + "/csv").code, 0);
  const std::string csv = slurp(d + "/csv/boundary.csv");
  EXPECT_EQ(csv.rfind("index,xdot_mps,y_m,x_m,stance_duration_s\n", 0), 0u);
  EXPECT_FALSE(read_json(d + "/csv/boundary.json").contains("solves"));
}

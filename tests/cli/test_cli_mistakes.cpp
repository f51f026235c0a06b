// The mistakes a new user makes do not pass silently: an option without effect, a unit slip, a typo. Each
// is exit 2 with one line naming the option and what was expected, and nothing is written.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "cli_run.h"
#include "cli_checks.h"
#include "option_effects.h"
#include "typos.h"

namespace {

// Exit 2, one line holding every one of `names`, and the folder `out` (the command's --out) not created.
void expect_refused(const std::string& args, std::initializer_list<std::string> names, const std::string& out = "") {
  expect_rejected(args, names);
  if (!out.empty()) EXPECT_FALSE(std::filesystem::exists(out)) << args << ": wrote " << out;
}

TEST(CliMistakes, OptionWithoutEffectIsAnErrorNamingWhatGivesItEffect) {
  // The passive step ignores the motion's start and amplitude.
  expect_refused("apex --t0 0.05 --amp 0.08", {"--t0: has no effect with --motion none", "--motion unit|ramp|accel"});
  expect_refused("apex --amp 0.08 --motion none --json", {"--amp: has no effect with --motion none"});
  // With a motion both take effect: the same step as the documented accel example.
  const CliResult ok = run_seahop("apex --motion accel --t0 0.05 --amp 0.08 --json");
  EXPECT_EQ(ok.code, 0) << ok.err;

  const std::string d = fresh_dir("mistakes_effect");
  // A terrain file fixes the footholds: no random draws for the seed to seed.
  expect_refused("run --terrain " + kData + "/terrain/steps.csv --seed 3 --steps 2 --out " + d + "/run",
                 {"--seed: has no effect with --terrain", "it takes effect with --random-terrain or --policy"}, d + "/run");
  // --format csv writes the summary JSON already.
  expect_refused("reach --grid 5x5 --format csv --summary --out " + d + "/reach",
                 {"--summary: has no effect with --format csv", "--format json"}, d + "/reach");
  expect_refused("reach --method ocp --refine off --refine-budget 3 --out " + d + "/ocp",
                 {"--refine-budget: has no effect with --refine off", "--refine on"}, d + "/ocp");
  // The heartbeat timeout belongs to the MPI engine.
  expect_refused("sweep spec.yaml --engine threads --worker-timeout 3 --out " + d + "/sweep",
                 {"--worker-timeout: has no effect with --engine threads", "--engine auto|mpi"}, d + "/sweep");
  expect_refused("viability --engine threads --worker-timeout 3 --out " + d + "/via",
                 {"--worker-timeout: has no effect with --engine threads"}, d + "/via");
}

TEST(CliMistakes, MisspeltOptionOrCommandNamesTheNearestOne) {
  const std::string d = fresh_dir("mistakes_typos");
  expect_refused("apex --motoin accel", {"unknown option --motoin for seahop apex; did you mean --motion?"});
  // Before the error the misspelling causes: --t0 has no effect without the --motion meant.
  expect_refused("apex --t0 0.05 --amp 0.08 --motoin accel", {"unknown option --motoin", "did you mean --motion?"});
  expect_refused("apex --apx=1,0.7", {"unknown option --apx", "did you mean --apex?"});
  expect_refused("hopper-b step --pich 5 --out " + d + "/hb", {"unknown option --pich for seahop hopper-b step",
                                                               "did you mean --pitch?"}, d + "/hb");
  expect_refused("apex --zzzzzz", {"unknown option --zzzzzz for seahop apex (see seahop apex --help)"});
  expect_refused("aepx", {"unknown command 'aepx'; did you mean 'apex'?", "expected one of: apex, neutral"});
  expect_refused("hopper-b stpe", {"unknown command 'stpe'; did you mean 'step'?", "step, bode, limits"});
  expect_refused("sysid", {"seahop: sysid: expected a subcommand: one of simulate, fit (see seahop sysid --help)"});
}

TEST(CliMistakes, PairGivenWithASpaceIsToldToUseAComma) {
  const std::string d = fresh_dir("mistakes_pairs");
  expect_refused("apex --apex 1.0 0.7", {"--apex takes its values as one word, joined by commas without spaces: --apex 1.0,0.7"});
  expect_refused("reach --t0-range 0 0.1 --out " + d + "/r", {"--t0-range 0,0.1"}, d + "/r");
  expect_refused("deadbeat --dh-range -0.1 0.1", {"--dh-range -0.1,0.1"});
  expect_refused("precompression --values 0 0.02 0.04 --out " + d + "/p", {"--values 0,0.02,0.04"}, d + "/p");
  expect_refused("run --target=1.0 0.7 --random-terrain 0.01 --out " + d + "/run", {"--target 1.0,0.7"}, d + "/run");
  // An option of one number is not told about commas.
  expect_refused("apex --motion accel --t0 0.05 0.06", {"--t0 takes one value; '0.06' was not expected"});
}

TEST(CliMistakes, UnitSlipsNameTheUnitAndTheConversion) {
  const std::string d = fresh_dir("mistakes_units");
  // Radians for degrees: 1.75 rad is 100.3 deg.
  expect_refused("apex --alpha-td 1.75", {"--alpha-td = 1.75: expected degrees in [45, 135]", "looks like radians: 100.3 deg"});
  expect_refused("reach --alpha-td 1.75 --grid 5x5 --out " + d + "/r", {"--alpha-td = 1.75", "radians"}, d + "/r");
  expect_refused("symmetry --alpha-td 1.6 --out " + d + "/s", {"--alpha-td", "degrees in [45, 135]", "91.7 deg"}, d + "/s");
  expect_refused("viability --alpha 1.5:2:3 --out " + d + "/v", {"--alpha LO = 1.5", "looks like radians"}, d + "/v");
  expect_refused("apex --alpha-td 30", {"--alpha-td = 30: expected degrees in [45, 135]"});
  // Milliseconds for seconds: past the longest stance t_max = 2 s of the initial set.
  expect_refused("apex --motion accel --t0 50 --amp 0.05",
                 {"--t0 = 50: after the longest stance t_max = 2 s", "seconds", "looks like milliseconds: 0.05 s"});
  // In seconds, but after the passive stance (0.217 s at the default apex) has ended: the motion never starts.
  expect_refused("apex --motion accel --t0 0.3 --amp 0.05", {"--t0 = 0.3: the stance ends first", "0.217 s",
                                                              "expected seconds in [0, 0.217)"});
  expect_refused("reach --t0-range 0,50 --grid 5x5 --out " + d + "/r", {"--t0-range B = 50", "milliseconds"}, d + "/r");
  expect_refused("reach --t0-range 0.25,0.3 --grid 5x5 --out " + d + "/r", {"--t0-range A = 0.25", "the stance ends first"},
                 d + "/r");
  // Centimetres for metres: the initial set's spring travels 0.13 m from its stop.
  expect_refused("precompression --values 0,2,4,6,8 --grid 5x5 --out " + d + "/p",
                 {"--values 2", "'precompression' = 2", "metres", "0.13 m", "looks like centimetres: 0.02 m"}, d + "/p");
  expect_refused("apex --set precompression=6", {"'precompression' = 6", "0.13 m", "0.06 m"});
  // The same ranges hold in a sweep spec.
  const std::string spec = write_file(d + "/spec.yaml", "alpha_td: 1.75\nvary:\n  k: [2000]\nmetrics: [neutral_alpha_td]\n");
  expect_refused("sweep " + spec + " --out " + d + "/sw", {"alpha_td", "1.75", "radians"}, d + "/sw");
  // Centimetres for metres in a height change: the new ground above the apex, a terrain step the leg cannot span.
  expect_refused("apex --dh 5 --json", {"--dh = 5: the new ground would be at or above the apex (height 0.7 m)",
                                        "looks like centimetres: 0.05 m"});
  EXPECT_EQ(run_seahop("apex --dh 0.05 --json").code, 0);
  expect_refused("viability --terrain 5 --out " + d + "/v", {"--terrain = 5: beyond the leg length L0 = 0.5 m",
                                                              "0.05 m"}, d + "/v");
  // Milliseconds for seconds in how long the current is applied: beyond the simulated time.
  expect_refused("hopper-b step --duration 20 --out " + d + "/hb", {"--duration = 20: beyond --total-time 0.5 s",
                                                                    "looks like milliseconds: 0.02 s"}, d + "/hb");
  // Within the ranges the same commands run.
  EXPECT_EQ(run_seahop("apex --alpha-td 100 --motion accel --t0 0.05 --amp 0.05").code, 0);
}

// Every step of the initial set without precompression bottoms out the spring (paper Fig. 5): the regions
// under the spring limit are empty for that reason, which region.json names and stderr says.
TEST(CliMistakes, RegionEmptiedByTheSpringLimitSaysWhy) {
  const std::string d = fresh_dir("mistakes_empty");
  const CliResult r = run_seahop("reach --preset initial --grid 5x5 --motion accel --out " + d + "/r");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("note: accel family, spring limit on: empty: all points exceed the spring travel"), std::string::npos)
      << r.err;
  EXPECT_EQ(r.err.find("spring limit off: empty"), std::string::npos) << r.err;  // that region is not empty
  const auto j = nlohmann::json::parse(slurp(d + "/r/region.json"));
  const auto& lim = j["families"]["accel"]["limit"];
  EXPECT_EQ(lim["concave_hull"]["status"], "empty_spring_travel_exceeded");
  EXPECT_EQ(lim["convex_hull"]["status"], "empty_spring_travel_exceeded");
  EXPECT_FALSE(j["families"]["accel"]["no_limit"]["concave_hull"].contains("status"));  // ok: no status written
  EXPECT_GT(j["families"]["accel"]["no_limit"]["concave_hull"]["area"].get<double>(), 0);
  for (const auto& q : lim["points"]) EXPECT_NE(q["status"], "ok");  // each point says bottomed_out or its failure

  // precompression: without it every jump bottoms out; 6 cm of it leave room (paper Fig. 5).
  const CliResult pc = run_seahop("precompression --preset initial --values 0,0.06 --grid 5x5 --out " + d + "/p");
  ASSERT_EQ(pc.code, 0) << pc.err;
  EXPECT_NE(pc.err.find("note: precompression 0 m, spring limit on: empty for unit, ramp, accel: all points exceed the "
                        "spring travel"), std::string::npos) << pc.err;
  EXPECT_EQ(pc.err.find("precompression 0.06 m"), std::string::npos) << pc.err;
}

// apex applies no spring-travel limit: a step that compresses the spring past zero length (the README's first
// example) is "ok" by the model, and says on stderr and in `warnings` that the leg collapses.
TEST(CliMistakes, SpringPastZeroLengthIsAWarning) {
  const CliResult r = run_seahop("apex --preset initial --apex 1.0,0.7 --alpha-td neutral --motion accel --t0 0.05 "
                                 "--amp 0.08 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "ok");
  ASSERT_LT(j["min_spring_length"].get<double>(), 0);  // the simulated spring itself
  ASSERT_EQ(j["warnings"].size(), 1u);
  EXPECT_NE(j["warnings"][0].get<std::string>().find("< 0: the spring is compressed past zero length (the leg collapses)"),
            std::string::npos);
  EXPECT_NE(r.err.find("warning: min_spring_length -0.0719 m < 0"), std::string::npos) << r.err;
  // The text form warns the same.
  EXPECT_NE(run_seahop("apex --preset initial --motion accel --t0 0.05 --amp 0.08").err.find("the leg collapses"),
            std::string::npos);
  // Below a spring-travel limit Lk_min but above zero: bottomed out, said so.
  const CliResult lim = run_seahop("apex --preset new --apex 1.2,0.65 --alpha-td 100 --set Lk_min=0.08 --json");
  const auto jl = nlohmann::json::parse(lim.out);
  ASSERT_GT(jl["min_spring_length"].get<double>(), 0);
  ASSERT_LT(jl["min_spring_length"].get<double>(), 0.08);
  EXPECT_TRUE(jl["bottomed_out"].get<bool>());
  EXPECT_NE(lim.err.find("below Lk_min = 0.08 m: the spring bottoms out"), std::string::npos) << lim.err;
  // A step that keeps its spring in travel has no warning.
  const CliResult ok = run_seahop("apex --preset new --apex 1.2,0.65 --alpha-td 100 --json");
  const auto jo = nlohmann::json::parse(ok.out);
  EXPECT_FALSE(jo["bottomed_out"].get<bool>());
  EXPECT_TRUE(jo["warnings"].empty());
  EXPECT_EQ(ok.err, "");
}

// A config that names its preset (as sysid fit's fitted.yaml names hopper-b) is the parameter set used: the
// result names that preset and the figure the set and the file, and a --preset given beside it is an error.
TEST(CliMistakes, ResultsNameTheParameterSetOfTheConfig) {
  const std::string d = fresh_dir("mistakes_config");
  const std::string cfg = write_file(d + "/fitted.yaml", "preset: hopper-b\nk: 3000\n");
  ASSERT_EQ(run_seahop("reach --config " + cfg + " --grid 5x5 --motion accel --out " + d + "/c").code, 0);
  ASSERT_EQ(run_seahop("reach --preset hopper-b --set k=3000 --grid 5x5 --motion accel --out " + d + "/p").code, 0);
  const auto c = nlohmann::json::parse(slurp(d + "/c/region.json"));
  const auto p = nlohmann::json::parse(slurp(d + "/p/region.json"));
  EXPECT_EQ(c["preset"], "hopper-b");
  EXPECT_EQ(c["parameters"], p["parameters"]);  // the same set reached by the other route
  EXPECT_NE(slurp(d + "/c/region.svg").find("(hopper-b set, config fitted.yaml, apex 1.0,0.7)"), std::string::npos);
  EXPECT_NE(slurp(d + "/p/region.svg").find("(hopper-b set, apex 1.0,0.7)"), std::string::npos);
  // A config without a preset line goes over --preset, which the result names.
  const std::string plain = write_file(d + "/plain.yaml", "k: 2500\n");
  ASSERT_EQ(run_seahop("reach --preset new --config " + plain + " --grid 5x5 --motion accel --out " + d + "/n").code, 0);
  EXPECT_EQ(nlohmann::json::parse(slurp(d + "/n/region.json"))["preset"], "new");
  EXPECT_NE(slurp(d + "/n/region.svg").find("(new set, config plain.yaml"), std::string::npos);
  // --preset beside a config that names another preset would change nothing.
  expect_refused("reach --preset new --config " + cfg + " --grid 5x5 --out " + d + "/x",
                 {"--preset new: has no effect with --config", "which names preset hopper-b"}, d + "/x");
  EXPECT_EQ(run_seahop("neutral --preset hopper-b --config " + cfg).code, 0);  // the same preset: no conflict
}

// One status everywhere: the "wrote ..." line of the true boundary names the status boundary.json has (with
// both tracers of unit limits: ok_with_uncertain_arcs where they disagree), as the status line before it.
TEST(CliMistakes, OcpSummaryLineHasTheResultStatus) {
  const std::string d = fresh_dir("mistakes_ocp");
  const CliResult r = run_seahop("reach --preset new --method ocp --limits unit --points 6 --compare-grid 5x5 --mesh uniform "
                                 "--intervals 16 --refine off --step-length off --threads 2 --out " + d + "/o");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(d + "/o/boundary.json"));
  const std::string status = j["status"];
  EXPECT_EQ(status, j["uncertain_arcs"].empty() ? "ok" : "ok_with_uncertain_arcs");
  EXPECT_NE(r.err.find("(status " + status + ", area"), std::string::npos) << r.err;
  if (status != "ok") EXPECT_NE(r.err.find("status: " + status + "\n"), std::string::npos) << r.err;
  // --help says that unit limits take minutes.
  EXPECT_NE(run_seahop("reach --help").out.find("unit takes minutes"), std::string::npos);
}

// hopper-b --pitch is the ball-screw lead in m/rev, the unit of the pitch key: the same number selects the
// same screw both ways, and a value in mm/rev is an error naming the unit.
TEST(CliMistakes, HopperBPitchIsInMetresPerRevLikeItsKey) {
  const std::string d = fresh_dir("mistakes_pitch");
  const CliResult opt = run_seahop("hopper-b limits --pitch 0.005");
  const CliResult key = run_seahop("hopper-b limits --set pitch=0.005");
  ASSERT_EQ(opt.code, 0) << opt.err;
  ASSERT_EQ(key.code, 0) << key.err;
  const auto a = nlohmann::json::parse(opt.out), b = nlohmann::json::parse(key.out);
  EXPECT_EQ(a["parameters"]["pitch"], 0.005);
  EXPECT_EQ(a["parameters"], b["parameters"]);
  EXPECT_EQ(a["v_max"], b["v_max"]);
  // The 2 mm screw is the default of limits: --pitch 0.002 changes nothing.
  EXPECT_EQ(nlohmann::json::parse(run_seahop("hopper-b limits --pitch 0.002").out)["v_max"],
            nlohmann::json::parse(run_seahop("hopper-b limits").out)["v_max"]);
  expect_refused("hopper-b step --pitch 5 --out " + d + "/s",
                 {"--pitch 5: expected the ball-screw lead in m/rev, 0.002 or 0.005", "5 looks like mm/rev: 0.005"}, d + "/s");
  expect_refused("hopper-b limits --set pitch=5", {"pitch", "m/rev"});
  // --set pitch= replaces the screw --pitch selects.
  expect_refused("hopper-b limits --pitch 0.002 --set pitch=0.003",
                 {"--pitch: has no effect with --set pitch= (it takes effect without --set pitch=)"});
}

// The rule itself, on an app of its own: wherever the options stand on the line, an option is refused only
// where the other option's value (given, or its default) leaves it without effect.
TEST(CliMistakes, OnlyWithReadsTheOtherOptionWhereverItStands) {
  auto parse = [](std::vector<std::string> args) -> std::string {
    CLI::App app("test");
    std::string motion = "none";
    double t0 = 0;
    bool max = false;
    double hi = 0;
    app.add_option("--motion", motion)->capture_default_str();
    app.add_option("--t0", t0);
    app.add_flag("--max", max);
    app.add_option("--hi", hi);
    seahop::cli::only_with(&app, "--t0", "--motion", {"unit", "accel"});
    seahop::cli::only_with(&app, "--hi", "--max");
    std::reverse(args.begin(), args.end());
    try {
      app.parse(args);
    } catch (const CLI::ParseError& e) {
      return e.what();
    }
    return "";
  };
  EXPECT_EQ(parse({"--t0", "0.1", "--motion", "accel"}), "");  // the other option after it
  EXPECT_EQ(parse({"--motion", "unit", "--t0", "0.1"}), "");
  EXPECT_EQ(parse({"--t0", "0.1"}), "--t0: has no effect with --motion none (it takes effect with --motion unit|accel)");
  EXPECT_EQ(parse({"--t0", "0.1", "--motion", "ramp"}),
            "--t0: has no effect with --motion ramp (it takes effect with --motion unit|accel)");
  EXPECT_EQ(parse({"--motion", "ramp"}), "");  // not given: nothing to refuse
  EXPECT_EQ(parse({"--hi", "2"}), "--hi: has no effect without --max (it takes effect with --max)");
  EXPECT_EQ(parse({"--hi", "2", "--max"}), "");
}

TEST(CliMistakes, EditDistanceCountsTranspositionsAsOneEdit) {
  using seahop::cli::edit_distance;
  using seahop::cli::nearest_name;
  EXPECT_EQ(edit_distance("motoin", "motion"), 1u);  // adjacent letters swapped
  EXPECT_EQ(edit_distance("", "abc"), 3u);
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);  // the textbook Levenshtein pair
  EXPECT_EQ(edit_distance("abc", "abc"), 0u);
  EXPECT_EQ(nearest_name("--motoin", {"--motion", "--amp", "--t0"}), "--motion");
  EXPECT_EQ(nearest_name("--xyz", {"--motion", "--amp"}), "");  // nothing near: no suggestion
}

}  // namespace

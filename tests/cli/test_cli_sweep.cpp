// `seahop sweep`: the same CSV from every engine (threads, mpirun -n 2 and -n 3), a killed run resumed, a
// worker that dies, each metric against its own command, every class of bad spec, and the pictures.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "cli_run.h"

namespace {

const AllowMpiAsRoot g_env;


const std::string kBin = SEAHOP_BIN;

// Bounded: a hung MPI job fails the test instead of stalling CI.
std::string mpirun(int n) { return "timeout -k 5 240 mpirun -n " + std::to_string(n) + " --oversubscribe "; }

std::vector<std::vector<std::string>> parse_csv(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::stringstream ss(text);
  std::string line;
  while (std::getline(ss, line)) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    std::string c;
    while (std::getline(ls, c, ',')) cells.push_back(c);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    rows.push_back(cells);
  }
  return rows;
}

// The value of `column` in the row whose `key` column reads `key_value`.
double csv_value(const std::string& csv, const std::string& key, const std::string& key_value, const std::string& column) {
  const auto rows = parse_csv(csv);
  size_t kc = 0, vc = 0;
  for (size_t i = 0; i < rows[0].size(); ++i) {
    if (rows[0][i] == key) kc = i;
    if (rows[0][i] == column) vc = i;
  }
  EXPECT_EQ(rows[0][vc], column) << "no column " << column;
  for (size_t r = 1; r < rows.size(); ++r)
    if (rows[r][kc] == key_value) return std::strtod(rows[r][vc].c_str(), nullptr);
  ADD_FAILURE() << "no row " << key << " = " << key_value;
  return NAN;
}

// A sampled-metric sweep: 3 x 3 designs, all five cheap metrics.
const char* const kSampledSpec = R"(preset: initial
apex: [1.0, 0.7]
alpha_td: neutral
vary:
  k: [1600, 2000, 2400]
  precompression: {from: 0.0, to: 0.06, steps: 3}
combine: product
metrics: [neutral_alpha_td, min_precompression_passive, family_area, passive_bottoms_out, symmetry_feasible_fraction]
options:
  family_area: {grid: 7x7, motion: accel}
  symmetry_feasible_fraction: {grid: 4x3}
)";

// An OCP-metric sweep kept small for CI: two designs, a coarse boundary.
const char* const kOcpSpec = R"(preset: initial
vary:
  v_max: [0.4, 0.6]
metrics: [ocp_area]
options:
  ocp_area: {points: 6, intervals: 12, trace: rays, refine: off, probe: off, mesh: uniform}
)";

std::string run_sweep(const std::string& spec, const std::string& out, const std::string& prefix = "",
                      const std::string& extra = "--no-time", std::string* log = nullptr) {
  const int rc = sh(prefix + kBin + " sweep " + spec + " --out " + out + " " + extra, log);
  EXPECT_EQ(rc, 0) << prefix << " " << extra << (log ? "\n" + *log : "");
  return slurp(out + "/sweep.csv");
}

std::string strip_last_column(const std::string& csv) {
  std::stringstream ss(csv), out;
  std::string line;
  while (std::getline(ss, line)) out << line.substr(0, line.rfind(',')) << "\n";
  return out.str();
}

TEST(CliSweep, SampledCsvIsByteIdenticalOnThreadsAndMpi) {
  const std::string d = fresh_dir("sweep_engines");
  const std::string spec = write_file(d + "/spec.yaml", kSampledSpec);
  const std::string t1 = run_sweep(spec, d + "/t1", "", "--no-time --threads 1");
  const auto rows = parse_csv(t1);
  ASSERT_EQ(rows.size(), 10u);
  EXPECT_EQ(rows[0].front(), "k");
  EXPECT_EQ(rows[0].back(), "status");
  EXPECT_EQ(rows[1][0], "1600");  // product: the first key slowest
  EXPECT_EQ(rows[2][1], "0.03");
  EXPECT_EQ(rows[4][0], "2000");
  for (size_t r = 1; r < rows.size(); ++r) EXPECT_EQ(rows[r].back(), "ok") << r;
  EXPECT_EQ(t1.find("nan"), std::string::npos);
  EXPECT_EQ(run_sweep(spec, d + "/t2", "", "--no-time --threads 2"), t1);
  // With the time column (the default) everything but time_s is the same.
  const std::string timed = run_sweep(spec, d + "/timed", "", "--threads 2");
  EXPECT_EQ(parse_csv(timed)[0].back(), "time_s");
  EXPECT_EQ(strip_last_column(timed), t1);
  if (!have_mpirun()) GTEST_SKIP() << "mpirun not installed";
  EXPECT_EQ(run_sweep(spec, d + "/m2", mpirun(2), "--no-time --threads 1"), t1);
  EXPECT_EQ(run_sweep(spec, d + "/m3", mpirun(3), "--no-time --threads 1"), t1);
}

// scripts/sweep.slurm under a stand-in `srun` (Slurm itself is not here): the srun branch hands the job to
// mpirun with the job's task count, the CSV is the threads engine's, and a resubmission finds the journal and
// resumes (computing nothing: the designs are all done).
TEST(CliSweep, SlurmScriptRunsTheSweepAndResumesOnResubmission) {
  if (!have_mpirun()) GTEST_SKIP() << "mpirun not installed";
  const std::string d = fresh_dir("sweep_slurm");
  const std::string spec = write_file(d + "/spec.yaml", kSampledSpec);
  sh("mkdir -p " + d + "/bin");
  write_file(d + "/bin/srun", "#!/bin/bash\n"
                         "if [ \"$1\" = --mpi=list ]; then echo 'MPI plugin types are...'; echo pmix; exit 0; fi\n"
                         "[ \"$1\" = --mpi=pmix ] || exit 9\n"
                         "shift\n"
                         "exec timeout -k 5 240 mpirun -n \"$SLURM_NTASKS\" --oversubscribe \"$@\"\n");
  sh("chmod +x " + d + "/bin/srun");
  const std::string job = "PATH=" + d + "/bin:$PATH SLURM_NTASKS=2 SLURM_CPUS_PER_TASK=1 SEAHOP=" + kBin +
                          " bash " SEAHOP_TEST_DATA "/../../scripts/sweep.slurm " + spec + " " + d + "/out";
  std::string log;
  ASSERT_EQ(sh(job, &log), 0) << log;
  const std::string first = slurp(d + "/out/sweep.csv");
  EXPECT_EQ(strip_last_column(first), run_sweep(spec, d + "/t1", "", "--no-time --threads 1"));
  ASSERT_EQ(sh(job, &log), 0) << log;
  EXPECT_NE(log.find("resuming: 9 of 9 designs"), std::string::npos) << log;
  EXPECT_EQ(slurp(d + "/out/sweep.csv"), first);  // nothing recomputed: even the times are the journal's
}

TEST(CliSweep, OcpCsvIsByteIdenticalOnThreadsAndMpiAndSurvivesADyingWorkerProcess) {
  const std::string d = fresh_dir("sweep_ocp");
  const std::string spec = write_file(d + "/spec.yaml", kOcpSpec);
  const std::string t1 = run_sweep(spec, d + "/t1", "", "--no-time --threads 1");
  const auto rows = parse_csv(t1);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"v_max", "ocp_area.area", "ocp_area.max_error_estimate", "status"}));
  for (size_t r = 1; r < rows.size(); ++r) {
    EXPECT_EQ(rows[r][3], "ok");
    EXPECT_GT(std::strtod(rows[r][2].c_str(), nullptr), 0.0);  // the uniform 12-interval mesh is far from exact
    EXPECT_GT(std::strtod(rows[r][1].c_str(), nullptr), 0.01);
  }
  // A faster actuator reaches more next apexes.
  EXPECT_GT(std::strtod(rows[2][1].c_str(), nullptr), std::strtod(rows[1][1].c_str(), nullptr));
  EXPECT_EQ(run_sweep(spec, d + "/t2", "", "--no-time --threads 2"), t1);
  // The OCP runs in worker processes (MUMPS is not thread-safe); one that dies mid-design is replaced.
  std::string log;
  EXPECT_EQ(run_sweep(spec, d + "/die", "SEAHOP_SWEEP_TEST_WORKER_EXIT=0:1 ", "--no-time --threads 2", &log), t1);
  EXPECT_NE(log.find("died during design 1"), std::string::npos) << log;
  if (!have_mpirun()) GTEST_SKIP() << "mpirun not installed";
  EXPECT_EQ(run_sweep(spec, d + "/m2", mpirun(2), "--no-time --threads 1"), t1);
}

TEST(CliSweep, MpiWorkerRankThatDiesMidDesignIsSurvived) {
  if (!have_mpirun()) GTEST_SKIP() << "mpirun not installed";
  const std::string d = fresh_dir("sweep_rankdies");
  const std::string spec = write_file(d + "/spec.yaml", kSampledSpec);
  const std::string ref = run_sweep(spec, d + "/ref", "", "--no-time --threads 1");
  // Open MPI keeps the job alive after a rank dies only with --enable-recovery; rank 0 notices the missing
  // heartbeats and hands the design to another worker.
  std::string log;
  const std::string got = run_sweep(spec, d + "/m3", "SEAHOP_SWEEP_TEST_WORKER_EXIT=1:-1 " + mpirun(3) + "--enable-recovery ",
                                    "--no-time --threads 1 --worker-timeout 2", &log);
  EXPECT_EQ(got, ref);
  EXPECT_NE(log.find("worker rank 1 silent"), std::string::npos) << log;
}

TEST(CliSweep, KilledRunResumesToTheSameCsv) {
  const std::string d = fresh_dir("sweep_resume");
  const std::string spec = write_file(d + "/spec.yaml", kSampledSpec);
  const std::string ref = run_sweep(spec, d + "/ref", "", "--no-time --threads 1");
  const std::string out = d + "/run";
  // SIGTERM after 3 designs (the signal path a real kill takes): the journal keeps them, no CSV is written.
  std::string log;
  EXPECT_EQ(sh("SEAHOP_SWEEP_TEST_SIGNAL_AFTER=3 " + kBin + " sweep " + spec + " --out " + out + " --no-time --threads 1", &log),
            128 + 15) << log;
  EXPECT_NE(log.find("--resume"), std::string::npos) << log;
  EXPECT_FALSE(std::ifstream(out + "/sweep.csv").good());
  const auto journal = parse_csv(slurp(out + "/journal.jsonl"));
  EXPECT_GE(journal.size(), 4u);  // header + at least 3 designs
  EXPECT_LT(journal.size(), 10u);
  // Without --resume the journal is not overwritten.
  EXPECT_EQ(sh(kBin + " sweep " + spec + " --out " + out, &log), 2);
  EXPECT_NE(log.find("journal.jsonl"), std::string::npos) << log;
  // A torn last line (killed while writing) is dropped and that design runs again.
  std::ofstream(out + "/journal.jsonl", std::ios::app) << "{\"index\":7,\"metr";
  EXPECT_EQ(run_sweep(spec, out, "", "--no-time --threads 2 --resume", &log), ref);
  EXPECT_NE(log.find("resuming"), std::string::npos) << log;
  // Resuming a finished sweep computes nothing and rewrites the same files.
  EXPECT_EQ(run_sweep(spec, out, "", "--no-time --resume"), ref);
}

TEST(CliSweep, KilledMpiRunResumesToTheSameCsv) {
  if (!have_mpirun()) GTEST_SKIP() << "mpirun not installed";
  const std::string d = fresh_dir("sweep_mpiresume");
  const std::string spec = write_file(d + "/spec.yaml", kSampledSpec);
  const std::string ref = run_sweep(spec, d + "/ref", "", "--no-time --threads 1");
  const std::string out = d + "/run";
  // Rank 0 takes SIGTERM after 3 designs; mpirun then ends the job (non-zero exit), the journal stays.
  std::string log;
  EXPECT_NE(sh("SEAHOP_SWEEP_TEST_SIGNAL_AFTER=3 " + mpirun(2) + kBin + " sweep " + spec + " --out " + out +
               " --no-time --threads 1", &log), 0);
  EXPECT_NE(log.find("interrupted"), std::string::npos) << log;
  EXPECT_FALSE(std::ifstream(out + "/sweep.csv").good());
  EXPECT_EQ(run_sweep(spec, out, mpirun(2), "--no-time --threads 1 --resume", &log), ref);
  EXPECT_NE(log.find("resuming"), std::string::npos) << log;
}

TEST(CliSweep, SigintFromOutsideLosesOnlyDesignsInFlight) {
  const std::string d = fresh_dir("sweep_sigint");
  // Enough work that the run is still going when the signal comes (the signal follows the third design; the
  // whole run takes about 0.75 s on one thread here, the signal comes after about 30 ms).
  const std::string spec = write_file(d + "/spec.yaml", R"(preset: initial
vary:
  k: {from: 1500, to: 2500, steps: 200}
metrics: [neutral_alpha_td, family_area]
options:
  family_area: {grid: 21x21, motion: accel}
)");
  const std::string out = d + "/run";
  const std::string cmd = kBin + " sweep " + spec + " --out " + out + " --no-time --threads 1 & pid=$!; "
                          "while [ \"$(cat " + out + "/journal.jsonl 2>/dev/null | wc -l)\" -lt 3 ]; do sleep 0.02; done; "
                          "kill -INT $pid; wait $pid; echo rc=$?";
  std::string log;
  sh(cmd, &log);
  EXPECT_NE(log.find("rc=130"), std::string::npos) << log;
  EXPECT_FALSE(std::ifstream(out + "/sweep.csv").good());
  const std::string resumed = run_sweep(spec, out, "", "--no-time --resume");
  EXPECT_EQ(resumed, run_sweep(spec, d + "/ref", "", "--no-time --threads 2"));
}

// Each metric is the figure its command prints for the same design, to the last bit.
TEST(CliSweep, EachMetricEqualsItsCommand) {
  const std::string d = fresh_dir("sweep_metrics");
  const std::string a = write_file(d + "/a.yaml", R"(preset: initial
apex: [1.0, 0.7]
vary:
  k: [1800, 2000]
metrics: [neutral_alpha_td, min_precompression_passive, family_area, passive_bottoms_out, ocp_area]
options:
  family_area: {grid: 9x9}
  ocp_area: {points: 6, intervals: 12, trace: both, probe: off, refine: off, compare_grid: 5x5, mesh: uniform}
)");
  const std::string csv = run_sweep(a, d + "/a", "", "--threads 2");
  const std::string set = " --preset initial --set k=2000 --apex 1.0,0.7 ";
  auto json_of = [&](const std::string& args) {
    const CliResult r = run_seahop(args);
    EXPECT_EQ(r.code, 0) << args << "\n" << r.err;
    return nlohmann::json::parse(r.out);
  };
  EXPECT_EQ(csv_value(csv, "k", "2000", "neutral_alpha_td"), json_of("neutral" + set + "--json")["alpha_td_deg"].get<double>());
  EXPECT_EQ(csv_value(csv, "k", "2000", "min_precompression_passive"),
            json_of("precompression" + set + "--values 0 --grid 3x3 --out " + d + "/pc --json")["min_precompression_passive"].get<double>());
  const auto reach = json_of("reach --method sample" + set + "--grid 9x9 --out " + d + "/rs --json");
  for (const char* m : {"unit", "ramp", "accel"})
    for (const char* lim : {"no_limit", "limit"})
      EXPECT_EQ(csv_value(csv, "k", "2000", std::string("family_area.") + m + "." + lim),
                reach["families"][m][lim]["concave_hull"]["area"].get<double>()) << m << " " << lim;
  const auto apex = json_of("apex" + set + "--json");
  EXPECT_EQ(csv_value(csv, "k", "2000", "passive_bottoms_out.bottomed_out"), apex["bottomed_out"].get<bool>() ? 1.0 : 0.0);
  EXPECT_EQ(csv_value(csv, "k", "2000", "passive_bottoms_out.min_spring_length"), apex["min_spring_length"].get<double>());
  const auto ocp = json_of("reach --method ocp" + set +
                           "--points 6 --intervals 12 --trace both --probe off --refine off --compare-grid 5x5 --step-length off --mesh uniform --out " + d +
                           "/ro --json");
  EXPECT_EQ(csv_value(csv, "k", "2000", "ocp_area.area"), ocp["boundary"]["area"].get<double>());
  EXPECT_EQ(csv_value(csv, "k", "2000", "ocp_area.area_sweep"), ocp["sweep"]["boundary"]["area"].get<double>());
  EXPECT_EQ(csv_value(csv, "k", "2000", "ocp_area.max_error_estimate"),
            ocp["accuracy"]["max_error_estimate"].get<double>());

  const std::string b = write_file(d + "/b.yaml", R"(preset: new
vary:
  k: [2000]
metrics: [deadbeat_dh, symmetry_feasible_fraction]
options:
  deadbeat_dh: {motion: accel, spring_limit: on, target: [1.0, 0.7]}
  symmetry_feasible_fraction: {grid: 5x4}
)");
  const std::string csv_b = run_sweep(b, d + "/b");
  const std::string set_b = " --preset new --set k=2000 ";
  const auto db = json_of("deadbeat" + set_b + "--target 1.0,0.7 --motion accel --spring-limit on --dh-count 0 --json");
  EXPECT_EQ(db["status"], "ok");
  EXPECT_EQ(csv_value(csv_b, "k", "2000", "deadbeat_dh.dh_min"), db["dh_min"].get<double>());
  EXPECT_EQ(csv_value(csv_b, "k", "2000", "deadbeat_dh.dh_max"), db["dh_max"].get<double>());
  const auto sym = json_of("symmetry" + set_b + "--grid 5x4 --out " + d + "/sy --json");
  EXPECT_EQ(csv_value(csv_b, "k", "2000", "symmetry_feasible_fraction"),
            static_cast<double>(sym["feasible_count"].get<int>()) / sym["total"].get<int>());
}

TEST(CliSweep, FailedMetricIsAStatusWithEmptyCellsNeverADroppedRowOrNan) {
  const std::string d = fresh_dir("sweep_fail");
  // Apex 0.3 m is below the touchdown height: no neutral angle, no step.
  const std::string spec = write_file(d + "/spec.yaml", R"(vary:
  apex_y: [0.7, 0.3]
metrics: [neutral_alpha_td, passive_bottoms_out]
)");
  const std::string csv = run_sweep(spec, d + "/o");
  const auto rows = parse_csv(csv);
  ASSERT_EQ(rows.size(), 3u);
  EXPECT_EQ(rows[1].back(), "ok");
  EXPECT_EQ(rows[2][0], "0.3");
  EXPECT_EQ(rows[2][1], "");
  EXPECT_EQ(rows[2].back(), "neutral_alpha_td:no_neutral_angle;passive_bottoms_out:no_neutral_angle");
  EXPECT_EQ(csv.find("nan"), std::string::npos);
}

TEST(CliSweep, EveryBadSpecClassIsRejectedBeforeAnyWorkWithFileLineKey) {
  const std::string d = fresh_dir("sweep_bad");
  struct Case {
    const char* what;
    const char* yaml;
    const char* expect;  // after "FILE:"
  };
  const Case cases[] = {
      {"unknown top key", "vary: {k: [1]}\nmetrics: [neutral_alpha_td]\nvarry: 1\n", ":3: varry: unknown key"},
      {"unknown vary key", "vary:\n  stiffness: [1, 2]\nmetrics: [neutral_alpha_td]\n", ":2: vary.stiffness: unknown key"},
      {"unknown metric", "vary: {k: [1000]}\nmetrics:\n  - neutral_alpha_td\n  - area\n", ":4: metrics: unknown metric 'area'"},
      {"unknown option", "vary: {k: [1000]}\nmetrics: [ocp_area]\noptions:\n  ocp_area: {points: 8, tolerance: 1e-4}\n",
       ":4: options.ocp_area.tolerance: unknown option"},
      {"option without effect",
       "vary: {k: [1000]}\nmetrics: [ocp_area]\noptions:\n  ocp_area: {limits: unit, vertices: structure}\n",
       ":4: options.ocp_area.vertices: structure has no effect with limits unit"},
      {"bad option value", "vary: {k: [1000]}\nmetrics: [family_area]\noptions:\n  family_area:\n    grid: 9by9\n",
       ":5: options.family_area.grid"},
      {"empty list", "vary:\n  k: []\nmetrics: [neutral_alpha_td]\n", ":2: vary.k: empty list"},
      {"empty range", "vary:\n  k: {from: 2000, to: 2000, steps: 5}\nmetrics: [neutral_alpha_td]\n", ":2: vary.k: empty range"},
      {"steps < 1", "vary:\n  k: {from: 1000, to: 2000,\n      steps: 0}\nmetrics: [neutral_alpha_td]\n", ":3: vary.k.steps"},
      {"fractional steps", "vary:\n  k: {from: 1000, to: 2000, steps: 2.5}\nmetrics: [neutral_alpha_td]\n", ":2: vary.k.steps"},
      {"non-numeric value", "vary:\n  k: [1000,\n      stiff]\nmetrics: [neutral_alpha_td]\n", ":3: vary.k: expected a finite number"},
      {"non-numeric range", "vary:\n  v_max: {from: fast, to: 2, steps: 3}\nmetrics: [neutral_alpha_td]\n", ":2: vary.v_max.from"},
      {"log of zero", "vary:\n  v_max: {from: 0, to: 2, steps: 3, scale: log}\nmetrics: [neutral_alpha_td]\n", ":2: vary.v_max: scale log"},
      {"invalid combination", "preset: initial\nvary:\n  L_f: [0.37, 0.6]\nmetrics: [neutral_alpha_td]\n",
       ":3: vary: design 1 (L_f = 0.6): parameters: parameter 'L_f'"},
      {"negative mass", "vary:\n  k: [2000]\n  M: [7.5, -1]\nmetrics: [neutral_alpha_td]\n",
       ":3: vary: design 1 (k = 2000, M = -1): parameters: parameter 'M'"},
      {"zip of unequal lengths", "vary:\n  k: [1, 2]\n  M: [1, 2, 3]\ncombine: zip\nmetrics: [neutral_alpha_td]\n",
       ":4: combine: zip needs lists of one length"},
      {"unknown preset", "preset: old\nvary: {k: [1000]}\nmetrics: [neutral_alpha_td]\n", ":1: preset: unknown preset"},
      {"bad set value", "set: {k: soft}\nvary: {M: [7]}\nmetrics: [neutral_alpha_td]\n", ":1: set.k"},
      {"malformed YAML", "vary: {k: [1000\nmetrics: [neutral_alpha_td]\n", "malformed YAML"},
      {"no metrics", "vary: {k: [1000]}\n", ": metrics: expected a list"},
  };
  int i = 0;
  for (const Case& c : cases) {
    const std::string spec = write_file(d + "/bad" + std::to_string(++i) + ".yaml", c.yaml);
    const std::string out = d + "/out" + std::to_string(i);
    const CliResult r = run_seahop("sweep " + spec + " --out " + out);
    EXPECT_EQ(r.code, 2) << c.what;
    // "FILE:LINE: key: ..." (a YAML syntax error: "FILE:LINE: malformed YAML"; a missing key: "FILE: key: ...").
    const std::string e = c.expect;
    if (e[0] == ':') EXPECT_NE(r.err.find(spec + e), std::string::npos) << c.what << ": " << r.err;
    else EXPECT_NE(r.err.find(e), std::string::npos) << c.what << ": " << r.err;
    EXPECT_EQ(r.err.rfind("seahop: " + spec + ":", 0), 0u) << c.what << ": " << r.err;
    EXPECT_FALSE(std::ifstream(out + "/journal.jsonl").good()) << c.what << ": work started";
  }
}

TEST(CliSweep, DryRunChecksAFullSpecAndNamesItsColumnsWithoutWork) {
  const std::string d = fresh_dir("sweep_dry");
  const std::string spec = write_file(d + "/spec.yaml", R"(preset: initial            # and/or config: FILE.yaml, set: {key: value}
apex: [1.0, 0.7]
alpha_td: neutral
vary:
  k: [1500, 1750, 2000, 2250, 2500]
  precompression: {from: 0.0, to: 0.08, steps: 9}
  v_max: {from: 0.25, to: 2.0, steps: 4, scale: log}
combine: product
metrics: [neutral_alpha_td, min_precompression_passive, family_area, ocp_area, deadbeat_dh]
options:
  ocp_area: {limits: accel, spring_limit: on, trace: both}
  deadbeat_dh: {motion: accel, spring_limit: on, target: [1.0, 0.7]}
)");
  const CliResult r = run_seahop("sweep " + spec + " --dry-run");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("180 designs"), std::string::npos) << r.out;
  for (const char* c : {" k ", " precompression ", " v_max ", " family_area.accel.limit ", " family_area.unit.no_limit ",
                        " ocp_area.area ", " ocp_area.max_error_estimate ", " ocp_area.area_sweep ", " deadbeat_dh.dh_min ", " deadbeat_dh.dh_max ",
                        " status time_s"})
    EXPECT_NE(r.out.find(c), std::string::npos) << c << "\n" << r.out;
  // The default trace (auto) has the sweep's area column where it runs both tracers: unit limits only.
  for (const char* limits : {"accel", "unit"}) {
    const std::string auto_spec = write_file(d + "/auto_" + limits + ".yaml",
                                        std::string("preset: initial\nvary: {k: [2000]}\nmetrics: [ocp_area]\n"
                                                    "options:\n  ocp_area: {limits: ") + limits + "}\n");
    const CliResult a = run_seahop("sweep " + auto_spec + " --dry-run");
    EXPECT_EQ(a.code, 0) << a.err;
    EXPECT_EQ(a.out.find(" ocp_area.area_sweep ") != std::string::npos, std::string(limits) == "unit") << a.out;
  }
}

TEST(CliSweep, PicturesHeatMapForTwoKeysLinePlotForOneAndPairsForMore) {
  const std::string d = fresh_dir("sweep_pictures");
  const std::string one = write_file(d + "/one.yaml", "vary:\n  k: [1500, 2000, 2500]\nmetrics: [neutral_alpha_td]\n");
  run_sweep(one, d + "/one");
  const std::string line = slurp(d + "/one/sweep_neutral_alpha_td.svg");
  EXPECT_NE(line.find("<polyline"), std::string::npos);
  const std::string two = write_file(d + "/two.yaml", "vary:\n  k: [1500, 2000, 2500]\n  v_max: {from: 0.25, to: 2, steps: 4, scale: log}\n"
                                                 "metrics: [neutral_alpha_td]\n");
  run_sweep(two, d + "/two");
  const std::string heat = slurp(d + "/two/sweep_neutral_alpha_td.svg");
  size_t cells = 0;
  for (size_t p = heat.find("<polygon"); p != std::string::npos; p = heat.find("<polygon", p + 1)) ++cells;
  EXPECT_GE(cells, 12u);  // one per design (plus the colour key)
  const std::string three = write_file(d + "/three.yaml", "vary:\n  k: [1500, 2500]\n  v_max: [0.5, 1]\n  M: [7, 8]\n"
                                                     "metrics: [neutral_alpha_td]\n");
  run_sweep(three, d + "/three");
  for (const char* pair : {"k_v_max", "k_M", "v_max_M"}) {
    const std::string svg = slurp(d + "/three/sweep_neutral_alpha_td_" + pair + ".svg");
    EXPECT_NE(svg.find("others at their first value"), std::string::npos) << pair;
  }
  const auto j = nlohmann::json::parse(slurp(d + "/three/sweep.json"));
  EXPECT_EQ(j["designs"].size(), 8u);
  EXPECT_EQ(j["designs"][7]["parameters"]["M"], 8.0);
  EXPECT_TRUE(j.contains("seahop_version"));
}

}  // namespace

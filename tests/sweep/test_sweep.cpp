// Design sweeps (reach/sweep.h): design order, ranges, exact number text, the journal, result round trips.
#include "seahop/sweep/sweep.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>

#include "seahop/base/errors.h"

namespace seahop {
namespace {

std::string temp_path(const std::string& name) {
  return ::testing::TempDir() + "seahop_sweep_lib_" + std::to_string(::getpid()) + "_" + name;
}

SweepSpec spec_from(const std::string& name, const std::string& yaml) {
  const std::string path = temp_path(name + ".yaml");
  std::ofstream(path) << yaml;
  return load_sweep_spec(path);
}

TEST(Sweep, ProductHasTheFirstKeySlowestAndZipPairsValues) {
  const SweepSpec s = spec_from("product", "vary:\n  k: [1000, 2000]\n  M: [6, 7, 8]\nmetrics: [neutral_alpha_td]\n");
  const auto d = sweep_designs(s);
  ASSERT_EQ(d.size(), 6u);
  EXPECT_EQ(d[0].values, (std::vector<double>{1000, 6}));
  EXPECT_EQ(d[2].values, (std::vector<double>{1000, 8}));
  EXPECT_EQ(d[3].values, (std::vector<double>{2000, 6}));
  EXPECT_EQ(d[5].p.k, 2000);
  EXPECT_EQ(d[5].p.M, 8);
  const SweepSpec z = spec_from("zip", "vary:\n  k: [1000, 2000]\n  M: [6, 7]\ncombine: zip\nmetrics: [neutral_alpha_td]\n");
  const auto dz = sweep_designs(z);
  ASSERT_EQ(dz.size(), 2u);
  EXPECT_EQ(dz[1].values, (std::vector<double>{2000, 7}));
}

TEST(Sweep, RangesHitTheirEndsExactlyAndLogStepsHaveOneRatio) {
  const SweepSpec s = spec_from("ranges",
                                "vary:\n  precompression: {from: 0.0, to: 0.08, steps: 9}\n"
                                "  v_max: {from: 0.25, to: 2.0, steps: 4, scale: log}\nmetrics: [neutral_alpha_td]\n");
  const auto& p = s.axes[0].values;
  ASSERT_EQ(p.size(), 9u);
  EXPECT_EQ(p.front(), 0.0);
  EXPECT_EQ(p.back(), 0.08);
  EXPECT_NEAR(p[4], 0.04, 1e-17);
  const auto& v = s.axes[1].values;
  ASSERT_EQ(v.size(), 4u);
  EXPECT_EQ(v.front(), 0.25);
  EXPECT_EQ(v.back(), 2.0);
  EXPECT_TRUE(s.axes[1].log_scale);
  for (size_t i = 1; i < v.size(); ++i) EXPECT_NEAR(v[i] / v[i - 1], 2.0, 1e-12);
  // Precompression is applied after the other keys: it is relative to L0 - L_f of the design.
  const auto d = sweep_designs(s);
  EXPECT_NEAR(d[1 * 4].p.precompression(), p[1], 1e-15);
}

TEST(Sweep, PrecompressionFollowsAVariedFixedLegLength) {
  const SweepSpec s = spec_from("order", "vary:\n  precompression: [0.02]\n  L_f: [0.3]\nmetrics: [neutral_alpha_td]\n");
  const auto d = sweep_designs(s);
  EXPECT_NEAR(d[0].p.L_k0, 0.5 - 0.3 + 0.02, 1e-15);
}

TEST(Sweep, ShortestNumberReadsBackAsTheSameDouble) {
  for (double v : {0.0, 1.0, -0.09275649458196, 0.1 + 0.2, 1e-300, 123456789.125, M_PI, 2000.0})
    EXPECT_EQ(std::strtod(shortest_number(v).c_str(), nullptr), v) << shortest_number(v);
  EXPECT_EQ(shortest_number(2000.0), "2000");
  EXPECT_EQ(shortest_number(0.1 + 0.2), "0.30000000000000004");
}

TEST(Sweep, ResultSurvivesTheJournalLineExactly) {
  const SweepSpec s = spec_from("roundtrip", "vary:\n  k: [2000]\nmetrics: [neutral_alpha_td, passive_bottoms_out]\n");
  const auto d = sweep_designs(s);
  const SweepResult r = evaluate_design(s, d[0]);
  ASSERT_EQ(r.status, "ok");
  const SweepResult back = sweep_result_from_json(nlohmann::json::parse(to_json(r).dump()));
  EXPECT_EQ(sweep_csv(s, d, {back}), sweep_csv(s, d, {r}));
  EXPECT_EQ(back.metrics[0].values[0].get<double>(), r.metrics[0].values[0].get<double>());
}

TEST(Sweep, JournalResumesWholeLinesDropsATornOneAndRefusesAnotherSpec) {
  const SweepSpec s = spec_from("journal", "vary:\n  k: [1500, 2000, 2500]\nmetrics: [neutral_alpha_td]\n");
  const auto d = sweep_designs(s);
  const std::string dir = temp_path("journal_dir");
  std::system(("rm -rf " + dir + " && mkdir -p " + dir).c_str());
  {
    SweepJournal j(dir, s, 3, false);
    j.append(evaluate_design(s, d[2]));
    j.append(evaluate_design(s, d[0]));
  }
  std::ofstream(dir + "/journal.jsonl", std::ios::app) << "{\"index\":1,\"sta";  // killed while writing
  EXPECT_THROW(SweepJournal(dir, s, 3, false), InputError);  // nothing is overwritten without --resume
  {
    SweepJournal j(dir, s, 3, true);
    ASSERT_EQ(j.done().size(), 2u);
    EXPECT_EQ(j.done()[0].index, 2);
    EXPECT_EQ(j.done()[1].index, 0);
    j.append(evaluate_design(s, d[1]));
  }
  {
    SweepJournal j(dir, s, 3, true);
    EXPECT_EQ(j.done().size(), 3u);  // the torn line was cut before the new one was appended
  }
  const SweepSpec other = spec_from("journal_other", "vary:\n  k: [1500, 2000, 2600]\nmetrics: [neutral_alpha_td]\n");
  EXPECT_THROW(SweepJournal(dir, other, 3, true), InputError);
}

TEST(Sweep, RunSweepOnThreadsGivesEveryDesignInOrder) {
  const SweepSpec s = spec_from("run", "vary:\n  k: {from: 1500, to: 2500, steps: 5}\nmetrics: [neutral_alpha_td]\n");
  const auto d = sweep_designs(s);
  const std::string dir = temp_path("run_dir");
  std::system(("rm -rf " + dir + " && mkdir -p " + dir).c_str());
  SweepJournal j(dir, s, 5, false);
  SweepRunOptions o;
  o.threads = 2;
  const auto r = run_sweep(s, d, j, o);
  ASSERT_EQ(r.size(), 5u);
  for (int i = 0; i < 5; ++i) {
    EXPECT_EQ(r[i].index, i);
    EXPECT_EQ(r[i].status, "ok");
  }
  // A stiffer spring: the neutral angle (the one that keeps the apex speed) moves towards the vertical.
  for (int i = 1; i < 5; ++i)
    EXPECT_LT(r[i].metrics[0].values[0].get<double>(), r[i - 1].metrics[0].values[0].get<double>());
}

}  // namespace
}  // namespace seahop

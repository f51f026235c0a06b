// The validation layer and strict YAML through the library API: ranges, messages, files that are not
// files, and the Hopper B / drop-model step budgets.
#include <gtest/gtest.h>
#include <unistd.h>


#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>

#include "seahop/models/config.h"
#include "seahop/base/errors.h"
#include "seahop/models/hopper_b/drop.h"
#include "seahop/models/hopper_b/params.h"
#include "seahop/models/hopper_b/step.h"
#include "seahop/base/validate.h"
#include "../support/input_error_message.h"

using namespace seahop;

namespace {
using test_support::message_of;
}  // namespace

TEST(Hardening, EveryParameterHasABoundedRange) {
  for (const auto& key : param_keys()) {
    Params p;
    for (double v : {1e308, -1e308, double(NAN), double(INFINITY)}) {
      const std::string m = message_of([&] { set_param(p, key, v); });
      EXPECT_NE(m.find("parameter '" + key + "'"), std::string::npos) << key << " = " << v << ": " << m;
      EXPECT_NE(m.find("expected a value in"), std::string::npos) << m;
    }
  }
  Params p;
  EXPECT_NO_THROW(set_param(p, "k", 1e7));
  EXPECT_NE(message_of([&] { set_param(p, "M", 1e-300); }).find("[0.001, 10000] kg"), std::string::npos);
  EXPECT_NE(param_key_help().find("k [1, 1e+07] N/m"), std::string::npos) << param_key_help();
}

TEST(Hardening, HopperBParametersHaveBoundedRanges) {
  for (const auto& key : hopper_b_keys()) {
    HopperBParams p;
    const std::string m = message_of([&] { set_hopper_b_param(p, key, 1e308); });
    EXPECT_NE(m.find("'" + key + "'"), std::string::npos) << key << ": " << m;
  }
  // Every preset lies inside its own ranges.
  for (double pitch : {2.0, 5.0}) EXPECT_NO_THROW(validate(hopper_b_preset(pitch), "preset"));
  for (const auto& name : preset_names()) EXPECT_NO_THROW(validate(preset(name), name)) << name;
}

TEST(Hardening, PrintableEscapesAndShortens) {
  EXPECT_EQ(printable("a\x01\x1b[b"), "a\\x01\\x1b[b");
  const std::string s = printable(std::string(100000, '7'));
  EXPECT_LT(s.size(), 100u);
  EXPECT_NE(s.find("(100000 bytes)"), std::string::npos) << s;
  EXPECT_EQ(printable("\xC3\xA9"), "\\xc3\\xa9");
}

TEST(Hardening, StrictYamlRejectsDuplicatesDocumentsAndComplexKeys) {
  const Params base;
  EXPECT_NE(message_of([&] { parse_config("k: 1000\nk: 2000\n", "c.yaml", base); }).find("c.yaml:2: key 'k' appears twice"),
            std::string::npos);
  EXPECT_NE(message_of([&] { parse_config("k: 1000\n---\nk: 2000\n", "c.yaml", base); }).find("second YAML document"),
            std::string::npos);
  EXPECT_NE(message_of([&] { parse_config("? [a, b]\n: 1\n", "c.yaml", base); }).find("c.yaml:1: a complex"),
            std::string::npos);
  EXPECT_NE(message_of([&] { parse_config("a: &a [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]\n"
                                          "b: &b [*a, *a, *a, *a, *a, *a, *a, *a, *a, *a]\n"
                                          "c: &c [*b, *b, *b, *b, *b, *b, *b, *b, *b, *b]\n"
                                          "d: &d [*c, *c, *c, *c, *c, *c, *c, *c, *c, *c]\n"
                                          "e: &e [*d, *d, *d, *d, *d, *d, *d, *d, *d, *d]\n"
                                          "f: [*e, *e, *e, *e, *e, *e, *e, *e, *e, *e]\n",
                                          "c.yaml", base); })
                .find("more than"),
            std::string::npos);
  EXPECT_DOUBLE_EQ(parse_config("k: 1234\nM: 7\n", "c.yaml", base).k, 1234.0);
  // Found by the yaml_config fuzz target: yaml-cpp's LoadAll never returned on this input.
  const auto t0 = std::chrono::steady_clock::now();
  message_of([&] { parse_config(",L*", "c.yaml", base); });
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
}

TEST(Hardening, InputFilesThatAreNotFiles) {
  const std::string dir = ::testing::TempDir() + "hard_files_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  EXPECT_NE(message_of([&] { read_input_file(dir, "config"); }).find("is a directory"), std::string::npos);
  EXPECT_NE(message_of([&] { read_input_file(dir + "/none.yaml", "config"); }).find("no such file"), std::string::npos);
  std::filesystem::remove(dir + "/a");
  std::filesystem::remove(dir + "/b");
  std::filesystem::create_symlink(dir + "/b", dir + "/a");
  std::filesystem::create_symlink(dir + "/a", dir + "/b");
  EXPECT_NE(message_of([&] { read_input_file(dir + "/a", "config"); }).find(dir + "/a: cannot open config"),
            std::string::npos);
  std::ofstream(dir + "/bom.yaml") << "\xEF\xBB\xBFk: 1500\n";
  EXPECT_EQ(read_input_file(dir + "/bom.yaml", "config"), "k: 1500\n");
  EXPECT_DOUBLE_EQ(load_config(dir + "/bom.yaml", Params()).k, 1500.0);
}

TEST(Hardening, CountsAreDigitsOnly) {
  EXPECT_EQ(parse_count("41", "--grid", 1, 100), 41);
  for (const char* bad : {"1e3", "-1", " 4", "4.0", "", "99999999999999999999", "0x10"})
    EXPECT_THROW(parse_count(bad, "--grid", 1, 100000), InputError) << bad;
  EXPECT_THROW(parse_count("1000", "--grid", 1, 100), InputError);
}

// The Hopper B step never returns a NaN sample: a state that turns non-finite stops the run with a status.
TEST(Hardening, HopperBStepReportsIntegrationFailure) {
  HopperBStepOptions o;
  o.total_time = 0.05;
  // Far outside the validated ranges (the library's own guard, not the CLI's): a viscous friction that makes
  // explicit RK4 at 10 us unstable, and a NaN gravity.
  HopperBParams p;
  p.c_a = 1e12;
  HopperBStepResult r = hopper_b_step(p, o);
  EXPECT_EQ(r.status, HopperBStepStatus::integration_failed);
  EXPECT_LT(r.samples.size(), 50u);
  for (const auto& s : r.samples) EXPECT_TRUE(std::isfinite(s.q) && std::isfinite(s.La) && std::isfinite(s.energy));
  p = HopperBParams();
  p.g = NAN;
  r = hopper_b_step(p, o);
  EXPECT_EQ(r.status, HopperBStepStatus::integration_failed);
  EXPECT_TRUE(r.samples.empty());
  o.total_time = 1e6;  // 1e11 RK4 steps: over the budget, refused at once
  EXPECT_EQ(hopper_b_step(HopperBParams(), o).status, HopperBStepStatus::invalid_options);
}

// A spring far stiffer than the sampling resolves reverses millions of times between two samples: the
// budget ends the trajectory (NaN tail) instead of spinning.
TEST(Hardening, DropTrajectoryHasAStepBudget) {
  std::vector<double> t;
  for (int j = 0; j < 200; ++j) t.push_back(j * 1.0);  // 1 Hz sampling over 200 s
  DropParams<double> d{1e7, 0.0, 1e-3, 0.0, 0.0, 9.81};  // k, precompression, M, c, F_c, g: omega = 1e5 rad/s
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<double> x = drop_compression(t, 0.5, d);
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
  ASSERT_EQ(x.size(), t.size());
  EXPECT_TRUE(std::isnan(x.back()));
  EXPECT_EQ(x.front(), 0.0);  // before the release: on the stop
}

// Presets follow the paper's tables; every invalid value is rejected with a message naming its key.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>

#include "seahop/models/config.h"
#include "seahop/base/errors.h"
#include "../support/input_error_message.h"

using namespace seahop;

namespace {
using test_support::message_of;
std::string write_tmp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + name;
  std::ofstream(path) << text;
  return path;
}
}  // namespace

TEST(Params, PresetsMatchTheTables) {
  const Params a = preset("initial");
  EXPECT_EQ(a.L_f, 0.37);
  EXPECT_EQ(a.L_k0, 0.13);
  EXPECT_NEAR(a.precompression(), 0.0, 1e-15);
  const Params n = preset("new");
  EXPECT_EQ(n.v_max, 1.5);
  EXPECT_EQ(n.a_max, 60);
  EXPECT_NEAR(n.precompression(), 0.037, 1e-15);
  const Params s = preset("symmetry");
  EXPECT_EQ(s.m_f, 0.0);
  EXPECT_EQ(s.L_k0, 0.25);
  EXPECT_EQ(s.L_f, 0.3);
  EXPECT_THROW(preset("fast"), InputError);
}

TEST(Params, PrecompressionSetsRestLength) {
  Params p = preset("initial");
  set_param(p, "precompression", 0.06);
  EXPECT_NEAR(p.L_k0, 0.19, 1e-15);  // "6 cm on the initial set": 0.13 + 0.06
}

// The spring's travel from its stop, L0 - L_f - Lk_min, bounds the precompression: the initial set's spring
// travels 0.5 - 0.37 - 0 = 0.13 m; a value beyond it reads as centimetres where a hundredth of it fits.
TEST(Params, PrecompressionBeyondTheSpringTravelNamesTheUnit) {
  Params p = preset("initial");
  set_param(p, "precompression", 0.13);
  EXPECT_EQ(message_of([&] { validate(p, "--values 0.13"); }), "");
  set_param(p, "precompression", 2);
  EXPECT_EQ(message_of([&] { validate(p, "--values 2"); }),
            "--values 2: parameter 'precompression' = 2: expected metres, at most the spring's travel "
            "L0 - L_f - Lk_min = 0.13 m (2 looks like centimetres: 0.02 m)");
  set_param(p, "precompression", 0.2);  // beyond the travel, but no whole number of centimetres: no hint
  EXPECT_EQ(message_of([&] { validate(p); }), "parameters: parameter 'precompression' = 0.2: expected metres, at most "
                                              "the spring's travel L0 - L_f - Lk_min = 0.13 m");
  Params q = preset("initial");
  set_param(q, "Lk_min", 0.05);  // a spring-travel limit shortens the travel
  set_param(q, "precompression", 0.1);
  EXPECT_NE(message_of([&] { validate(q); }).find("L0 - L_f - Lk_min = 0.08 m"), std::string::npos);
}

TEST(Params, EachInvalidValueNamesItsKey) {
  const std::pair<const char*, double> bad[] = {{"M", -1},    {"M", 0},        {"m_f", -0.1}, {"k", 0},
                                                {"L0", -0.5}, {"L_f", 0.5},    {"g", 0},      {"v_max", 0},
                                                {"a_max", -1}, {"La_min", 0.05}, {"La_max", -0.05},
                                                {"Lk_min", 0.2}, {"t_max", 0}};
  for (const auto& [key, value] : bad) {
    Params p = preset("initial");
    // Out-of-range values are refused by set_param itself, relations between keys by validate.
    const std::string msg = message_of([&] { set_param(p, key, value); validate(p); });
    EXPECT_NE(msg.find(std::string("'") + key + "'"), std::string::npos) << key << ": " << msg;
  }
  Params p = preset("initial");
  EXPECT_NE(message_of([&] { set_param(p, "mass", 1); }).find("unknown parameter 'mass'"), std::string::npos);
  EXPECT_NE(message_of([&] { set_param(p, "k", NAN); }).find("'k'"), std::string::npos);
}

TEST(Config, YamlOverPresetThenOverrides) {
  const std::string path = write_tmp("cfg_ok.yaml", "k: 2500\nprecompression: 0.02\n");
  const Params p = resolve_params("initial", path, {"M=8"});
  EXPECT_EQ(p.k, 2500);
  EXPECT_NEAR(p.precompression(), 0.02, 1e-15);
  EXPECT_EQ(p.M, 8);
  EXPECT_EQ(p.L_f, 0.37);
}

TEST(Config, BadYamlNamesFileLineAndKey) {
  const std::string unknown = write_tmp("cfg_unknown.yaml", "k: 2500\nstiffness: 3\n");
  const std::string msg = message_of([&] { resolve_params("initial", unknown, {}); });
  EXPECT_NE(msg.find(unknown + ":2"), std::string::npos) << msg;
  EXPECT_NE(msg.find("stiffness"), std::string::npos) << msg;

  const std::string nan = write_tmp("cfg_nan.yaml", "k: .nan\n");
  EXPECT_NE(message_of([&] { resolve_params("initial", nan, {}); }).find("'k'"), std::string::npos);

  const std::string text = write_tmp("cfg_text.yaml", "M: heavy\n");
  EXPECT_NE(message_of([&] { resolve_params("initial", text, {}); }).find("expected a finite number"),
            std::string::npos);

  const std::string broken = write_tmp("cfg_broken.yaml", "k: [1, 2\n");
  EXPECT_NE(message_of([&] { resolve_params("initial", broken, {}); }).find("malformed YAML"), std::string::npos);

  const std::string neg = write_tmp("cfg_neg.yaml", "M: -7.5\n");
  EXPECT_NE(message_of([&] { resolve_params("initial", neg, {}); }).find("'M'"), std::string::npos);

  EXPECT_NE(message_of([&] { resolve_params("initial", "/nonexistent/x.yaml", {}); }).find("cannot open"),
            std::string::npos);
}

TEST(Config, BadOverrides) {
  EXPECT_NE(message_of([] { resolve_params("initial", "", {"k"}); }).find("KEY=VALUE"), std::string::npos);
  EXPECT_NE(message_of([] { resolve_params("initial", "", {"k=abc"}); }).find("--set k"), std::string::npos);
  EXPECT_NE(message_of([] { resolve_params("initial", "", {"La_min=0.2"}); }).find("La_min"), std::string::npos);
}

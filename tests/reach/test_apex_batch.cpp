// apex_batch: each element is the step `seahop apex` takes (through the JSON the command prints: null where
// the batch has NaN), whatever the number of threads, and a bad element is refused naming it, with the
// command's own range.
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "seahop/base/errors.h"
#include "seahop/reach/apex_batch.h"

namespace seahop {
namespace {

double number_or_nan(const nlohmann::json& j) { return j.is_number() ? j.get<double>() : NAN; }

bool same(double a, double b) { return (std::isnan(a) && std::isnan(b)) || std::memcmp(&a, &b, sizeof a) == 0; }

TEST(ApexBatch, EachElementIsTheCommandsStepOnAnyNumberOfThreads) {
  const Params p = preset("initial");
  const double alpha = 100.0 * M_PI / 180;
  std::vector<double> t0, amp;
  for (double t : {0.0, 0.03, 0.08, 0.2, 3.0})  // 3 s: after the stance, a passive step
    for (double a : {-0.1, -0.02, 0.05, 0.1}) {
      t0.push_back(t);
      amp.push_back(a);
    }
  StepOptions opt;
  const ApexBatchResult one = apex_batch(p, 1.0, 0.7, alpha, MotionClass::accel, t0.data(), amp.data(), t0.size(), opt, 1);
  const ApexBatchResult two = apex_batch(p, 1.0, 0.7, alpha, MotionClass::accel, t0.data(), amp.data(), t0.size(), opt, 2);
  ASSERT_EQ(one.status.size(), t0.size());
  int ok = 0;
  for (size_t i = 0; i < t0.size(); ++i) {
    const nlohmann::json j = to_json(apex_step(
        p, 1.0, 0.7, alpha, ActuatorProfile::step(MotionClass::accel, t0[i], amp[i], p.v_max, p.a_max), opt));
    EXPECT_EQ(to_string(one.status[i]), j["status"].get<std::string>()) << i;
    EXPECT_TRUE(same(one.x[i], number_or_nan(j["apex_out"]["x"]))) << i;
    EXPECT_TRUE(same(one.xdot[i], number_or_nan(j["apex_out"]["xdot"]))) << i;
    EXPECT_TRUE(same(one.y[i], number_or_nan(j["apex_out"]["y"]))) << i;
    EXPECT_TRUE(same(one.min_spring_length[i], number_or_nan(j["min_spring_length"]))) << i;
    EXPECT_EQ(one.status[i], two.status[i]) << i;
    EXPECT_TRUE(same(one.y[i], two.y[i]) && same(one.xdot[i], two.xdot[i]) && same(one.x[i], two.x[i])) << i;
    ok += one.status[i] == StepStatus::ok;
  }
  EXPECT_GT(ok, 10);
}

TEST(ApexBatch, ABadElementIsRefusedNamingItWithTheCommandsRange) {
  const Params p = preset("initial");
  auto message = [&](std::vector<double> t0, std::vector<double> amp) -> std::string {
    try {
      apex_batch(p, 1.0, 0.7, 1.7, MotionClass::accel, t0.data(), amp.data(), t0.size(), {}, 2);
    } catch (const InputError& e) {
      return e.what();
    }
    return "accepted";
  };
  EXPECT_EQ(message({0.0, 1e308}, {0.05, 0.05}), "--t0[1]: '1e+308': expected a finite number in [0, 100] s");
  EXPECT_EQ(message({0.0, 0.1, -1.0}, {0.05, 0.05, 0.05}), "--t0[2]: expected a time >= 0 [s]");
  EXPECT_EQ(message({0.0, NAN}, {0.05, 0.05}), "--t0[1]: expected a time >= 0 [s]");
  EXPECT_EQ(message({0.0}, {20.0}), "--amp[0]: '20': expected a finite number in [-10, 10] m");
  EXPECT_NE(message({0.0, 0.0}, {0.05, 5.0}).find("--amp[1] 5.000000: outside the actuator travel"), std::string::npos);
  EXPECT_EQ(message({100.0}, {0.0}), "accepted");  // the ends of the range are in it
}

}  // namespace
}  // namespace seahop

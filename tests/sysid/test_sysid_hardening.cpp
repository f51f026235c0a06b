// sysid on hostile input through the library API: log cells out of range, the same file twice, a Ceres
// failure reported as `failed` (never `converged`), option ranges, and glog kept quiet.
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>

#include <gtest/gtest.h>

#include "seahop/base/errors.h"
#include "seahop/sysid/drop_log.h"
#include "seahop/sysid/fit.h"
#include "seahop/sysid/simulate.h"
#include "../support/input_error_message.h"

using namespace seahop;
using namespace seahop::sysid;

namespace {
using test_support::message_of;

std::vector<DropLog> small_logs() {
  SimulateOptions o;
  o.drops_per_mass = 2;
  o.length_min = o.length_max = 1.0;
  std::vector<DropLog> logs;
  for (const auto& d : simulate_drops(DropTruth(), o)) logs.push_back(d.log);
  return logs;
}
}  // namespace

TEST(SysidHardening, LogCellsOutsideTheRigsRangeNameLineAndColumn) {
  const std::string ok = "t,body_height,leg_compression\n0,0.45,0\n";
  EXPECT_NE(message_of([&] { parse_drop_log(ok + "0.001,0.45,2147483648\n", "d.csv"); })
                .find("d.csv:3: column 'leg_compression' = 2147483648: expected a value in [-1, 1] m"),
            std::string::npos);
  EXPECT_NE(message_of([&] { parse_drop_log(ok + "0.001,1e308,0\n", "d.csv"); }).find("d.csv:3: column 'body_height'"),
            std::string::npos);
  // A byte-order mark is ignored alike in CSV and YAML.
  std::string text = "\xEF\xBB\xBF" + ok;
  for (int j = 1; j < 12; ++j) text += std::to_string(j * 1e-3) + ",0.45,0\n";
  EXPECT_EQ(parse_drop_log(text, "d.csv").size(), 12u);
}

TEST(SysidHardening, SameFileTwiceUnderTwoNamesIsAnError) {
  const std::string dir = ::testing::TempDir() + "sysid_twice_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  std::ofstream(dir + "/drop_00.csv") << drop_log_csv(small_logs()[0]);
  const std::string m = "logs:\n  - {file: drop_00.csv, added_mass: 0}\n  - {file: ./drop_00.csv, added_mass: 1.5}\n";
  EXPECT_NE(message_of([&] { parse_manifest(m, dir + "/manifest.yaml"); }).find("manifest.yaml:3: log './drop_00.csv' is listed twice"),
            std::string::npos);
  EXPECT_NE(message_of([&] { parse_manifest("logs:\n  - {file: drop_00.csv, added_mass: 1e308}\n", dir + "/m.yaml"); })
                .find("[0, 10000] kg"),
            std::string::npos);
}

// A body_height of 1e308 (past the reader, straight into the library) makes Ceres' evaluation fail: the
// result must say failed with Ceres' reason, not `converged` with the start values.
TEST(SysidHardening, CeresFailureIsFailedWithAReason) {
  std::vector<DropLog> logs = small_logs();
  logs[1].body_height[logs[1].size() / 2] = 1e308;
  ::testing::internal::CaptureStderr();
  const FitResult r = fit_drops(logs);
  const std::string err = ::testing::internal::GetCapturedStderr();
  EXPECT_NE(r.status, FitStatus::converged) << r.message;
  EXPECT_FALSE(r.message.empty());
  EXPECT_GE(r.iterations, 0);
  EXPECT_TRUE(err.empty()) << "glog must be quiet unless verbose: " << err.substr(0, 500);
}

TEST(SysidHardening, FitOptionsHaveRanges) {
  for (double v : {double(NAN), double(INFINITY), 1e308, -1.0}) {
    FitOptions o;
    o.noise = v;
    EXPECT_NE(message_of([&] { validate(o); }).find("--noise"), std::string::npos) << v;
    o = FitOptions();
    o.nominal_mass = v;
    EXPECT_NE(message_of([&] { validate(o); }).find("--nominal-mass"), std::string::npos) << v;
    o = FitOptions();
    o.huber = v;
    EXPECT_NE(message_of([&] { validate(o); }).find("--huber"), std::string::npos) << v;
  }
  FitOptions o;
  o.huber = 1e-300;
  EXPECT_THROW(validate(o), InputError);
  o.huber = 1.345;
  EXPECT_NO_THROW(validate(o));
  SimulateOptions s;
  s.noise = 1e308;
  EXPECT_NE(message_of([&] { validate(s); }).find("--noise"), std::string::npos);
  s = SimulateOptions();
  s.added_masses = {0.0, 1e308};
  EXPECT_NE(message_of([&] { validate(s); }).find("--added-masses"), std::string::npos);
}

// A resolution far below what a double resolves beside the reading (1e-320 divides a reading to inf) leaves
// the readings as they are: the logs equal those of quantization 0 with the same seed, and nothing is inf.
TEST(SysidHardening, QuantizationBelowTheDoubleResolutionChangesNoReading) {
  SimulateOptions o;
  o.drops_per_mass = 1;
  o.added_masses = {0.0};
  o.rate = 200;
  o.length_min = o.length_max = 1.2;
  o.quantization = 1e-320;
  const std::vector<SimulatedDrop> tiny = simulate_drops(DropTruth(), o);
  o.quantization = 0;
  const std::vector<SimulatedDrop> none = simulate_drops(DropTruth(), o);
  ASSERT_EQ(tiny.size(), 1u);
  ASSERT_EQ(tiny[0].log.size(), none[0].log.size());
  for (size_t j = 0; j < tiny[0].log.size(); ++j) {
    ASSERT_TRUE(std::isfinite(tiny[0].log.body_height[j]) && std::isfinite(tiny[0].log.leg_compression[j])) << j;
    EXPECT_EQ(tiny[0].log.body_height[j], none[0].log.body_height[j]) << j;
    EXPECT_EQ(tiny[0].log.leg_compression[j], none[0].log.leg_compression[j]) << j;
  }
  // An encoder's resolution still rounds every reading to a whole number of steps.
  o.quantization = 15e-6;
  const std::vector<SimulatedDrop> coded = simulate_drops(DropTruth(), o);  // kept: the loop reads into it
  for (double v : coded[0].log.leg_compression)
    EXPECT_NEAR(v / 15e-6, std::round(v / 15e-6), 1e-6) << v;
}

// Logs are --duration +- 0.5 s after a hold of up to 0.5 s: a length that leaves no time after the release
// is refused with the lengths it would have had.
TEST(SysidHardening, LogsTooShortForTheHoldNameTheirLengths) {
  SimulateOptions o;
  o.length_min = 0.3;
  o.length_max = 1.3;
  EXPECT_EQ(message_of([&] { validate(o); }),
            "--duration: log lengths 0.3 to 1.3 s: expected lengths longer than the hold before release (up to 0.5 s)");
}

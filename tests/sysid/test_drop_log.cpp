// Drop-log and manifest readers: every bad input is one InputError naming the file and line.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "seahop/base/errors.h"
#include "seahop/sysid/drop_log.h"
#include "seahop/sysid/simulate.h"

namespace {

const std::string kData = std::string(SEAHOP_TEST_DATA) + "/sysid/";

// The message of the InputError thrown by f (fails the test if none is thrown).
template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const seahop::InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected an InputError";
  return "";
}

using seahop::sysid::read_drop_log;
using seahop::sysid::read_manifest;

TEST(DropLog, ReadsRequiredColumnsAndIgnoresExtras) {
  const auto log = read_drop_log(kData + "good.csv");
  ASSERT_EQ(log.size(), 20u);
  EXPECT_DOUBLE_EQ(log.t[19], 0.019);
  EXPECT_DOUBLE_EQ(log.body_height[0], 0.45);
  EXPECT_DOUBLE_EQ(log.leg_compression[3], 0.0);
}

TEST(DropLog, MissingColumnNamesFileLineAndColumn) {
  const std::string m = error_of([] { read_drop_log(kData + "missing_column.csv"); });
  EXPECT_NE(m.find("missing_column.csv:1:"), std::string::npos) << m;
  EXPECT_NE(m.find("leg_compression"), std::string::npos) << m;
}

TEST(DropLog, NanIsRejectedWithItsLine) {
  const std::string m = error_of([] { read_drop_log(kData + "nan.csv"); });
  EXPECT_NE(m.find("nan.csv:7:"), std::string::npos) << m;
  EXPECT_NE(m.find("body_height"), std::string::npos) << m;
  EXPECT_NE(m.find("finite number"), std::string::npos) << m;
}

TEST(DropLog, DuplicateTimeIsRejected) {
  const std::string m = error_of([] { read_drop_log(kData + "duplicate_time.csv"); });
  EXPECT_NE(m.find("duplicate_time.csv:7:"), std::string::npos) << m;
  EXPECT_NE(m.find("duplicate time"), std::string::npos) << m;
}

TEST(DropLog, NonMonotonicTimeIsRejected) {
  const std::string m = error_of([] { read_drop_log(kData + "backwards_time.csv"); });
  EXPECT_NE(m.find("backwards_time.csv:8:"), std::string::npos) << m;
  EXPECT_NE(m.find("backwards"), std::string::npos) << m;
}

TEST(DropLog, TooFewSamplesIsRejected) {
  const std::string m = error_of([] { read_drop_log(kData + "too_few.csv"); });
  EXPECT_NE(m.find("too_few.csv:1:"), std::string::npos) << m;
  EXPECT_NE(m.find("at least " + std::to_string(seahop::sysid::kMinLogSamples)), std::string::npos) << m;
}

TEST(DropLog, ShortRowIsRejected) {
  const std::string m = error_of([] { read_drop_log(kData + "short_row.csv"); });
  EXPECT_NE(m.find("short_row.csv:5:"), std::string::npos) << m;
}

TEST(DropLog, MissingFileIsAnInputError) {
  const std::string m = error_of([] { read_drop_log(kData + "does_not_exist.csv"); });
  EXPECT_NE(m.find("does_not_exist.csv"), std::string::npos) << m;
}

TEST(Manifest, ReadsFlowStyleRelativeToTheManifest) {
  const auto logs = read_manifest(kData + "manifest_good.yaml");
  ASSERT_EQ(logs.size(), 1u);
  EXPECT_EQ(logs[0].file, "good.csv");
  EXPECT_EQ(logs[0].size(), 20u);
}

TEST(Manifest, UnknownFileNamesManifestLineAndFile) {
  const std::string m = error_of([] { read_manifest(kData + "manifest_unknown_file.yaml"); });
  EXPECT_NE(m.find("manifest_unknown_file.yaml:3:"), std::string::npos) << m;
  EXPECT_NE(m.find("drop_missing.csv"), std::string::npos) << m;
}

TEST(Manifest, NegativeAddedMassIsRejected) {
  const std::string m = error_of([] { read_manifest(kData + "manifest_negative_mass.yaml"); });
  EXPECT_NE(m.find("manifest_negative_mass.yaml:3:"), std::string::npos) << m;
  EXPECT_NE(m.find("added_mass"), std::string::npos) << m;
}

TEST(Manifest, MalformedYamlNamesTheLine) {
  const std::string m = error_of([] { read_manifest(kData + "manifest_malformed.yaml"); });
  EXPECT_NE(m.find("manifest_malformed.yaml:"), std::string::npos) << m;
  EXPECT_NE(m.find("malformed YAML"), std::string::npos) << m;
}

TEST(Manifest, ABadLogStopsTheWholeManifest) {
  // The fit never runs on a silently shortened list: the bad log's own file and line are reported.
  const std::string m = error_of([] { read_manifest(kData + "manifest_bad_log.yaml"); });
  EXPECT_NE(m.find("nan.csv:7:"), std::string::npos) << m;
}

TEST(Truth, NegativeMassNamesTheKey) {
  const std::string m = error_of([] { seahop::sysid::load_drop_truth(kData + "truth_negative_mass.yaml"); });
  EXPECT_NE(m.find("truth_negative_mass.yaml:3:"), std::string::npos) << m;
  EXPECT_NE(m.find("mass"), std::string::npos) << m;
}

TEST(DropLog, CsvRoundTrip) {
  seahop::sysid::DropLog log;
  for (int j = 0; j < 12; ++j) {
    log.t.push_back(j * 1e-3);
    log.body_height.push_back(0.4 + 1.5e-5 * j);
    log.leg_compression.push_back(-3e-5 * j);
  }
  const auto dir = std::filesystem::temp_directory_path() / "seahop_test_droplog";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "rt.csv").string();
  std::ofstream(path) << seahop::sysid::drop_log_csv(log);
  const auto back = read_drop_log(path);
  ASSERT_EQ(back.size(), log.size());
  for (size_t j = 0; j < log.size(); ++j) {
    EXPECT_NEAR(back.body_height[j], log.body_height[j], 1e-12);
    EXPECT_NEAR(back.leg_compression[j], log.leg_compression[j], 1e-12);
  }
  std::filesystem::remove_all(dir);
}

}  // namespace

// The manifest's column mapping and units: a log written by another tool (other headers, mm, ms) reads as
// the same log in SI units; bad mappings name the manifest line.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "seahop/base/errors.h"
#include "seahop/sysid/drop_log.h"

using namespace seahop;
using namespace seahop::sysid;

namespace {

std::string dir() {
  const std::string d = ::testing::TempDir() + "columns_" + std::to_string(::getpid());
  std::filesystem::create_directories(d);
  return d;
}

void write(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

}  // namespace

TEST(DropLogColumns, MappedNamesAndUnitsReadAsSi) {
  const std::string d = dir();
  std::string si = "t,body_height,leg_compression\n", other = "time,x_mm,extra,z_mm\n";
  for (int i = 0; i < 20; ++i) {
    const double t = 0.001 * i, z = 0.45 - 0.0001 * i * i, x = 0.0001 * i * i;
    char b[200];
    std::snprintf(b, sizeof b, "%.9g,%.9g,%.9g\n", t, z, x);
    si += b;
    std::snprintf(b, sizeof b, "%.9g,%.9g,7,%.9g\n", 1e3 * t, 1e3 * x, 1e3 * z);
    other += b;
  }
  write(d + "/si.csv", si);
  write(d + "/other.csv", other);
  write(d + "/si.yaml", "logs: [{file: si.csv, added_mass: 0}]\n");
  write(d + "/other.yaml",
        "columns: {t: time, body_height: z_mm, leg_compression: x_mm}\nunits: {t: ms, body_height: mm, leg_compression: mm}\n"
        "logs: [{file: other.csv, added_mass: 0}]\n");
  const auto a = read_manifest(d + "/si.yaml"), b = read_manifest(d + "/other.yaml");
  ASSERT_EQ(a[0].size(), b[0].size());
  for (size_t i = 0; i < a[0].size(); ++i) {
    EXPECT_NEAR(a[0].t[i], b[0].t[i], 1e-15);
    EXPECT_NEAR(a[0].body_height[i], b[0].body_height[i], 1e-15);
    EXPECT_NEAR(a[0].leg_compression[i], b[0].leg_compression[i], 1e-15);
  }
}

TEST(DropLogColumns, BadMappingsNameTheManifestLine) {
  const std::string d = dir();
  write(d + "/l.csv", "time,body_height,leg_compression\n0,0,0\n");
  auto message = [&](const std::string& yaml) {
    write(d + "/m.yaml", yaml);
    try {
      read_manifest(d + "/m.yaml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_NE(message("units: {body_height: inch}\nlogs: [{file: l.csv, added_mass: 0}]\n").find("m.yaml:1"), std::string::npos);
  EXPECT_NE(message("columns: {height: z}\nlogs: [{file: l.csv, added_mass: 0}]\n").find("unknown quantity 'height'"),
            std::string::npos);
  // Unmapped: the default header 't' is missing, and the message says how to map it.
  EXPECT_NE(message("logs: [{file: l.csv, added_mass: 0}]\n").find("columns: {t: time}"), std::string::npos);
}

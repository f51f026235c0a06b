// Bad and extreme input through the real binary: every command answers in seconds (a hang would hit the
// `timeout` below and fail), rejects what is outside the documented ranges with exit code 2 and a message
// naming the option, key or file, and never writes NaN, inf or null under status ok.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "app.h"
#include "cli_run.h"
#include "seahop/base/errors.h"

namespace {
namespace fs = std::filesystem;

std::string scratch(const std::string& name) {
  const std::string dir = ::testing::TempDir() + "hard_" + name + "_" + std::to_string(::getpid());
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

void write(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

// run_seahop under a wall-clock limit: exit code 124 means it hung.
CliResult run_limited(const std::string& args, int seconds = 60) {
  static int n = 0;
  const std::string base = ::testing::TempDir() + "hard_cli_" + std::to_string(::getpid()) + "_" + std::to_string(++n);
  const std::string cmd = "timeout " + std::to_string(seconds) + " " + std::string(SEAHOP_BIN) + " " + args + " >" +
                          base + ".out 2>" + base + ".err";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(base + ".out"), slurp(base + ".err")};
}

// Exit 2, one line on stderr that contains every `names` (the option, key or file and the range).
void expect_input_error(const std::string& args, std::initializer_list<std::string> names) {
  const CliResult r = run_limited(args);
  EXPECT_EQ(r.code, 2) << args << "\nstderr: " << r.err;
  for (const auto& n : names) EXPECT_NE(r.err.find(n), std::string::npos) << args << ": '" << n << "' not in: " << r.err;
  EXPECT_LE(std::count(r.err.begin(), r.err.end(), '\n'), 1) << args << ": " << r.err;
  EXPECT_FALSE(std::regex_search(r.err, std::regex("0x[0-9a-f]{6,}"))) << args << ": pointer in message: " << r.err;
}

// No NaN, inf or null anywhere in a text output (CSV or JSON).
void expect_finite_text(const std::string& text, const std::string& what) {
  static const std::regex bad(R"((^|[^A-Za-z_])(-?nan|-?inf|null)([^A-Za-z_]|$))", std::regex::icase);
  EXPECT_FALSE(std::regex_search(text, bad)) << what << " holds NaN/inf/null:\n" << text.substr(0, 2000);
}

std::string drop_log_text(double cell = 0.0, int bad_row = -1) {
  std::string s = "t,body_height,leg_compression\n";
  for (int j = 0; j < 400; ++j) {
    const double t = j * 1e-3, x = t > 0.1 ? 0.02 * (1 - std::cos(30 * (t - 0.1))) : 0.0;
    s += std::to_string(t) + ",0.45," + (j == bad_row ? std::to_string(cell) : std::to_string(x)) + "\n";
  }
  return s;
}

}  // namespace

// Finite extremes that used to spin the integrator on sincos(nan) are rejected before any simulation.
TEST(CliHardening, FiniteExtremesAreRangeErrors) {
  expect_input_error("apex --apex 1,1e308 --alpha-td 100 --json", {"--apex height", "1e+308", "(0, 20] m"});
  expect_input_error("apex --apex 1e308,0.7", {"--apex speed", "m/s"});
  expect_input_error("apex --set k=1e308", {"--set k=1e308", "N/m"});
  expect_input_error("apex --set M=1e-300", {"--set M=1e-300", "kg"});
  expect_input_error("apex --set g=1e308", {"--set g=1e308", "m/s^2"});
  expect_input_error("neutral --set k=1e308", {"--set k=1e308"});
  const std::string d = scratch("extremes");
  write(d + "/k.yaml", "k: 4.5e79\n");
  expect_input_error("apex --config " + d + "/k.yaml", {d + "/k.yaml:1", "key 'k'", "4.5e+79", "N/m"});
  expect_input_error("precompression --values 1e308 --grid 5x5 --out " + d + "/o", {"--values", "1e+308"});
  expect_input_error("deadbeat --target 1,1e308", {"--target height"});
  expect_input_error("run --random-terrain 0.03 --steps 5 --target 1,1e308 --out " + d + "/o", {"--target height"});
  EXPECT_FALSE(fs::exists(d + "/o"));
}

TEST(CliHardening, SysidLogCellsOutOfRangeNameFileLineColumn) {
  const std::string d = scratch("cells");
  for (double cell : {2147483648.0, 1e9, 1e6}) {
    write(d + "/drop_00.csv", drop_log_text(cell, 200));
    write(d + "/manifest.yaml", "logs:\n  - {file: drop_00.csv, added_mass: 0}\n");
    expect_input_error("sysid fit " + d + "/manifest.yaml --out " + d, {"drop_00.csv:202", "leg_compression", "[-1, 1] m"});
  }
  EXPECT_FALSE(fs::exists(d + "/fit.json"));
}

// Exceptions on the input path are exit 2 naming the file (formerly exit 1 from yaml-cpp or basic_filebuf).
TEST(CliHardening, InputPathExceptionsAreExit2NamingTheFile) {
  const std::string d = scratch("inputpath");
  const std::string complex = d + "/complex.yaml";
  write(complex, "? [a, b]\n: 1\n");
  expect_input_error("apex --config " + complex, {complex + ":1", "complex"});
  expect_input_error("sysid simulate --truth " + complex + " --out " + d + "/s", {complex + ":1"});
  expect_input_error("hopper-b limits --config " + complex, {complex + ":1"});
  expect_input_error("sysid fit " + complex, {complex + ":1"});
  expect_input_error("apex --config " + d, {d, "is a directory"});
  expect_input_error("sysid fit " + d, {d, "is a directory"});
  fs::create_symlink(d + "/loop_b.yaml", d + "/loop_a.yaml");
  fs::create_symlink(d + "/loop_a.yaml", d + "/loop_b.yaml");
  expect_input_error("sysid fit " + d + "/loop_a.yaml", {d + "/loop_a.yaml", "cannot open"});
  expect_input_error("apex --trajectory /tmp", {"--trajectory /tmp", "folder"});
  write(d + "/file", "x");
  expect_input_error("apex --trajectory " + d + "/file/x.csv", {"--trajectory", "does not exist"});
  expect_input_error("bogus", {"unknown command 'bogus'", "apex"});
}

// The library's dispatch (what the Python module calls) names an unknown command itself, like the binary.
TEST(CliHardening, RunCommandNamesAnUnknownCommandForEveryCaller) {
  const auto app = seahop::cli::make_app();
  seahop::cli::OutputSession session(false);
  try {
    seahop::cli::run_command(*app, {"bogus\x01", "--out", "x"}, session);
    FAIL() << "an unknown command ran";
  } catch (const seahop::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("unknown command 'bogus\\x01'"), std::string::npos) << what;
    EXPECT_NE(what.find("apex"), std::string::npos) << what;
    EXPECT_NE(what.find("hopper-b"), std::string::npos) << what;
  }
  // A known command passes the check and reaches CLI11 (here: its help).
  EXPECT_THROW(seahop::cli::run_command(*seahop::cli::make_app(), {"apex", "--help"}, session), CLI::CallForHelp);
}

TEST(CliHardening, HopperBNeverWritesNonFiniteUnderOk) {
  const std::string d = scratch("hopperb");
  // 80 kg on the frame compresses the spring past its travel: a named status and no -inf rows.
  CliResult r = run_limited("hopper-b bode --added-mass 80 --out " + d + "/bode");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto bode = nlohmann::json::parse(slurp(d + "/bode/bode.json"));
  EXPECT_EQ(bode["status"], "cannot_stand");
  expect_finite_text(slurp(d + "/bode/bode.csv"), "bode.csv");
  expect_finite_text(bode.dump(), "bode.json");
  r = run_limited("hopper-b bode --out " + d + "/bode_ok");
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(slurp(d + "/bode_ok/bode.json"))["status"], "ok");
  expect_finite_text(slurp(d + "/bode_ok/bode.csv"), "bode.csv");
  expect_input_error("hopper-b bode --f-max inf", {"--f-max", "Hz"});
  expect_input_error("hopper-b bode --f-max 1e308", {"--f-max", "1e+06"});
  expect_input_error("hopper-b bode --f-min 1e-308", {"--f-min"});
  expect_input_error("hopper-b bode --points 100000000", {"--points", "100000"});
  for (const char* key : {"F_k", "J_m", "k"})
    expect_input_error(std::string("hopper-b step --set ") + key + "=1e308", {std::string("--set ") + key + "=1e308"});
  expect_input_error("hopper-b step --added-mass 1e308", {"--added-mass", "kg"});
  expect_input_error("hopper-b step --total-time 1e308", {"--total-time"});
  expect_input_error("hopper-b step --total-time 1e4", {"--total-time", "60"});
  expect_input_error("hopper-b limits --added-mass 1e308", {"--added-mass"});
  // The largest friction the range allows still gives finite samples (or a named status).
  r = run_limited("hopper-b step --set F_k=1e5 --total-time 0.2 --out " + d + "/step");
  ASSERT_EQ(r.code, 0) << r.err;
  expect_finite_text(slurp(d + "/step/step.csv"), "step.csv");
  expect_finite_text(slurp(d + "/step/step.json"), "step.json");
  r = run_limited("hopper-b limits --added-mass 1e4");
  ASSERT_EQ(r.code, 0) << r.err;
  expect_finite_text(r.out, "limits");
}

TEST(CliHardening, NoNullUnderStatusOk) {
  expect_input_error("apex --set v_max=1e308 --motion ramp --amp 0.05 --json", {"--set v_max=1e308"});
  CliResult r = run_limited("apex --set v_max=100 --motion ramp --amp 0.05 --json");
  ASSERT_EQ(r.code, 0) << r.err;
  expect_finite_text(r.out, "apex --set v_max=100");
  const std::string d = scratch("nonull");
  expect_input_error("reach --grid 5x5 --t0-range 0,1e308 --out " + d + "/r", {"--t0-range", "[0, 100] s"});
  expect_input_error("deadbeat --dh-range -1e308,1e308", {"--dh-range", "[-5, 5] m"});
  expect_input_error("design spring --sprung-mass 6 --hop 0.25 --deflection 1e-300", {"--deflection"});
  write(d + "/huge.json", "{\"vertices\": [[0, 0], [1e200, 0], [1e200, 1e200]]}");
  write(d + "/sq.json", "{\"vertices\": [[0, 0], [1, 0], [1, 1], [0, 1]]}");
  expect_input_error("region compare " + d + "/sq.json " + d + "/huge.json", {d + "/huge.json", "vertices[1]"});
  write(d + "/empty.json", "{\"vertices\": []}");
  r = run_limited("region compare " + d + "/sq.json " + d + "/empty.json");  // a named status, not "ok"
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(nlohmann::json::parse(r.out)["status"], "b_empty");
  r = run_limited("region compare " + d + "/sq.json " + d + "/sq.json");
  ASSERT_EQ(r.code, 0) << r.err;
  expect_finite_text(r.out, "region compare");
}

TEST(CliHardening, NonsenseOptionValuesRejected) {
  const std::string d = scratch("nonsense");
  expect_input_error("symmetry --vmax nan --out " + d + "/s", {"--vmax", "m/s"});
  const CliResult sim = run_limited("sysid simulate --drops 2 --out " + d + "/logs");
  ASSERT_EQ(sim.code, 0) << sim.err;
  const std::string m = d + "/logs/manifest.yaml";
  for (const char* opt : {"--noise nan", "--noise inf", "--noise 1e308", "--quantization inf", "--huber nan",
                          "--huber 1e-300", "--nominal-mass nan", "--nominal-mass 0", "--nominal-mass inf",
                          "--nominal-mass -1"})
    expect_input_error("sysid fit " + m + " " + opt + " --out " + d, {std::string(opt).substr(0, std::string(opt).find(' '))});
  expect_input_error("sysid simulate --added-masses 1e308 --out " + d + "/x", {"--added-masses", "kg"});
  expect_input_error("sysid simulate --noise 1e308 --out " + d + "/x", {"--noise"});
  expect_input_error("sysid simulate --drops 1000000 --out " + d + "/x", {"--drops", "2000"});
  EXPECT_FALSE(fs::exists(d + "/x"));
  EXPECT_FALSE(fs::exists(d + "/fit.json"));
}

TEST(CliHardening, SameLogTwiceIsAnError) {
  const std::string d = scratch("twice");
  ASSERT_EQ(run_limited("sysid simulate --drops 2 --added-masses 0 --out " + d).code, 0);
  write(d + "/twice.yaml", "logs:\n  - {file: drop_00.csv, added_mass: 0}\n  - {file: ./drop_00.csv, added_mass: 1.5}\n");
  expect_input_error("sysid fit " + d + "/twice.yaml --out " + d, {d + "/twice.yaml:3", "listed twice"});
}

TEST(CliHardening, ReachRegionIsByteIdenticalForAnyThreadCount) {
  const std::string d = scratch("threads");
  for (const char* t : {"1", "2"}) {
    const CliResult r = run_limited(std::string("reach --grid 41x41 --threads ") + t + " --out " + d + "/t" + t, 300);
    ASSERT_EQ(r.code, 0) << r.err;
  }
  // Everything but the provenance line that records the command itself (it names --threads).
  auto body = [](const std::string& path) {
    nlohmann::json j = nlohmann::json::parse(slurp(path));
    j.erase("command_line");
    return j.dump(1);
  };
  const std::string a = body(d + "/t1/region.json"), b = body(d + "/t2/region.json");
  ASSERT_GT(a.size(), 100u);
  EXPECT_TRUE(a == b) << "region.json differs between --threads 1 and --threads 2";
}

TEST(CliHardening, StrictYamlAndBom) {
  const std::string d = scratch("yaml");
  write(d + "/dup.yaml", "k: 2000\nM: 7\nk: 3000\n");
  expect_input_error("apex --config " + d + "/dup.yaml", {d + "/dup.yaml:3", "'k' appears twice"});
  write(d + "/presets.yaml", "preset: new\npreset: initial\n");
  expect_input_error("apex --config " + d + "/presets.yaml", {d + "/presets.yaml:2", "'preset' appears twice"});
  write(d + "/docs.yaml", "k: 2000\n---\nk: 3000\n");
  expect_input_error("apex --config " + d + "/docs.yaml", {d + "/docs.yaml", "second YAML document"});
  ASSERT_EQ(run_limited("sysid simulate --drops 1 --added-masses 0 --out " + d).code, 0);
  write(d + "/m.yaml", "logs:\n  - {file: drop_00.csv, added_mass: 0, added_mass: 1}\n");
  expect_input_error("sysid fit " + d + "/m.yaml --out " + d, {d + "/m.yaml:2", "appears twice"});
  // A UTF-8 byte-order mark is accepted alike in YAML and in CSV.
  write(d + "/bom.yaml", "\xEF\xBB\xBFk: 2100\n");
  CliResult r = run_limited("apex --config " + d + "/bom.yaml --json");
  EXPECT_EQ(r.code, 0) << r.err;
  write(d + "/bom.csv", "\xEF\xBB\xBFheight_m\n0\n0.01\n0\n");
  r = run_limited("run --terrain " + d + "/bom.csv --steps 3 --out " + d + "/run");
  EXPECT_EQ(r.code, 0) << r.err;
  // Grids are whole numbers; a trailing comma is not a number list.
  expect_input_error("reach --grid 1e3x1e3 --out " + d + "/r", {"--grid", "whole number"});
  expect_input_error("apex --apex 1,0.7,", {"--apex", "trailing comma"});
}

TEST(CliHardening, MessagesEscapeControlBytesAndShortenValues) {
  CliResult r = run_limited("apex --set $'k=1\\x01\\x1b[31m'");
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.err.find('\x1b'), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("\\x1b"), std::string::npos) << r.err;
  const std::string d = scratch("long");
  write(d + "/long.csv", "height_m\n" + std::string(100000, '7') + "x\n");
  r = run_limited("run --terrain " + d + "/long.csv --steps 3 --out " + d + "/run");
  EXPECT_EQ(r.code, 2);
  EXPECT_LT(r.err.size(), 600u) << "a 100 kB value must be shortened";
  EXPECT_NE(r.err.find(d + "/long.csv:2"), std::string::npos) << r.err;
}

TEST(CliHardening, WorkSizesCappedBeforeAnyWork) {
  const std::string d = scratch("caps");
  expect_input_error("reach --grid 1000x1000 --out " + d + "/r", {"--grid 1000x1000", "10400 MB", "100000"});
  expect_input_error("precompression --grid 1000x1000 --out " + d + "/p", {"--grid", "100000"});
  expect_input_error("symmetry --grid 2000x2000 --out " + d + "/s", {"--grid"});
  expect_input_error("hopper-b step --total-time 1e4", {"--total-time"});
  expect_input_error("sysid simulate --drops 1000 --duration 500 --out " + d + "/x", {"samples"});
  EXPECT_FALSE(fs::exists(d + "/r"));
}

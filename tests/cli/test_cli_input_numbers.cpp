// Numbers on the command line: every count and seed through one parser (decimal digits, in range, the range
// in the message), tolerances with a lower end, subnormals named, values in messages with enough digits, and
// nothing non-finite written for a value that is accepted.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "cli_run.h"
#include "cli_checks.h"

namespace {
namespace fs = std::filesystem;

int csv_rows(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  int n = -1;  // the header
  while (std::getline(in, line)) n += !line.empty();
  return n;
}

}  // namespace

// -1 became 18446744073709551615, 99999999999999999999 was clamped to it, '' became 0.
TEST(CliInputNumbers, SeedsAreWholeNumbersOf64Bits) {
  const std::string d = fresh_dir("seeds");
  const std::string range = "expected a whole number in [0, 18446744073709551615]";
  for (const std::string bad : {"-1", "99999999999999999999", "18446744073709551616", "''", "1e3", "0x10", "' 7'"}) {
    expect_rejected("run --random-terrain 0.03 --steps 2 --seed " + bad + " --out " + d + "/o", {"--seed", range});
    expect_rejected("sysid simulate --drops 1 --added-masses 0 --duration 1.2 --seed " + bad + " --out " + d + "/o",
                    {"--seed", range});
  }
  EXPECT_FALSE(fs::exists(d + "/o"));
  // The largest seed is a seed, and run.json gives it back exactly.
  const CliResult r = run_bounded("run --random-terrain 0.03 --steps 2 --seed 18446744073709551615 --out " + d + "/max");
  ASSERT_EQ(r.code, 0) << r.err;
  const auto j = nlohmann::json::parse(slurp(d + "/max/run.json"));
  EXPECT_EQ(j["terrain"]["seed"].get<std::uint64_t>(), 18446744073709551615ull);
}

// CLI11 reads "0x10" as 16 and "010" as 8; seahop's counts are decimal digits.
TEST(CliInputNumbers, CountsAreDecimalDigitsInTheirRange) {
  const std::string d = fresh_dir("counts");
  expect_rejected("deadbeat --dh-count 0x10", {"--dh-count", "'0x10'", "[0, 2001]"});
  expect_rejected("deadbeat --dh-count ''", {"--dh-count", "''", "[0, 2001]"});
  expect_rejected("deadbeat --dh-count 2002", {"--dh-count", "'2002'", "[0, 2001]"});
  expect_rejected("sysid simulate --drops 0x2 --out " + d + "/o", {"--drops", "[1, 2000]"});
  expect_rejected("sysid simulate --drops 2001 --out " + d + "/o", {"--drops", "[1, 2000]"});
  expect_rejected("sysid fit x.yaml --max-iterations 1e3 --out " + d + "/o", {"--max-iterations", "[1, 100000]"});
  expect_rejected("reach --threads 0x2 --out " + d + "/o", {"--threads", "'0x2'", "[0, 256]"});
  expect_rejected("precompression --threads -1 --out " + d + "/o", {"--threads", "[0, 256]"});
  expect_rejected("deadbeat --motion ocp --threads -1", {"--threads", "[0, 256]"});
  expect_rejected("sweep x.yaml --threads 0x4 --out " + d + "/o", {"--threads", "[0, 1024]"});
  expect_rejected("hopper-b bode --points 0x10 --out " + d + "/o", {"--points", "[2, 100000]"});
  expect_rejected("reach --method ocp --points 0x10 --out " + d + "/o", {"--points", "[3, 4096]"});
  expect_rejected("reach --method ocp --intervals '' --out " + d + "/o", {"--intervals", "[4, 1000]"});
  expect_rejected("reach --method ocp --refine-budget 1.5 --out " + d + "/o", {"--refine-budget", "[0, 100000]"});
  expect_rejected("run --random-terrain 0.03 --steps 0x10 --out " + d + "/o", {"--steps", "[1, 1000000]"});
  expect_rejected("run --random-terrain 0.03 --steps 100001 --out " + d + "/o", {"--steps = 100001", "[1, 100000]"});
  // The docs call "1e3x1e3" an error; the compare grid took it as 1000 x 1000.
  expect_rejected("reach --method ocp --compare-grid 1e3x1e3 --out " + d + "/o", {"--compare-grid N_T0 '1e3'", "[1, 1000000]"});
  expect_rejected("reach --method ocp --compare-grid 2000x2000 --out " + d + "/o", {"--compare-grid '2000x2000'", "4000000 nodes"});
  expect_rejected("symmetry --grid 0x10 --out " + d + "/o", {"--grid N = 0", "[1, 2000]"});  // N = 0 by M = 10
  expect_rejected("symmetry --grid 5x5e1 --out " + d + "/o", {"--grid M '5e1'", "[1, 2000]"});
  EXPECT_FALSE(fs::exists(d + "/o"));
}

// Leading zeros are decimal: --points 010 is ten frequencies (CLI11 alone would make it octal 8).
TEST(CliInputNumbers, LeadingZerosAreDecimal) {
  const std::string d = fresh_dir("leading_zero");
  const CliResult r = run_bounded("hopper-b bode --points 010 --out " + d);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_EQ(csv_rows(d + "/bode.csv"), 10);
}

// Below what the solvers resolve a tolerance is never met and the command ran past 60 s: each tolerance has
// a lower end, and a subnormal is named as one.
TEST(CliInputNumbers, TolerancesHaveALowerEnd) {
  const std::string d = fresh_dir("tols");
  expect_rejected("reach --method ocp --tol 1e-320 --out " + d + "/o", {"--tol", "'1e-320'", "[1e-08, 1) m, m/s", "subnormal"});
  expect_rejected("reach --method ocp --tol 1e-9 --out " + d + "/o", {"--tol", "'1e-9'", "[1e-08, 1)"});
  expect_rejected("reach --method ocp --arc-tol 0 --out " + d + "/o", {"--arc-tol", "[1e-08, 1)"});
  expect_rejected("deadbeat --tol 1e-13", {"--tol", "[1e-12, 0.01) m/s, m"});
  expect_rejected("deadbeat --bisect-tol 0", {"--bisect-tol", "[1e-09, 0.1) m"});
  expect_rejected("deadbeat --search-limit 0", {"--search-limit", "(0, 5] m"});
  expect_rejected("apex --rtol 1e-300", {"--rtol", "[1e-14, 0.01)"});
  expect_rejected("sweep x.yaml --worker-timeout 1e308 --out " + d + "/o", {"--worker-timeout", "(0, 1e+06] s"});
  EXPECT_FALSE(fs::exists(d + "/o"));
}

// --quantization 1e-320 wrote inf in every data cell under exit 0.
TEST(CliInputNumbers, ASubnormalQuantizationIsRefusedAndNothingIsWritten) {
  const std::string d = fresh_dir("quant");
  expect_rejected("sysid simulate --drops 1 --added-masses 0 --duration 1.2 --rate 200 --quantization 1e-320 --out " + d + "/o",
                  {"--quantization", "'1e-320'", "[0, 0.01] m", "subnormal"});
  EXPECT_FALSE(fs::exists(d + "/o"));
  expect_rejected("sysid fit x.yaml --quantization 1e-320 --out " + d + "/o", {"--quantization", "subnormal"});
  expect_rejected("apex --set k=1e-320", {"--set k=1e-320", "subnormal"});
  // The smallest resolution that is accepted writes finite, quantised readings.
  const CliResult r = run_bounded("sysid simulate --drops 1 --added-masses 0 --duration 1.2 --rate 200 --quantization 1e-300 --out " + d + "/ok");
  ASSERT_EQ(r.code, 0) << r.err;
  expect_all_finite(slurp(d + "/ok/drop_00.csv"), "drop_00.csv");
  expect_all_finite(slurp(d + "/ok/truth.json"), "truth.json");
}

// The documented range of --duration is what is checked, and the message shows the value.
TEST(CliInputNumbers, SysidDurationRangeIsTheCheckedOne) {
  const std::string d = fresh_dir("duration");
  for (const char* v : {"0.8", "1", "600.5", "''"})
    expect_rejected("sysid simulate --duration " + std::string(v) + " --out " + d + "/o", {"--duration", "(1, 600] s"});
  expect_rejected("sysid simulate --duration 0.8 --out " + d + "/o", {"'0.8'"});
  EXPECT_FALSE(fs::exists(d + "/o"));
  EXPECT_EQ(run_bounded("sysid simulate --drops 1 --added-masses 0 --duration 1.05 --rate 100 --out " + d + "/ok").code, 0);
}

// Values in messages: '' is no "0.000000", 1e308 no 309 digits, -1000001 not the "-1e+06" it lies outside of.
TEST(CliInputNumbers, MessagesShowTheValueThatWasGiven) {
  const std::string d = fresh_dir("message_values");
  expect_rejected("hopper-b limits --pitch ''", {"--pitch", "'': expected a finite number"});
  expect_rejected("viability --energy nan --out " + d + "/o", {"--energy", "'nan': expected a finite number"});
  expect_rejected("viability --energy '' --out " + d + "/o", {"--energy", "'': expected a finite number"});
  CliResult r = run_bounded("hopper-b limits --pitch 1e308");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("--pitch 1e+308: expected the ball-screw lead in m/rev, 0.002 or 0.005"), std::string::npos) << r.err;
  EXPECT_LT(r.err.size(), 120u) << r.err;
  r = run_bounded("hopper-b limits --pitch 3");
  EXPECT_NE(r.err.find("--pitch 3: expected the ball-screw lead in m/rev"), std::string::npos) << r.err;
  const std::string a = write_file(d + "/a.json", R"({"vertices": [[0, 0], [-1000001, 0], [0, 1]]})");
  const std::string b = write_file(d + "/b.json", R"({"vertices": [[0, 0], [1, 0], [0, 1]]})");
  expect_rejected("region compare " + a + " " + b, {a, "coordinate -1000001: expected values in [-1e+06, 1e+06]"});
  expect_rejected("apex --motion accel --amp 0.3", {"--amp 0.3: outside the actuator travel"});
  expect_rejected("design spring --sprung-mass 6 --deflection 0.25 --rate 1", {"--rate 1 cannot even hold"});
}

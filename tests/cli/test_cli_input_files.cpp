// Input files that are no regular files, too large, or repeat a key: every command that reads one answers at
// once with exit 2 and a message naming the file (and line and key), and writes nothing.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "cli_run.h"
#include "cli_checks.h"

namespace fs = std::filesystem;

// Each of these blocked forever in open() or read() on a FIFO nobody writes to; run_bounded turns a hang
// into exit 124, which fails the check.
TEST(CliInputFiles, EveryReaderRefusesAFifoAtOnce) {
  const std::string d = fresh_dir("fifo");
  const std::string fifo = d + "/pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string expected = fifo + ": cannot open";
  const std::string kind = "is a FIFO (expected a regular file)";
  for (const std::string& args :
       {"apex --config " + fifo, "hopper-b step --config " + fifo + " --out " + d + "/o",
        "sysid simulate --truth " + fifo + " --out " + d + "/o", "sysid fit " + fifo + " --out " + d + "/o",
        "sweep " + fifo + " --out " + d + "/o", "region compare " + fifo + " " + fifo,
        "run --terrain " + fifo + " --out " + d + "/o", "run --policy " + fifo + " --out " + d + "/o"})
    expect_rejected(args, {expected, kind});
  EXPECT_FALSE(fs::exists(d + "/o"));
}

// `sweep /` used to end in exit 1 and "basic_filebuf::underflow error reading the file: Is a directory".
TEST(CliInputFiles, FoldersAndFailingReadsNameTheFile) {
  expect_rejected("sweep / --dry-run", {"/: cannot open sweep spec: is a directory (expected a regular file)"});
  expect_rejected("sweep /tmp --out /tmp/never", {"/tmp: cannot open sweep spec: is a directory"});
  // A regular file whose read fails (EIO) was taken as an empty config, and apex ran with exit 0.
  expect_rejected("apex --config /proc/self/mem", {"/proc/self/mem: cannot open YAML file: read error"});
  expect_rejected("apex --config /dev/zero", {"/dev/zero: cannot open YAML file: is a character device"});
}

// A manifest's log that is a folder or a FIFO says so; "no such file" is kept for a path that is missing.
TEST(CliInputFiles, AManifestLogThatIsNoFileSaysWhatItIs) {
  const std::string d = fresh_dir("manifest_logs");
  fs::create_directories(d + "/drop_00.csv");
  ASSERT_EQ(::mkfifo((d + "/drop_01.csv").c_str(), 0600), 0);
  write_file(d + "/dir.yaml", "logs:\n  - {file: drop_00.csv, added_mass: 0}\n");
  write_file(d + "/fifo.yaml", "logs:\n  - {file: drop_01.csv, added_mass: 0}\n");
  write_file(d + "/none.yaml", "logs:\n  - {file: drop_02.csv, added_mass: 0}\n");
  expect_rejected("sysid fit " + d + "/dir.yaml --out " + d + "/o",
                  {d + "/dir.yaml:2", "log 'drop_00.csv'", "is a directory (expected a regular file)"});
  expect_rejected("sysid fit " + d + "/fifo.yaml --out " + d + "/o",
                  {d + "/fifo.yaml:2", "log 'drop_01.csv'", "is a FIFO (expected a regular file)"});
  expect_rejected("sysid fit " + d + "/none.yaml --out " + d + "/o", {d + "/none.yaml:2", "drop_02.csv: no such file"});
  EXPECT_FALSE(fs::exists(d + "/o"));
}

// A 62 MiB config of 5.5 million keys ran past 60 s: the size is refused before reading, and a file under
// the size limit stops being read at its 200000th node (the message names that line).
TEST(CliInputFiles, OversizedYamlIsRefusedBySizeOrNodeCount) {
  const std::string d = fresh_dir("big_yaml");
  const std::string big = d + "/big.yaml";
  std::ofstream(big).close();
  fs::resize_file(big, (62u << 20));  // sparse: 62 MiB of zero bytes
  expect_rejected("apex --config " + big, {big + ": cannot open YAML file: larger than 16 MiB"});
  const std::string many = d + "/many.yaml";
  {
    std::ofstream out(many);
    for (int i = 1; i <= 300000; ++i) out << "k" << i << ": 1\n";
  }
  expect_rejected("apex --config " + many, {many + ":100000: more than 200000 YAML nodes"});
  expect_rejected("sysid simulate --truth " + many + " --out " + d + "/o", {many + ":100000: more than 200000"});
  expect_rejected("sweep " + many + " --out " + d + "/o", {many + ":100000: more than 200000"});
  expect_rejected("sysid fit " + many + " --out " + d + "/o", {many + ":100000: more than 200000"});
  EXPECT_FALSE(fs::exists(d + "/o"));
}

// docs/input_ranges.md promises each key once. yaml-cpp keeps both entries and a lookup finds the first: the
// header said k = 1000 while the designs ran 2000 and 3000.
TEST(CliInputFiles, ASweepSpecRepeatingAKeyAtAnyLevelIsRefused) {
  const std::string d = fresh_dir("sweep_dup");
  struct Case {
    const char* what;
    const char* yaml;
    const char* expect;  // after "FILE"
  };
  const Case cases[] = {
      {"vary key", "vary: {k: [1000], k: [2000, 3000]}\nmetrics: [neutral_alpha_td]\n", ":1: key 'k' appears twice"},
      {"metrics", "vary: {k: [1000]}\nmetrics: [neutral_alpha_td]\nmetrics: [passive_bottoms_out]\n",
       ":3: key 'metrics' appears twice"},
      {"preset", "preset: new\nvary: {k: [1000]}\nmetrics: [neutral_alpha_td]\npreset: initial\n",
       ":4: key 'preset' appears twice"},
      {"set key", "set:\n  M: 7\n  M: 8\nvary: {k: [1000]}\nmetrics: [neutral_alpha_td]\n", ":3: key 'M' appears twice"},
      {"option", "vary: {k: [1000]}\nmetrics: [family_area]\noptions:\n  family_area:\n    grid: 5x5\n    grid: 7x7\n",
       ":6: key 'grid' appears twice"},
      {"options metric", "vary: {k: [1000]}\nmetrics: [family_area]\noptions:\n  family_area: {grid: 5x5}\n  family_area: {grid: 7x7}\n",
       ":5: key 'family_area' appears twice"},
      {"steps", "vary:\n  k: {from: 1000, to: 2000, steps: 2,\n      steps: 3}\nmetrics: [neutral_alpha_td]\n",
       ":3: key 'steps' appears twice"},
  };
  int i = 0;
  for (const Case& c : cases) {
    const std::string spec = write_file(d + "/dup" + std::to_string(++i) + ".yaml", c.yaml);
    const std::string out = d + "/out" + std::to_string(i);
    SCOPED_TRACE(c.what);
    expect_rejected("sweep " + spec + " --out " + out, {spec + c.expect, "(expected each key once)"});
    EXPECT_FALSE(fs::exists(out));
  }
}

// The same rule for every other YAML file: a config, a truth and a manifest.
TEST(CliInputFiles, EveryYamlFileRefusesARepeatedKey) {
  const std::string d = fresh_dir("yaml_dup");
  const std::string config = write_file(d + "/config.yaml", "k: 1500\nM: 7\nk: 2500\n");
  expect_rejected("apex --config " + config, {config + ":3: key 'k' appears twice"});
  expect_rejected("hopper-b limits --config " + write_file(d + "/hb.yaml", "k: 900\nk: 1000\n"),
                  {d + "/hb.yaml:2: key 'k' appears twice"});
  expect_rejected("sysid simulate --truth " + write_file(d + "/truth.yaml", "k: 900\nM: 8\nk: 1000\n") + " --out " + d + "/o",
                  {d + "/truth.yaml:3: key 'k' appears twice"});
  expect_rejected("sysid fit " + write_file(d + "/m.yaml", "logs:\n  - {file: a.csv, added_mass: 0, added_mass: 1}\n") +
                      " --out " + d + "/o",
                  {d + "/m.yaml:2: key 'added_mass' appears twice"});
  EXPECT_FALSE(fs::exists(d + "/o"));
}

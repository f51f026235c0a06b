// The one reader of input files: regular files only (a FIFO would block the command forever, a device never
// ends), a size limit before and while reading, and a read that fails is an error rather than an empty file.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "seahop/base/errors.h"
#include "seahop/base/input_file.h"

using namespace seahop;

namespace {

std::string scratch(const std::string& name) {
  const std::string d = ::testing::TempDir() + "base_" + name + "_" + std::to_string(::getpid());
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

// The InputError message of read_input_file(path), or "" when it reads the file.
std::string read_error(const std::string& path, std::size_t max_bytes = limits::kMaxInputBytes) {
  try {
    read_input_file(path, "config", max_bytes);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

// A FIFO is refused without opening it for a blocking read: were it opened, this test would wait forever for
// a writer that never comes (ctest's timeout would fail it).
TEST(InputFile, AFifoIsRefusedWithoutWaitingForAWriter) {
  const std::string fifo = scratch("fifo") + "/pipe.yaml";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_EQ(read_error(fifo), fifo + ": cannot open config: is a FIFO (expected a regular file)");
  EXPECT_EQ(input_file_problem(fifo), "is a FIFO (expected a regular file)");
}

TEST(InputFile, DirectoriesDevicesAndMissingFilesAreNamed) {
  const std::string d = scratch("kinds");
  EXPECT_EQ(read_error(d), d + ": cannot open config: is a directory (expected a regular file)");
  EXPECT_EQ(read_error("/dev/null"), "/dev/null: cannot open config: is a character device (expected a regular file)");
  EXPECT_EQ(read_error(d + "/none.yaml"), d + "/none.yaml: cannot open config: no such file");
  EXPECT_EQ(input_file_problem(d + "/none.yaml"), "no such file");
  std::ofstream(d + "/ok.yaml") << "k: 1\n";
  EXPECT_EQ(input_file_problem(d + "/ok.yaml"), "");
}

// /proc/self/mem is a regular file of size 0 whose read fails (EIO at offset 0): an error naming the file,
// not an empty config.
TEST(InputFile, AReadThatFailsIsAnErrorNotAnEmptyFile) {
  const std::string m = read_error("/proc/self/mem");
  EXPECT_EQ(m.rfind("/proc/self/mem: cannot open config: read error: ", 0), 0u) << m;
}

// Files under /proc report size 0 yet have content: the reader reads to the end, not st_size bytes.
TEST(InputFile, FilesOfUnknownSizeAreReadToTheEnd) {
  const std::string status = read_input_file("/proc/self/status", "status");
  EXPECT_NE(status.find("Name:"), std::string::npos) << status.substr(0, 200);
}

TEST(InputFile, TheSizeLimitIsExactAndNamed) {
  const std::string d = scratch("size");
  std::ofstream(d + "/ten.yaml") << "k: 123456\n";  // 10 bytes
  EXPECT_EQ(read_input_file(d + "/ten.yaml", "config", 10), "k: 123456\n");
  EXPECT_EQ(read_error(d + "/ten.yaml", 9), d + "/ten.yaml: cannot open config: larger than 9 bytes");
  // A sparse file of 16 MiB + 1 byte is refused from its size alone (nothing of it is read).
  const std::string big = d + "/big.yaml";
  std::ofstream(big).close();
  std::filesystem::resize_file(big, limits::kMaxYamlBytes + 1);
  EXPECT_EQ(read_error(big, limits::kMaxYamlBytes), big + ": cannot open config: larger than 16 MiB");
}

TEST(InputFile, ASymlinkLoopIsNamed) {
  const std::string d = scratch("loop");
  std::filesystem::create_symlink(d + "/b", d + "/a");
  std::filesystem::create_symlink(d + "/a", d + "/b");
  const std::string m = read_error(d + "/a");
  EXPECT_EQ(m.rfind(d + "/a: cannot open config: ", 0), 0u) << m;
  EXPECT_EQ(m.find("no such file"), std::string::npos) << m;
}

TEST(InputFile, AByteOrderMarkIsSkipped) {
  const std::string d = scratch("bom");
  std::ofstream(d + "/bom.yaml") << "\xEF\xBB\xBFk: 1500\n";
  EXPECT_EQ(read_input_file(d + "/bom.yaml", "config"), "k: 1500\n");
}

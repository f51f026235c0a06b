// Drop-test manifest YAML (sysid/drop_log.h). The manifest sits in a scratch folder that holds one valid
// log, drop_00.csv, so entries naming it reach the log reader and the duplicate check, and two paths that
// are no logs: pipe.csv, a FIFO (an entry naming it must be refused, not block the target until -timeout),
// and folder.csv, a folder.
#include <cstdio>
#include <fstream>
#include <string>

#include <sys/stat.h>
#include <unistd.h>

#include "fuzz_common.h"
#include "seahop/sysid/drop_log.h"

namespace {
std::string scratch_manifest() {
  static const std::string path = [] {
    const std::string dir = "/tmp/seahop_fuzz_manifest_" + std::to_string(::getpid());
    ::mkdir(dir.c_str(), 0700);
    std::ofstream log(dir + "/drop_00.csv");
    log << "t,body_height,leg_compression\n";
    for (int j = 0; j < 20; ++j) log << j * 0.001 << ",0.45," << (j > 5 ? 0.001 * (j - 5) : 0.0) << "\n";
    ::mkfifo((dir + "/pipe.csv").c_str(), 0600);
    ::mkdir((dir + "/folder.csv").c_str(), 0700);
    return dir + "/manifest.yaml";
  }();
  return path;
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return fuzz_one(data, size, [](const std::string& text) {
    for (const auto& log : seahop::sysid::parse_manifest(text, scratch_manifest()))
      if (!(log.added_mass >= 0) || log.size() < seahop::sysid::kMinLogSamples) __builtin_trap();
  });
}

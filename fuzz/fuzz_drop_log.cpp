// Drop-test log CSV (sysid/drop_log.h).
#include <cmath>

#include "fuzz_common.h"
#include "seahop/sysid/drop_log.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return fuzz_one(data, size, [](const std::string& text) {
    const seahop::sysid::DropLog log = seahop::sysid::parse_drop_log(text, "fuzz.csv");
    for (size_t j = 0; j < log.size(); ++j)  // what the reader accepts is finite and in time order
      if (!std::isfinite(log.body_height[j]) || !std::isfinite(log.leg_compression[j]) || (j && !(log.t[j] > log.t[j - 1])))
        __builtin_trap();
  });
}

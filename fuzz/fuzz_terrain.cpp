// Foothold-height CSV (reach/terrain.h).
#include <cmath>

#include "fuzz_common.h"
#include "seahop/deadbeat/terrain.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return fuzz_one(data, size, [](const std::string& text) {
    for (double h : seahop::parse_terrain_csv(text, "fuzz.csv"))
      if (!std::isfinite(h)) __builtin_trap();
  });
}

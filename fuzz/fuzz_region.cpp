// Region JSON in its three layouts (reach/region_io.h), then what `region compare` does with it.
#include <cmath>

#include <nlohmann/json.hpp>

#include "fuzz_common.h"
#include "seahop/region/region_io.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return fuzz_one(data, size, [](const std::string& text) {
    const seahop::Region r = seahop::parse_region_text(text, "fuzz.json");
    if (!std::isfinite(r.area())) __builtin_trap();
    if (!r.empty()) {
      const seahop::RegionComparison c = seahop::compare_regions(r, r);
      if (!std::isfinite(c.intersection_area)) __builtin_trap();
    }
    (void)seahop::to_json(r).dump();
  });
}

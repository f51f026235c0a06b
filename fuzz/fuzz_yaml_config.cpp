// Parameter config YAML (models/config.h), applied to the SLIP and the Hopper B parameter tables.
#include "fuzz_common.h"
#include "seahop/models/config.h"
#include "seahop/models/hopper_b/params.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  return fuzz_one(data, size, [](const std::string& text) {
    try {
      const seahop::Params p = seahop::parse_config(text, "fuzz.yaml", seahop::preset("initial"));
      seahop::validate(p, "fuzz.yaml");
    } catch (const seahop::InputError&) {
    }
    seahop::HopperBParams hb = seahop::hopper_b_preset(2.0);
    for (const auto& e : seahop::parse_yaml_mapping(text, "fuzz.yaml", "hopper-b keys"))
      seahop::apply_yaml_entry(e, [&] { seahop::set_hopper_b_param(hb, e.key, seahop::parse_number(e.value, e.where)); });
    seahop::validate(hb, "fuzz.yaml");
  });
}

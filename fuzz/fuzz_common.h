#pragma once
// Shared by the fuzz targets: every rejection must be a seahop::InputError (exit 2 with a message). Any
// other exception escapes LLVMFuzzerTestOneInput and libFuzzer reports it as a crash, as it does for
// sanitizer findings, leaks and hangs (-timeout).
#include <cstddef>
#include <cstdint>
#include <string>

#include "seahop/base/errors.h"

template <class F>
int fuzz_one(const uint8_t* data, size_t size, F&& parse) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    parse(text);
  } catch (const seahop::InputError& e) {
    if (std::string(e.what()).empty()) __builtin_trap();  // a rejection must say why
  }
  return 0;
}

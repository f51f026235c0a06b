#pragma once
// The message of the InputError that `f` throws, or "" when it throws none: tests of bad input assert on
// what the user would read.
#include <functional>
#include <string>

#include "seahop/base/errors.h"

namespace seahop::test_support {

inline std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace seahop::test_support

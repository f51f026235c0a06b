#pragma once
// The plain double inside a scalar: itself for double, the value part `.a` for a dual number such as
// ceres::Jet (found by its member, so this header needs no Ceres include). Branches on the state (which
// friction segment, which sample) are taken on this value; the derivative flows through the chosen branch.
#include <type_traits>

namespace seahop {

inline double value_of(double x) { return x; }

template <class T>
auto value_of(const T& x) -> std::enable_if_t<!std::is_arithmetic<T>::value, decltype(double(x.a))> {
  return x.a;
}

}  // namespace seahop

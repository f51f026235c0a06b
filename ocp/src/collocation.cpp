#include "seahop/ocp/collocation.h"

#include "seahop/base/errors.h"

namespace seahop::ocp {

std::string to_string(Scheme s) { return s == Scheme::hermite_simpson ? "hermite-simpson" : "trapezoid"; }

Scheme parse_scheme(const std::string& name, const std::string& option) {
  if (name == "hermite-simpson") return Scheme::hermite_simpson;
  if (name == "trapezoid") return Scheme::trapezoid;
  throw InputError(option + ": expected hermite-simpson or trapezoid, got '" + name + "'");
}

}  // namespace seahop::ocp

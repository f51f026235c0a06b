// fitted.yaml: the identified drop model as a parameter file that `--config` reads, so a fit chains into
// the SLIP commands (reach, apex, deadbeat, ...) and into hopper-b without retyping numbers.
#include <cmath>
#include <cstdio>
#include <string>

#include "seahop/sysid/fit.h"

namespace seahop::sysid {
namespace {

std::string entry(const char* key, const Estimate& e, const char* what) {
  char b[200];
  if (std::isfinite(e.sigma))
    std::snprintf(b, sizeof b, "%s: %.9g  # %s, 1 sigma %.3g\n", key, e.value, what, e.sigma);
  else
    std::snprintf(b, sizeof b, "%s: %.9g  # %s, no sigma (covariance not available)\n", key, e.value, what);
  return b;
}

}  // namespace

std::string fitted_yaml(const FitResult& r, double g) {
  std::string s =
      "# Drop-test fit written by `seahop sysid fit` (SI units; names as in docs/model.md).\n"
      "# Use it as `--config FILE` for the SLIP commands and for hopper-b:\n"
      "#   the SLIP reads preset, M, k, precompression and g (c_k and F_k are hopper-b only: the SLIP stance\n"
      "#   is lossless; they are reported and skipped there);\n"
      "#   hopper-b reads every key (M sets the frame mass M_Fr so that the sprung mass is M).\n"
      "preset: hopper-b\n";
  s += entry("M", r.mass, "sprung mass without added load [kg]");
  s += entry("k", r.k, "spring stiffness [N/m]");
  s += entry("precompression", r.precompression, "spring precompression L_k0 - L_kmax [m]");
  s += entry("c_k", r.damping, "spring viscous damping [N s/m]");
  s += entry("F_k", r.friction, "spring Coulomb friction [N]");
  char b[80];
  std::snprintf(b, sizeof b, "g: %.9g  # gravity used by the fit [m/s^2]\n", g);
  s += b;
  return s;
}

}  // namespace seahop::sysid

// Use case: identify the passive Hopper B parameters from drop tests (paper Sec. V, Table V, Fig. 12).
// Simulates 10 drops at two added masses, fits them jointly with Ceres and writes the result JSON and a
// picture (measured vs fitted, residuals) into the folder given as argv[1] (default ".").
// Usage: example_sysid_drop_test [OUT_DIR]   writes OUT_DIR/sysid_drop_test.json and OUT_DIR/sysid_drop_test.svg
#include <cstdio>
#include <string>

#include <nlohmann/json.hpp>

#include "seahop/base/io.h"
#include "seahop/sysid/fit.h"
#include "seahop/sysid/simulate.h"

int main(int argc, char** argv) {
  using namespace seahop::sysid;
  const std::string out = argc > 1 ? argv[1] : ".";
  seahop::ensure_directory(out);
  const DropTruth truth;  // Table V: k 985 N/m, p 0.025 m, M 8.6 kg, zeta 0.13; 2 N Coulomb friction
  SimulateOptions sim;
  sim.drops_per_mass = 5;
  sim.added_masses = {0.0, 1.5};
  std::vector<DropLog> logs;
  for (auto& d : simulate_drops(truth, sim)) logs.push_back(std::move(d.log));
  const FitResult r = fit_drops(logs);
  seahop::write_file_atomic(out + "/sysid_drop_test.json", seahop::dump_json(to_json(r)));
  seahop::write_file_atomic(out + "/sysid_drop_test.svg", fit_plot_svg(logs, r));
  std::printf("fit %s (covariance %s): k = %.3f +- %.3f N/m (truth %.1f), M = %.4f +- %.4f kg (truth %.2f), "
              "omega_n = %.4f rad/s\n",
              to_string(r.status), to_string(r.covariance_status), r.k.value, r.k.sigma, truth.k, r.mass.value,
              r.mass.sigma, truth.mass, r.omega_n.value);
  return r.status == FitStatus::failed ? 1 : 0;
}

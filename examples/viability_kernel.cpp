// The hopper over unsensed rough terrain (the question of the paper's Sec. II-B, answered for every step, not
// one): the apex states from which the new parameter set, with accelerated actuator steps chosen after
// touchdown, keeps running whatever ground change |dh| <= 0.1 m each step meets; the largest such D that
// still keeps the target apex (1 m/s, 0.7 m); and 200 hops of the kernel's policy over such terrain.
// Usage: example_viability_kernel [OUT_DIR]   writes OUT_DIR/viability.json and OUT_DIR/viability.svg
#include <iostream>

#include <nlohmann/json.hpp>

#include "seahop/base/io.h"
#include "seahop/viability/policy.h"
#include "seahop/viability/viability.h"

int main(int argc, char** argv) {
  using namespace seahop;
  const std::string out = argc > 1 ? argv[1] : ".";
  const Params p = preset("new");
  // A coarser grid than the command's default, so that the example runs in a few seconds.
  viability::ViabilityOptions o = viability::default_viability_options(p);
  o.axis0 = viability::linspace(0.2, 2.0, 15);
  o.axis1 = viability::linspace(p.L0, 2 * p.L0, 15);
  o.alpha_td.clear();
  for (double a : viability::linspace(90, 118, 8)) o.alpha_td.push_back(a * M_PI / 180);
  o.n_t0 = o.n_A = 5;
  o.terrain = 0.1;
  o.terrain_grid = 5;
  o.workers = 2;
  const viability::ViabilityResult r = viability::viability(p, o);
  std::cout << "kernel at D = 0.1 m: " << r.conservative.size() << " of " << r.grid.nodes() << " states (optimistic "
            << r.optimistic.size() << "), target inside: " << (viability::contains_target(r) ? "yes" : "no") << "\n";
  const viability::MaxTerrain m = viability::max_terrain(p, o, 0.3, 0.01);
  std::cout << "largest D that keeps the target: " << m.D << " m (+" << m.bracket << " m fails)\n";

  const viability::KernelPolicy k = viability::policy_of(p, r);
  viability::PolicyRunOptions run;
  run.terrain = 0.1;
  run.steps = 200;
  const viability::PolicyRun hops = viability::run_policy(k, run);
  std::cout << "200 hops of the policy: " << viability::to_string(hops.status) << ", " << hops.hops_completed
            << " completed\n";
  ensure_directory(out);
  write_file_atomic(out + "/viability.json", dump_json(viability::to_json(r)));
  write_file_atomic(out + "/viability.svg", viability::viability_svg(r, "Viability kernel, new set, |dh| <= 0.1 m"));
  return hops.status == viability::PolicyRunStatus::step_failed ? 1 : 0;
}

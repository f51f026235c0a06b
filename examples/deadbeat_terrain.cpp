// Deadbeat control over unsensed terrain (paper Sec. II-B, last paragraph): the largest ground drop and
// rise the accelerated-step controller of the new parameter set absorbs at 1 m/s, 0.7 m, then 30 hops over
// a random-walk terrain (foothold steps with a 3 cm standard deviation).
// Usage: example_deadbeat_terrain [OUT_DIR]   writes OUT_DIR/deadbeat.json, run.csv, run.svg
#include <iostream>

#include <nlohmann/json.hpp>

#include "seahop/base/io.h"
#include "seahop/deadbeat/deadbeat.h"
#include "seahop/deadbeat/terrain.h"

int main(int argc, char** argv) {
  using namespace seahop;
  const std::string out = argc > 1 ? argv[1] : ".";
  const Params p = preset("new");
  TerrainToleranceOptions o;  // the controller: accelerated step, spring limit on
  o.grid_count = 13;
  const TerrainTolerance t = terrain_tolerance(p, 1.0, 0.7, o);
  if (t.status != DeadbeatStatus::ok) {
    std::cerr << "the target is not held on flat ground: " << to_string(t.status) << "\n";
    return 1;
  }
  std::cout << "accelerated step, new set: dh_min = " << t.dh_min << " m, dh_max = " << t.dh_max << " m\n";

  RunOptions ro;
  ro.controller = o.controller;  // the same controller hop after hop
  const RunResult run = run_terrain(p, random_terrain(30, 0.03, 1), 1.0, 0.7, ro);
  std::cout << "30 hops over random terrain: " << to_string(run.status) << ", " << run.hops_completed
            << " hops, max apex error " << run.max_apex_error << "\n";
  ensure_directory(out);
  write_file_atomic(out + "/deadbeat.json", dump_json(to_json(t, o)));
  write_file_atomic(out + "/run.csv", run_csv(run));
  write_file_atomic(out + "/run.svg", run_svg(run));
  return run.status == RunStatus::completed ? 0 : 1;
}

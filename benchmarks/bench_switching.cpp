// One boundary vertex by its switching structure against the same vertex by adaptive collocation, from the
// same 32-interval optimum: ocp::solve_structure (reading, Newton-KKT on the arc durations, certificate)
// against ocp::refine_to_tolerance (tol 1e-5, the tracer's default), and each one's error against a fine
// reference (the collocation refined to 1e-7, computed once). Both phases alone and with the coarse solve
// they share; ratios in the same run at the end.
//   bench_switching --benchmark_filter=Vertex
// Cases (Arg): 0 initial set, accelerated limits, ray at 5 rad; 1 new set, ramp limits, ray at 0.5 rad.
#include <cmath>
#include <memory>
#include <string>

#include <benchmark/benchmark.h>

#include "ratio_reporter.h"
#include "seahop/models/params.h"
#include "seahop/models/simulator.h"
#include "seahop/ocp/mesh_refinement.h"
#include "seahop/ocp/switching.h"

namespace {

using namespace seahop;
using namespace seahop::ocp;

// A ray from the passive motion's apex as the tracer poses it (its scaled plane).
ApexGoal ray(double cx, double cy, double th) { return ray_goal({cx, cy}, {0.5, 0.2}, th); }

struct Case {
  Params p;
  double alpha;
  std::unique_ptr<StanceOcp> ocp;
  ApexGoal goal;
  StanceSolution coarse;
  std::array<double, 3> reference{};
  Case(const char* set, ActuatorLimits lim, double th) : p(preset(set)) {
    alpha = neutral_touchdown_angle(p, 1.0, 0.7).alpha_td;
    StanceOcpOptions o;
    o.limits = lim;
    ocp = std::make_unique<StanceOcp>(p, 1.0, 0.7, alpha, o);
    const StanceSolution passive = ocp->solve(ApexGoal{}, ocp->passive_guess());
    goal = ray(passive.apex[1], passive.apex[2], th);
    coarse = ocp->solve(goal, ocp->passive_guess());
    AccuracyOptions acc;
    acc.tol = 1e-7;
    acc.max_intervals = 2048;
    reference = refine_to_tolerance(*ocp, goal, coarse, acc, ErrorMeasure::apex_distance).solution.apex;
  }
  double error(const std::array<double, 3>& a) const {
    return std::max(std::abs(a[1] - reference[1]), std::abs(a[2] - reference[2]));
  }
};

const Case& the_case(int i) {
  static Case c0("initial", ActuatorLimits::accel, 5.0), c1("new", ActuatorLimits::ramp, 0.5);
  return i == 0 ? c0 : c1;
}

void BM_Vertex_Coarse(benchmark::State& state) {
  const Case& c = the_case(static_cast<int>(state.range(0)));
  for (auto _ : state) benchmark::DoNotOptimize(c.ocp->solve(c.goal, c.ocp->passive_guess()));
  state.counters["error"] = c.error(c.coarse.apex);
}

void BM_Vertex_RefineOnly(benchmark::State& state) {
  const Case& c = the_case(static_cast<int>(state.range(0)));
  RefinedSolution r;
  for (auto _ : state) r = refine_to_tolerance(*c.ocp, c.goal, c.coarse, AccuracyOptions{}, ErrorMeasure::apex_distance);
  state.counters["error"] = c.error(r.solution.apex);
  state.counters["intervals"] = static_cast<double>(r.mesh.size() - 1);
}

void BM_Vertex_StructureOnly(benchmark::State& state) {
  const Case& c = the_case(static_cast<int>(state.range(0)));
  StructureSolution s;
  for (auto _ : state) s = solve_structure(*c.ocp, c.goal, c.coarse.trajectory);
  if (!s.best.ok || !s.certificate.ok) state.SkipWithError(("structure: " + s.best.message).c_str());
  state.counters["error"] = c.error(s.best.apex);
  state.counters["candidates"] = s.candidates;
  state.counters["newton_iterations"] = s.best.iterations;
}

void BM_Vertex_Collocation(benchmark::State& state) {  // coarse solve + refinement, as the tracer
  const Case& c = the_case(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const StanceSolution s = c.ocp->solve(c.goal, c.ocp->passive_guess());
    benchmark::DoNotOptimize(refine_to_tolerance(*c.ocp, c.goal, s, AccuracyOptions{}, ErrorMeasure::apex_distance));
  }
}

void BM_Vertex_Structure(benchmark::State& state) {  // coarse solve + structure
  const Case& c = the_case(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const StanceSolution s = c.ocp->solve(c.goal, c.ocp->passive_guess());
    benchmark::DoNotOptimize(solve_structure(*c.ocp, c.goal, s.trajectory));
  }
}

BENCHMARK(BM_Vertex_Coarse)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Vertex_RefineOnly)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Vertex_StructureOnly)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Vertex_Collocation)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Vertex_Structure)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

}  // namespace

SEAHOP_BENCHMARK_MAIN_WITH_RATIOS({{"BM_Vertex_RefineOnly/0", "BM_Vertex_StructureOnly/0"},
                                   {"BM_Vertex_RefineOnly/1", "BM_Vertex_StructureOnly/1"},
                                   {"BM_Vertex_Collocation/0", "BM_Vertex_Structure/0"},
                                   {"BM_Vertex_Collocation/1", "BM_Vertex_Structure/1"},
                                   {"BM_Vertex_StructureOnly/0", "BM_Vertex_Coarse/0"},
                                   {"BM_Vertex_StructureOnly/1", "BM_Vertex_Coarse/1"}})

// Stance-OCP timings: one warm-started boundary point and a whole 64-point boundary, each with the exact
// AD Hessian and with L-BFGS; a boundary point with finite-difference Jacobians instead of AD; the
// 64-point boundary with the nested-Jet Hessian instead of the chain-rule one, with glibc's default
// allocator settings and with MUMPS' automatic ordering instead of QAMD; and accuracy per second of the OCP boundary against dense sampling of the family.
// After the runs the ratios are printed, with the Ipopt iterations, and the accuracy table.
#include <sys/resource.h>
#include <sys/time.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "seahop/models/params.h"
#include "seahop/models/simulator.h"
#include "seahop/ocp/mesh_refinement.h"
#include "seahop/ocp/stance_ocp.h"
#include "seahop/reach/boundary.h"
#include "seahop/reach/families.h"

namespace {

using namespace seahop;
using namespace seahop::ocp;

struct Measured {
  double seconds = 0;     // per solve / per boundary (mean over benchmark iterations)
  double iterations = 0;  // Ipopt iterations per solve / per boundary
  double accepted = 0;
};
std::map<std::string, Measured> g_results;

// A ray of the accelerated-limits boundary of the initial set (max along a direction in (xdot, y)).
ApexGoal direction_goal(double th) {
  ApexGoal g;
  g.minimise = {0, -std::cos(th), -std::sin(th)};
  return g;
}

struct PointSetup {
  Params p = preset("initial");
  double alpha = neutral_touchdown_angle(p, 1.0, 0.7).alpha_td;
  StanceOcpOptions o;
  StanceTrajectory neighbour;
  explicit PointSetup(HessianMode h, JacobianMode j) {
    o.solver.hessian = h;
    o.solver.jacobian = j;
    StanceOcp ocp(p, 1.0, 0.7, alpha, o);
    neighbour = ocp.solve(direction_goal(0.60), ocp.passive_guess()).trajectory;
  }
};

// How the exact Hessian of the Hermite-Simpson defects is evaluated (hermite_simpson_block.h).
enum class HessianEval { chain_rule, nested_jet };

void boundary64(benchmark::State& state, HessianMode h, const std::string& name,
                HessianEval eval = HessianEval::chain_rule, int mumps_pivot_order = SolverOptions{}.mumps_pivot_order) {
  const Params p = preset("initial");
  BoundaryOptions o;
  o.points = 64;
  o.probe = false;
  o.accuracy.mode = MeshMode::uniform;  // the fixed 32-interval mesh, no estimate: the solver comparisons
  o.accuracy.estimate = false;
  o.ocp.solver.hessian = h;
  o.ocp.chain_rule_hessian = eval == HessianEval::chain_rule;
  o.ocp.solver.mumps_pivot_order = mumps_pivot_order;
  // L-BFGS rarely reaches tol 1e-10 within max_iter: one guess per solve keeps its run to minutes.
  if (h == HessianMode::lbfgs) o.max_attempts = 1;
  double iters = 0, solves = 0, n = 0, area = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : state) {
    const BoundaryResult b = trace_boundary(p, o);
    iters += b.iterations;
    solves += b.solves.size();
    area = b.area;
    ++n;
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  state.counters["ipopt_iterations"] = iters / n;
  state.counters["solves"] = solves / n;
  state.counters["area"] = area;
  g_results[name] = {secs / n, iters / n, solves / n};
}
// Run first, before retain_freed_heap_memory(): glibc's default allocator settings.
void BM_Boundary64_DefaultAllocator(benchmark::State& st) {
  boundary64(st, HessianMode::exact, "boundary_default_allocator");
  seahop::ocp::retain_freed_heap_memory();  // what the CLI does at start-up; every later run has it
}
BENCHMARK(BM_Boundary64_DefaultAllocator)->Unit(benchmark::kSecond)->Iterations(1);

// The neighbouring direction (2 pi / 64 away), warm-started from the neighbour's solution.
void boundary_point(benchmark::State& state, HessianMode h, JacobianMode j, const std::string& name) {
  const PointSetup s(h, j);
  StanceOcp ocp(s.p, 1.0, 0.7, s.alpha, s.o);
  double iters = 0, ok = 0, n = 0;
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : state) {
    const StanceSolution sol = ocp.solve(direction_goal(0.60 + 2 * M_PI / 64), s.neighbour, true);
    iters += sol.summary.iterations;
    ok += sol.ok() ? 1 : 0;
    ++n;
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  state.counters["ipopt_iterations"] = iters / n;
  state.counters["verified"] = ok / n;
  g_results[name] = {secs / n, iters / n, ok / n};
}

void BM_BoundaryPoint_ExactHessian(benchmark::State& st) {
  boundary_point(st, HessianMode::exact, JacobianMode::autodiff, "point_exact");
}
void BM_BoundaryPoint_Lbfgs(benchmark::State& st) {
  boundary_point(st, HessianMode::lbfgs, JacobianMode::autodiff, "point_lbfgs");
}
void BM_BoundaryPoint_FdJacobian(benchmark::State& st) {
  // Exact (AD) Hessian on both sides of this comparison, so that only the Jacobian differs.
  boundary_point(st, HessianMode::exact, JacobianMode::finite_difference, "point_exact_fd");
}
BENCHMARK(BM_BoundaryPoint_ExactHessian)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_BoundaryPoint_Lbfgs)->Unit(benchmark::kMillisecond)->MinTime(1.0);
BENCHMARK(BM_BoundaryPoint_FdJacobian)->Unit(benchmark::kMillisecond)->MinTime(1.0);

void BM_Boundary64_ExactHessian(benchmark::State& st) { boundary64(st, HessianMode::exact, "boundary_exact"); }
void BM_Boundary64_NestedJetHessian(benchmark::State& st) {
  boundary64(st, HessianMode::exact, "boundary_nested_jet", HessianEval::nested_jet);
}
void BM_Boundary64_AutomaticOrdering(benchmark::State& st) {  // MUMPS' own choice instead of QAMD
  boundary64(st, HessianMode::exact, "boundary_auto_ordering", HessianEval::chain_rule, 7);
}
void BM_Boundary64_Lbfgs(benchmark::State& st) { boundary64(st, HessianMode::lbfgs, "boundary_lbfgs"); }
BENCHMARK(BM_Boundary64_ExactHessian)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_Boundary64_NestedJetHessian)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_Boundary64_AutomaticOrdering)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_Boundary64_Lbfgs)->Unit(benchmark::kSecond)->Iterations(1);

// Accuracy per second. The truth is the accelerated-limits reachable region of the initial set; its reference
// is the OCP boundary traced with 128 rays (every vertex verified by re-simulation). Each approximation is
// timed, then compared with the reference: Hausdorff distance of the boundaries (apex units, m/s and m
// mixed as in the (xdot, y) plane) and area ratio. Dense sampling approximates the accelerated *family*,
// a strict subset of the reachable set, so its error stops falling however dense the grid.
struct Accuracy {
  std::string method;
  double seconds = 0, hausdorff = 0, area_ratio = 0;
};
std::vector<Accuracy> g_accuracy;

const Region& reference_region() {
  static const Region r = [] {
    BoundaryOptions o;
    o.points = 128;
    o.probe = false;
    o.accuracy.mode = MeshMode::uniform;
    o.accuracy.estimate = false;
    return trace_boundary(preset("initial"), o).region;
  }();
  return r;
}

void record_accuracy(benchmark::State& state, const std::string& method, double seconds, const Region& r) {
  const Region& ref = reference_region();
  Accuracy a{method, seconds, hausdorff_distance(r, ref), r.area() / ref.area()};
  state.counters["hausdorff"] = a.hausdorff;
  state.counters["area_ratio"] = a.area_ratio;
  g_accuracy.push_back(a);
}

void BM_Accuracy_AccelFamily(benchmark::State& state) {
  const Params p = preset("initial");
  const ApexStart start{1.0, 0.7, neutral_touchdown_angle(p, 1.0, 0.7).alpha_td};
  FamilyGrid g;
  g.n_t0 = g.n_A = static_cast<int>(state.range(0));
  Region hull;
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : state) hull = family_regions(p, start, MotionClass::accel, g).concave[0];
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  record_accuracy(state, "accel family " + std::to_string(g.n_t0) + "x" + std::to_string(g.n_A) + " + hull", secs,
                  hull);
  g_results["family_" + std::to_string(g.n_t0)] = {secs, 0, 0};
}
BENCHMARK(BM_Accuracy_AccelFamily)->Arg(11)->Arg(21)->Arg(41)->Arg(81)->Arg(161)->Unit(benchmark::kSecond)->Iterations(1);

void BM_Accuracy_OcpBoundary(benchmark::State& state) {
  BoundaryOptions o;
  o.points = static_cast<int>(state.range(0));
  o.probe = false;
  o.accuracy.mode = MeshMode::uniform;
  o.accuracy.estimate = false;
  Region r;
  const auto t0 = std::chrono::steady_clock::now();
  for (auto _ : state) r = trace_boundary(preset("initial"), o).region;
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  record_accuracy(state, "OCP boundary, " + std::to_string(o.points) + " rays", secs, r);
}
BENCHMARK(BM_Accuracy_OcpBoundary)->Arg(8)->Arg(16)->Arg(32)->Arg(64)->Unit(benchmark::kSecond)->Iterations(1);

// The true boundary at a stated accuracy (64 rays, probes on, as `reach --method ocp --trace rays
// --refine off`; the rays alone are what the default `--trace auto` runs for accelerated limits): the
// default adaptive mesh at tol 1e-5 on 1 and 2 worker processes, the uniform mesh that reaches the same
// accuracy (256 intervals, its estimate below 1e-5), and the fixed 32-interval mesh of earlier versions (no
// estimate). CPU time includes the workers' (the machine may be shared).
double cpu_seconds() {
  double t = 0;
  for (int who : {RUSAGE_SELF, RUSAGE_CHILDREN}) {
    rusage u{};
    getrusage(who, &u);
    t += u.ru_utime.tv_sec + u.ru_stime.tv_sec + 1e-6 * (u.ru_utime.tv_usec + u.ru_stime.tv_usec);
  }
  return t;
}
std::map<std::string, std::pair<double, double>> g_true;  // name -> (cpu s, max error estimate)
void true_boundary(benchmark::State& state, MeshMode mode, int intervals, bool estimate, int threads,
                   const std::string& name) {
  BoundaryOptions o;
  o.points = 64;
  o.accuracy.mode = mode;
  o.accuracy.estimate = estimate;
  o.ocp.intervals = intervals;
  o.workers = threads;
  double n = 0, iters = 0, err = 0;
  const auto t0 = std::chrono::steady_clock::now();
  const double c0 = cpu_seconds();
  for (auto _ : state) {
    const BoundaryResult b = trace_boundary(preset("initial"), o);
    iters += b.iterations;
    err = b.accuracy.max_error_estimate;
    ++n;
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  state.counters["max_error_estimate"] = err;
  g_results[name] = {secs / n, iters / n, 0};
  g_true[name] = {(cpu_seconds() - c0) / n, err};
}
void BM_TrueBoundary_Adaptive1(benchmark::State& st) { true_boundary(st, MeshMode::adaptive, 32, true, 1, "adaptive_1"); }
void BM_TrueBoundary_Adaptive2(benchmark::State& st) { true_boundary(st, MeshMode::adaptive, 32, true, 2, "adaptive_2"); }
void BM_TrueBoundary_Uniform256(benchmark::State& st) { true_boundary(st, MeshMode::uniform, 256, true, 2, "uniform_256"); }
void BM_TrueBoundary_Uniform32(benchmark::State& st) { true_boundary(st, MeshMode::uniform, 32, false, 1, "uniform_32"); }
BENCHMARK(BM_TrueBoundary_Adaptive1)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_TrueBoundary_Adaptive2)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_TrueBoundary_Uniform256)->Unit(benchmark::kSecond)->Iterations(1);
BENCHMARK(BM_TrueBoundary_Uniform32)->Unit(benchmark::kSecond)->Iterations(1);

void print_ratio(const char* what, const std::string& a, const std::string& b) {
  if (!g_results.count(a) || !g_results.count(b)) return;
  const Measured &x = g_results[a], &y = g_results[b];
  std::printf("%-44s time %8.4f s / %8.4f s = %6.2f   Ipopt iterations %7.1f / %7.1f\n", what, x.seconds,
              y.seconds, x.seconds / y.seconds, x.iterations, y.iterations);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  std::printf("\nRatios (initial set, accelerated limits, 32 Hermite-Simpson intervals, one thread):\n");
  print_ratio("boundary point: L-BFGS / exact Hessian", "point_lbfgs", "point_exact");
  print_ratio("boundary point: FD / AD Jacobian", "point_exact_fd", "point_exact");
  print_ratio("64-point boundary: L-BFGS / exact Hessian", "boundary_lbfgs", "boundary_exact");
  print_ratio("64-point boundary: nested-Jet / chain-rule Hessian", "boundary_nested_jet", "boundary_exact");
  print_ratio("64-point boundary: default / retained heap", "boundary_default_allocator", "boundary_exact");
  print_ratio("64-point boundary: automatic / QAMD ordering", "boundary_auto_ordering", "boundary_exact");
  print_ratio("64-point boundary (exact) / 41x41 accel family", "boundary_exact", "family_41");
  std::printf("\nTrue boundary, 64 rays with probes (wall s, CPU s incl. workers, max error estimate):\n");
  for (const char* k : {"adaptive_1", "adaptive_2", "uniform_256", "uniform_32"})
    if (g_true.count(k))
      std::printf("  %-12s wall %8.2f  cpu %8.2f  max_error_estimate %.3g\n", k, g_results[k].seconds, g_true[k].first,
                  g_true[k].second);
  print_ratio("adaptive tol 1e-5: 1 / 2 workers", "adaptive_1", "adaptive_2");
  print_ratio("uniform 256 (same accuracy, 2 workers) / adaptive (2)", "uniform_256", "adaptive_2");
  print_ratio("adaptive (2 workers) / uniform 32 (fixed, 1)", "adaptive_2", "uniform_32");
  std::printf("\nAccuracy per second (reference: the 128-ray OCP boundary, area %.6f):\n", reference_region().area());
  std::printf("%-34s %10s %12s %11s\n", "method", "time [s]", "Hausdorff", "area ratio");
  for (const Accuracy& a : g_accuracy)
    std::printf("%-34s %10.4f %12.3e %11.4f\n", a.method.c_str(), a.seconds, a.hausdorff, a.area_ratio);
  return 0;
}

// The kernel's first round on a farm (viability/farm.h): the chunks' cells preloaded into a cache give the
// cache, the kernels and the result of a run that evaluated everything itself, and evaluate nothing twice.
#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "seahop/viability/farm.h"
#include "seahop/viability/viability.h"

using namespace seahop;
using namespace seahop::viability;

namespace farmed_kernel {  // (a name of its own: the unity build joins the test files)
namespace {

// 9 x 9 apex states, 8 angles, accelerated steps on a 4 x 4 family, D = 0.15 m on 5 dh values: a kernel with
// a boundary inside the box, several rounds, and pairs that stop at their first dh.
ViabilityOptions small() {
  ViabilityOptions o;
  o.axis0 = linspace(0.2, 2.0, 9);
  o.axis1 = linspace(0.5, 1.0, 9);
  for (double a : linspace(90, 118, 8)) o.alpha_td.push_back(a * M_PI / 180);
  o.n_t0 = o.n_A = 4;
  o.terrain = 0.15;
  o.terrain_grid = 5;
  o.target = std::array<double, 4>{1.0, 1.0, 0.7, 0.7};
  o.step.rtol = 1e-8;
  return o;
}

const Params& hopper() {
  static const Params p = preset("new");
  return p;
}

// Every chunk of the problem through its journal line, as a farm's workers would send them.
std::vector<FirstRoundResult> farm_results(const ViabilityProblem& problem) {
  const parallel::FarmTasks tasks = first_round_farm_tasks(problem);
  std::vector<FirstRoundResult> out;
  for (int k = 0; k < tasks.n; ++k) out.push_back(FirstRoundCodec::from_json(nlohmann::json::parse(tasks.run(k))));
  return out;
}

}  // namespace

TEST(FarmedKernel, PreloadedFirstRoundGivesTheSameCacheAndKernelEvaluatingNothingTwice) {
  for (const bool sensed : {false, true}) {
    ViabilityOptions o = small();
    o.sensed = sensed;
    const ViabilityProblem problem(hopper(), o);
    std::atomic<long> calls{0};
    TransitionMap counted = problem.map();
    counted.next = [&](int i, int a, int j, int m) {
      ++calls;
      return problem.map().next(i, a, j, m);
    };
    KernelOptions ko = problem.first_round_options();
    ko.workers = 2;
    TransitionCache plain(counted);
    const KernelResult ref = viability_kernel(plain, ko);
    const long plain_calls = calls.exchange(0);
    ASSERT_GT(ref.rounds, 1) << sensed;  // later rounds evaluate more than the first

    TransitionCache farmed(counted);
    const int N = problem.grid().nodes(), A = problem.map().actions, J = problem.map().disturbances;
    const std::vector<FirstRoundRows> rows = first_round(counted, 0, N * A, problem.first_round_options());
    for (int t = 0; t < N * A; ++t)
      for (size_t jj = 0; jj < rows[t].size(); ++jj) farmed.preload(t / A, t % A, disturbance_order(jj, J), rows[t][jj]);
    const long first_calls = calls.exchange(0);
    const KernelResult got = viability_kernel(farmed, ko);
    const long later_calls = calls.load();
    EXPECT_GT(first_calls, 0);
    EXPECT_GT(later_calls, 0) << sensed;
    EXPECT_EQ(first_calls + later_calls, plain_calls) << sensed;
    EXPECT_EQ(got.viable, ref.viable);
    EXPECT_EQ(got.action_viable, ref.action_viable);
    EXPECT_EQ(got.witness, ref.witness);
    EXPECT_EQ(got.rounds, ref.rounds);
    for (int i = 0; i < N; ++i)
      for (int a = 0; a < A; ++a)
        for (int j = 0; j < J; ++j) {
          ASSERT_EQ(farmed.evaluated(i, a, j), plain.evaluated(i, a, j)) << i << " " << a << " " << j;
          for (int m = 0; m < plain.evaluated(i, a, j); ++m) ASSERT_EQ(farmed.at(i, a, j, m), plain.at(i, a, j, m));
        }
  }
}

TEST(FarmedKernel, ViabilityFromTheFarmsChunksEqualsTheDirectComputation) {
  ViabilityOptions o = small();
  o.workers = 1;
  nlohmann::json ref = to_json(viability::viability(hopper(), o));
  const ViabilityProblem problem(hopper(), o);
  TransitionCache cache(problem.map());
  const std::vector<FirstRoundResult> chunks = farm_results(problem);
  EXPECT_EQ(static_cast<int>(chunks.size()), first_round_tasks(problem));
  for (const FirstRoundResult& c : chunks) preload(cache, c);
  const long farmed = cache.transitions();
  nlohmann::json got = to_json(viability::viability(problem, cache, 2));
  EXPECT_GT(farmed, 0);
  EXPECT_LT(farmed, got["transitions"].get<long>());
  ref.erase("time_s");
  got.erase("time_s");
  EXPECT_EQ(got.dump(), ref.dump());
}

TEST(FarmedKernel, ChunksThatDoNotFitTheProblemAreRefused) {
  const ViabilityProblem problem(hopper(), small());
  TransitionCache cache(problem.map());
  FirstRoundResult r = FirstRoundCodec::from_json(nlohmann::json::parse(first_round_farm_tasks(problem).run(0)));
  FirstRoundResult beyond = r;
  beyond.index = first_round_tasks(problem);
  EXPECT_THROW(preload(cache, beyond), std::invalid_argument);
  FirstRoundResult longer = r;
  longer.pairs[0].front().resize(problem.map().controls + 1, kFailed);
  EXPECT_THROW(preload(cache, longer), std::invalid_argument);
  EXPECT_THROW(FirstRoundCodec::from_json({{"index", 0}}), nlohmann::json::exception);
  // The identity changes with what changes a transition, not with what is made of them.
  ViabilityOptions other = small();
  other.terrain = 0.1;
  ViabilityOptions target = small();
  target.target = std::array<double, 4>{1.2, 1.2, 0.8, 0.8};
  EXPECT_NE(first_round_identity(ViabilityProblem(hopper(), other)), first_round_identity(problem));
  EXPECT_EQ(first_round_identity(ViabilityProblem(hopper(), target)), first_round_identity(problem));
}

}  // namespace farmed_kernel

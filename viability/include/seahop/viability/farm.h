#pragma once
// A viability kernel on a farm (seahop/parallel/farm.h): the transition maps of the kernel's first round as
// journaled tasks, on threads of this process or the ranks of an MPI job; the rest on the coordinator.
//
// Phase 1 (the farm): a task is a chunk of (state, angle) pairs, in row-major order; it evaluates what the
// conservative kernel's first round evaluates for them (first_round in kernel.h, K = every node), and its
// result line holds those cells. Phase 2 (the coordinator): every result preloaded into one cache, then
// viability() on it: the first round evaluates nothing new, the later rounds, the finer-terrain check, the
// optimistic kernel and the capture basins evaluate what they need on the coordinator's threads. The result
// does not depend on the engine: next() is deterministic, and the cache holds the same cells in the same
// order as if it had evaluated them itself.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "seahop/parallel/farm.h"
#include "seahop/parallel/journal.h"
#include "seahop/viability/viability.h"

namespace seahop::viability {

constexpr int kPairsPerTask = 64;  // (state, angle) pairs of one task: a few hundred apex maps

// One task's result: per pair of the chunk, its first-round rows (FirstRoundRows, in search order).
struct FirstRoundResult {
  int index = -1;
  std::vector<FirstRoundRows> pairs;
};

// The journal line of a task: {"index": K, "pairs": [[[cell, ...], ...], ...]}.
struct FirstRoundCodec {
  using Result = FirstRoundResult;
  static nlohmann::json to_json(const FirstRoundResult& r);
  static FirstRoundResult from_json(const nlohmann::json& j);  // throws on a line that is not a result
  static int index(const FirstRoundResult& r) { return r.index; }
};

int first_round_tasks(const ViabilityProblem& problem);
// The tasks of phase 1 (the problem must outlive them); thread-safe.
parallel::FarmTasks first_round_farm_tasks(const ViabilityProblem& problem);
// Loads a task's result into the cache; throws std::invalid_argument if it does not fit the problem.
void preload(TransitionCache& cache, const FirstRoundResult& r);

// Identity of the first round (every option that changes a transition, and the tasks), for the journal:
// options that only change what is made of the transitions (the capture target, the verification) resume the
// same journal; a target that sets the family's default start times changes the controls, and so the identity.
std::string first_round_identity(const ViabilityProblem& problem);

// DIR/journal.jsonl of the first round (seahop/parallel/journal.h).
class ViabilityJournal : public parallel::Journal<FirstRoundCodec> {
 public:
  ViabilityJournal(const std::string& dir, const ViabilityProblem& problem, bool resume);
};

}  // namespace seahop::viability

// The first round of a viability kernel as the tasks of a farm (farm.h).
#include "seahop/viability/farm.h"

#include <algorithm>
#include <stdexcept>

#include "seahop/models/params.h"

namespace seahop::viability {

nlohmann::json FirstRoundCodec::to_json(const FirstRoundResult& r) {
  return {{"index", r.index}, {"pairs", r.pairs}};
}

FirstRoundResult FirstRoundCodec::from_json(const nlohmann::json& j) {
  FirstRoundResult r;
  r.index = j.at("index").get<int>();
  r.pairs = j.at("pairs").get<std::vector<FirstRoundRows>>();
  return r;
}

int first_round_tasks(const ViabilityProblem& problem) {
  const long pairs = static_cast<long>(problem.grid().nodes()) * problem.map().actions;
  return static_cast<int>((pairs + kPairsPerTask - 1) / kPairsPerTask);
}

namespace {

long pair_count(const ViabilityProblem& problem) {
  return static_cast<long>(problem.grid().nodes()) * problem.map().actions;
}

}  // namespace

parallel::FarmTasks first_round_farm_tasks(const ViabilityProblem& problem) {
  parallel::FarmTasks t;
  t.n = first_round_tasks(problem);
  t.name = "viability";
  t.task = "chunk of (state, angle) pairs";
  t.run = [&problem](int index) {
    const long begin = static_cast<long>(index) * kPairsPerTask;
    const long end = std::min(begin + kPairsPerTask, pair_count(problem));
    FirstRoundResult r;
    r.index = index;
    r.pairs = first_round(problem.map(), static_cast<int>(begin), static_cast<int>(end), problem.first_round_options());
    return FirstRoundCodec::to_json(r).dump();
  };
  // Only worker processes die on a task and get this, and these tasks run on threads (thread_safe): a guard.
  t.died = [](int index) -> std::string {
    throw std::runtime_error("seahop viability: two workers died on the transition maps of chunk " +
                             std::to_string(index));
  };
  return t;
}

void preload(TransitionCache& cache, const FirstRoundResult& r) {
  const TransitionMap& map = cache.map();
  const int A = map.actions, J = map.disturbances;
  const long begin = static_cast<long>(r.index) * kPairsPerTask;
  const long pairs = static_cast<long>(map.grid->nodes()) * A;
  if (r.index < 0 || begin + static_cast<long>(r.pairs.size()) > pairs ||
      (begin + static_cast<long>(r.pairs.size()) < pairs && r.pairs.size() != static_cast<size_t>(kPairsPerTask)))
    throw std::invalid_argument("viability journal: chunk " + std::to_string(r.index) + " does not fit the problem");
  for (size_t k = 0; k < r.pairs.size(); ++k) {
    const long t = begin + static_cast<long>(k);
    const int i = static_cast<int>(t / A), a = static_cast<int>(t % A);
    if (r.pairs[k].size() > static_cast<size_t>(J))
      throw std::invalid_argument("viability journal: chunk " + std::to_string(r.index) + " has too many rows");
    for (size_t jj = 0; jj < r.pairs[k].size(); ++jj)
      cache.preload(i, a, disturbance_order(static_cast<int>(jj), J), r.pairs[k][jj]);
  }
}

std::string first_round_identity(const ViabilityProblem& problem) {
  const ViabilityOptions& o = problem.options();
  nlohmann::json controls = nlohmann::json::array();
  for (const auto& c : problem.controls()) controls.push_back({c[0], c[1]});
  const nlohmann::json id = {
      {"parameters", to_json(problem.params())},
      {"coords", to_string(o.coords)},
      {"axes", {o.axis0, o.axis1}},
      {"edges", o.edges == EdgeRule::fail ? "fail" : "clamp"},
      {"alpha_td", o.alpha_td},
      {"dh", problem.dh()},
      {"motion", to_string(o.motion)},
      {"controls", controls},
      {"sensed", o.sensed},
      {"allow_reversal", o.allow_reversal},
      {"spring_limit", o.spring_limit},
      {"step", {o.step.rtol, o.step.atol, o.step.event_tol, o.step.max_steps}},
      {"pairs_per_task", kPairsPerTask},
      {"tasks", first_round_tasks(problem)}};
  const std::string text = id.dump();
  return parallel::journal_identity(text);  // another problem is another journal
}

namespace {

parallel::JournalWords viability_words() {
  parallel::JournalWords w;
  w.task = "chunk";
  w.earlier_run = "a journal of an earlier run is here: pass --resume to continue it, or choose another --out";
  w.other_run =
      "written for other states, angles, terrain, motions or parameters; --resume needs the same problem (choose "
      "another --out for a new one)";
  return w;
}

}  // namespace

ViabilityJournal::ViabilityJournal(const std::string& dir, const ViabilityProblem& problem, bool resume)
    : Journal(dir + "/journal.jsonl",
              {{"journal", "seahop viability"}, {"chunks", first_round_tasks(problem)}, {"pairs_per_chunk", kPairsPerTask}},
              "viability_identity", first_round_identity(problem), first_round_tasks(problem), resume,
              viability_words()) {}

}  // namespace seahop::viability

// The fixed-point iteration of robust viability kernels and capture basins (kernel.h).
#include "seahop/viability/kernel.h"

#include "seahop/parallel/batch.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace seahop::viability {

using parallel::run_on_threads;

// The disturbances from both ends inwards (0, J-1, 1, J-2, ...): the extreme ones fail first, and a failure
// ends an action's evaluation.
int disturbance_order(int k, int J) { return k % 2 == 0 ? k / 2 : J - 1 - k / 2; }

namespace {

// The first control from m on whose cell lies inside K under the rule, M for none; cell(m) gives control m's
// cell. A kFailedForAll ends the search (no control can help). The one search of the kernel's rounds, of
// the farmed first round and of the capture basins.
template <class Cell>
int first_inside(int m, int M, Cell&& cell, const StateGrid& g, const std::vector<uint8_t>& K, Rule rule) {
  for (; m < M; ++m) {
    const CellCode c = cell(m);
    if (c == kFailedForAll) return M;
    if (inside(g, c, K, rule)) return m;
  }
  return M;
}

}  // namespace

bool inside(const StateGrid& g, CellCode c, const std::vector<uint8_t>& set, Rule rule) {
  if (c < 0) return false;
  std::array<int, 4> nodes{};
  const int n = g.corners(c, nodes);
  for (int k = 0; k < n; ++k) {
    const bool in = set[nodes[k]] != 0;
    if (rule == Rule::conservative && !in) return false;
    if (rule == Rule::optimistic && in) return true;
  }
  return rule == Rule::conservative;
}

TransitionCache::TransitionCache(const TransitionMap& map)
    : map_(map), rows_(static_cast<size_t>(map.grid->nodes()) * map.actions * map.disturbances) {}

CellCode TransitionCache::at(int i, int a, int j, int m) {
  std::vector<CellCode>& r = rows_[row(i, a, j)];
  while (static_cast<int>(r.size()) <= m) r.push_back(map_.next(i, a, j, static_cast<int>(r.size())));
  return r[m];
}

void TransitionCache::preload(int i, int a, int j, const std::vector<CellCode>& cells) {
  std::vector<CellCode>& r = rows_[row(i, a, j)];
  if (r.size() + cells.size() > static_cast<size_t>(map_.controls))
    throw std::invalid_argument("TransitionCache::preload: more cells than controls");
  r.insert(r.end(), cells.begin(), cells.end());
}

std::vector<FirstRoundRows> first_round(const TransitionMap& map, int begin, int end, const KernelOptions& o) {
  const StateGrid& g = *map.grid;
  const int A = map.actions, J = map.disturbances, M = map.controls;
  std::vector<uint8_t> every;
  if (!o.within) every.assign(g.nodes(), 1);
  const std::vector<uint8_t>& K = o.within ? *o.within : every;
  std::vector<FirstRoundRows> out;
  for (int t = begin; t < end; ++t) {
    const int i = t / A, a = t % A;
    FirstRoundRows rows;
    // As viability_kernel's first round: a node outside K has no task, and with no witness yet every search
    // starts at control 0.
    if (K[i]) {
      for (int jj = 0; jj < J; ++jj) {
        const int j = disturbance_order(jj, J);
        std::vector<CellCode> cells;
        const int m = first_inside(0, M, [&](int c) { return cells.emplace_back(map.next(i, a, j, c)); }, g, K, o.rule);
        rows.push_back(std::move(cells));
        if (m == M && !o.sensed) break;
      }
    }
    out.push_back(std::move(rows));
  }
  return out;
}

long TransitionCache::transitions() const {
  long n = 0;
  for (const auto& r : rows_) n += static_cast<long>(r.size());
  return n;
}

int KernelResult::size() const { return static_cast<int>(std::count(viable.begin(), viable.end(), 1)); }

KernelResult viability_kernel(TransitionCache& cache, const KernelOptions& o) {
  const TransitionMap& map = cache.map();
  const StateGrid& g = *map.grid;
  const int N = g.nodes(), A = map.actions, J = map.disturbances, M = map.controls;
  const long before = cache.transitions();
  KernelResult r;
  r.rule = o.rule;
  r.sensed = o.sensed;
  r.viable.assign(N, 1);
  if (o.within) r.viable = *o.within;
  r.action_viable.assign(static_cast<size_t>(N) * A, 1);
  r.witness.assign(static_cast<size_t>(N) * A * J, -1);
  // The next control to try for each (i, a, j): controls before it land outside the current K.
  std::vector<int16_t> cursor(r.witness.size(), 0);
  std::vector<uint8_t> alive_ij;  // sensed: (i, a, j) still has a witness
  if (o.sensed) alive_ij.assign(r.witness.size(), 1);
  for (;;) {
    ++r.rounds;
    const std::vector<uint8_t> K = r.viable;  // fixed during the round
    // The (i, a) whose witnesses the round must (re)establish.
    std::vector<int> tasks;
    for (int i = 0; i < N; ++i) {
      if (!K[i]) continue;
      for (int a = 0; a < A; ++a)
        if (r.action_viable[i * A + a]) tasks.push_back(i * A + a);
    }
    const std::string stage = "kernel round " + std::to_string(r.rounds);
    run_on_threads(static_cast<int>(tasks.size()), o.workers, [&](int k) {
      const int i = tasks[k] / A, a = tasks[k] % A;
      bool any = false;
      for (int jj = 0; jj < J; ++jj) {
        const int j = disturbance_order(jj, J);
        const size_t w = (static_cast<size_t>(i) * A + a) * J + j;
        if (o.sensed && !alive_ij[w]) continue;
        if (r.witness[w] >= 0 && inside(g, cache.at(i, a, j, r.witness[w]), K, o.rule)) {
          any = true;
          continue;
        }
        const int m = first_inside(r.witness[w] >= 0 ? r.witness[w] + 1 : cursor[w], M,
                                   [&](int c) { return cache.at(i, a, j, c); }, g, K, o.rule);
        cursor[w] = static_cast<int16_t>(m);
        r.witness[w] = static_cast<int16_t>(m < M ? m : -1);
        if (m < M) {
          any = true;
        } else if (o.sensed) {
          alive_ij[w] = 0;
        } else {
          // For all disturbances: one without a control drops the action; the rest is not needed.
          r.action_viable[i * A + a] = 0;
          return;
        }
      }
      if (o.sensed && !any) r.action_viable[i * A + a] = 0;
    }, [&](int done, int) { report(o.progress, stage, done, static_cast<long>(tasks.size())); });
    // The new K: a node keeps an action (unsensed), or a witness for every disturbance (sensed).
    bool shrunk = false;
    for (int i = 0; i < N; ++i) {
      if (!K[i]) continue;
      bool keep;
      if (!o.sensed) {
        keep = false;
        for (int a = 0; a < A && !keep; ++a) keep = r.action_viable[i * A + a] != 0;
      } else {
        keep = true;
        for (int j = 0; j < J && keep; ++j) {
          bool some = false;
          for (int a = 0; a < A && !some; ++a) some = alive_ij[(static_cast<size_t>(i) * A + a) * J + j] != 0;
          keep = some;
        }
      }
      if (!keep) {
        r.viable[i] = 0;
        shrunk = true;
      }
    }
    // Every witness was established against this K in the round: an unchanged K is the fixed point.
    if (!shrunk) break;
  }
  // Actions of nodes outside K are not viable.
  for (int i = 0; i < N; ++i)
    if (!r.viable[i])
      for (int a = 0; a < A; ++a) r.action_viable[i * A + a] = 0;
  r.transitions = cache.transitions() - before;
  return r;
}

std::vector<int> capture_steps(TransitionCache& cache, const KernelResult& within, const std::vector<uint8_t>& target,
                               int max_steps, const KernelOptions& o) {
  const TransitionMap& map = cache.map();
  const StateGrid& g = *map.grid;
  const int N = g.nodes(), A = map.actions, J = map.disturbances, M = map.controls;
  std::vector<int> steps(N, -1);
  std::vector<uint8_t> B(N, 0);
  for (int i = 0; i < N; ++i)
    if (target[i] && within.viable[i]) B[i] = 1, steps[i] = 0;
  for (int k = 1; k <= max_steps; ++k) {
    std::vector<int> tasks;
    for (int i = 0; i < N; ++i)
      if (!B[i] && within.viable[i]) tasks.push_back(i);
    std::vector<uint8_t> reached(tasks.size(), 0);
    const std::vector<uint8_t> Bk = B;
    run_on_threads(static_cast<int>(tasks.size()), o.workers, [&](int t) {
      const int i = tasks[t];
      for (int a = 0; a < A && !reached[t]; ++a) {
        if (!within.action_viable[i * A + a]) continue;
        bool all = true;
        for (int jj = 0; jj < J && all; ++jj) {
          const int j = disturbance_order(jj, J);
          all = first_inside(0, M, [&](int c) { return cache.at(i, a, j, c); }, g, Bk, o.rule) < M;
        }
        reached[t] = all;
      }
    }, [&](int done, int) { report(o.progress, "capture step " + std::to_string(k), done, static_cast<long>(tasks.size())); });
    bool any = false;
    for (size_t t = 0; t < tasks.size(); ++t)
      if (reached[t]) B[tasks[t]] = 1, steps[tasks[t]] = k, any = true;
    if (!any) break;
  }
  return steps;
}

}  // namespace seahop::viability

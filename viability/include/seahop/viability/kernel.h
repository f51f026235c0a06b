#pragma once
// Robust viability kernels and capture basins on a state grid, for any transition map.
//
// The game of one step: in state i the controller commits to an action a (the touchdown angle, chosen at
// the apex), then a disturbance j happens (the unsensed ground height, revealed at touchdown), then it
// chooses a control m (the stance motion); next(i, a, j, m) is the cell the next state lands in, or a
// failure. The kernel K is the largest set of nodes with
//     i in K  <=>  exists a, for all j, exists m:  next(i, a, j, m) inside K
// (with `sensed`, the action may depend on j too: for all j, exists a, exists m). "Inside" is decided on the
// cell's corner nodes: all of them in K (conservative) or any of them (optimistic); the two kernels bracket
// the kernel of the continuous problem on the grid's resolution.
//
// Computation: the fixed point from K = every node, in rounds. Every (i, a, j) keeps a witness, the first
// control (in the given order) that lands inside the current K; K only shrinks, so a control that lands
// outside once stays outside, and a witness is searched for from where the last one stopped. An (i, a)
// with no witness for some j is dropped and its other disturbances are not evaluated. So every transition
// is evaluated at most once, and only as far as the search needs it. Within a round K is fixed and every
// (i, a) is one task, so the kernel does not depend on the number of workers.
#include <cstdint>
#include <functional>
#include <vector>

#include "seahop/base/progress.h"
#include "seahop/viability/grid.h"

namespace seahop::viability {

enum class Rule { conservative, optimistic };

// The transition map: counts of states (the grid's nodes), actions, disturbances and controls, and next(),
// which must be thread-safe and deterministic.
struct TransitionMap {
  const StateGrid* grid = nullptr;
  int actions = 0, disturbances = 0, controls = 0;
  std::function<CellCode(int i, int a, int j, int m)> next;
};

struct KernelOptions {
  Rule rule = Rule::conservative;
  bool sensed = false;   // the action may depend on the disturbance
  int workers = 1;       // threads; the kernel does not depend on it
  // The largest set searched: the kernel inside these nodes (null: every node), e.g. with nodes removed that
  // a check at finer disturbances rejected.
  const std::vector<uint8_t>* within = nullptr;
  Progress progress;     // "kernel round R": (state, action) tasks done of the round's
};

// The transitions evaluated so far, shared by the kernels and capture basins of one map: for each
// (i, a, j) the cells of controls 0 .. n-1 in order.
class TransitionCache {
 public:
  explicit TransitionCache(const TransitionMap& map);
  const TransitionMap& map() const { return map_; }
  // The cell of control m for (i, a, j), evaluated now if it was not (the row grows in control order).
  CellCode at(int i, int a, int j, int m);
  int evaluated(int i, int a, int j) const { return static_cast<int>(rows_[row(i, a, j)].size()); }
  // Appends cells evaluated elsewhere (another process of a farm) to the row of (i, a, j): they must be
  // exactly the cells next() gives for the controls from evaluated(i, a, j) on, in order, so that the cache
  // holds what it would have evaluated itself. Throws std::invalid_argument past the last control.
  void preload(int i, int a, int j, const std::vector<CellCode>& cells);
  long transitions() const;  // evaluated in all
  int row(int i, int a, int j) const { return (i * map_.actions + a) * map_.disturbances + j; }

 private:
  const TransitionMap& map_;
  std::vector<std::vector<CellCode>> rows_;
};

struct KernelResult {
  Rule rule = Rule::conservative;
  bool sensed = false;
  std::vector<uint8_t> viable;         // per node: in K
  std::vector<uint8_t> action_viable;  // per (i, a) (row-major): a keeps i in K for every disturbance
                                       // (sensed: for at least one)
  std::vector<int16_t> witness;        // per (i, a, j): a control landing inside K, -1 none
  int rounds = 0;
  long transitions = 0;                // evaluated by this computation
  int size() const;                    // nodes in K
};

KernelResult viability_kernel(TransitionCache& cache, const KernelOptions& o);

// The first round of viability_kernel (K = `within`, or every node) for the (state, action) pairs
// [begin, end) in row-major order, evaluated with map.next and no cache: per pair, per disturbance in the
// order the round searches them (the extremes first), the cells of controls 0, 1, ... up to the first that
// lands inside K, a kFailedForAll, or the last control; a pair stops (unsensed) at its first disturbance
// without one. Preloaded into a cache (TransitionCache::preload, disturbance_order), they are the
// transitions the kernel's first round evaluates, so it evaluates nothing more. Thread-safe like next().
using FirstRoundRows = std::vector<std::vector<CellCode>>;  // one pair's rows, in search order
std::vector<FirstRoundRows> first_round(const TransitionMap& map, int begin, int end, const KernelOptions& o);
// The disturbance searched k-th: 0, J-1, 1, J-2, ... (extreme ground fails first and ends a search).
int disturbance_order(int k, int J);

// Robust capture: steps[i] is the fewest steps after which every sequence of disturbances has brought node i
// into `target` (a node set) while every step's next state stays on the grid, using only the actions of
// `within` (its action_viable) and the same cell rule; -1 where max_steps do not suffice. Target nodes have 0.
std::vector<int> capture_steps(TransitionCache& cache, const KernelResult& within, const std::vector<uint8_t>& target,
                               int max_steps, const KernelOptions& o);

// Is the cell inside the node set under the rule?
bool inside(const StateGrid& g, CellCode c, const std::vector<uint8_t>& set, Rule rule);

}  // namespace seahop::viability

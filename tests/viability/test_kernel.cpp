// The kernel engine on maps whose kernels are known in closed form.
#include <gtest/gtest.h>

#include "seahop/viability/kernel.h"

using namespace seahop::viability;

namespace {

// A walk on nodes 0..N-1 of a line (the second axis a slice): the action moves by a - A/2, the disturbance
// by j - D, the control by m - C; the next state is the node reached, outside the line a failure.
// With `offset` the next state lands that far right of the node (between nodes: its cell's two nodes decide).
struct Walk {
  int N, A, D, C;  // nodes; actions 0..A-1; disturbances -D..D; controls -C..C
  double offset;
  StateGrid grid;
  TransitionMap map;
  Walk(int n, int a, int d, int c, double off = 0) : N(n), A(a), D(d), C(c), offset(off) {
    std::vector<double> x(N);
    for (int i = 0; i < N; ++i) x[i] = i;
    grid = StateGrid(x, {0.0});
    map.grid = &grid;
    map.actions = A;
    map.disturbances = 2 * D + 1;
    map.controls = 2 * C + 1;
    map.next = [this](int i, int a, int j, int m) -> CellCode {
      const int to = i + (a - A / 2) + (j - D) + (m - C);
      if (to < 0 || to >= N) return kFailed;
      return grid.cell(to + offset, 0.0);
    };
  }
};

int count(const std::vector<uint8_t>& v) {
  int n = 0;
  for (auto x : v) n += x;
  return n;
}

}  // namespace

TEST(Kernel, ControlsThatOutweighTheDisturbanceKeepEveryNode) {
  Walk w(20, 3, 2, 2);  // the control cancels any disturbance
  TransitionCache cache(w.map);
  const KernelResult k = viability_kernel(cache, {});
  EXPECT_EQ(k.size(), 20);
  // Every node keeps the action that does not move (a = 1) and its witness undoes the disturbance.
  for (int i = 0; i < 20; ++i) EXPECT_TRUE(k.action_viable[i * 3 + 1]) << i;
}

TEST(Kernel, ADisturbanceLargerThanTheControlEmptiesTheKernel) {
  // One action, pushes of +-2, controls of +-1: whatever the controller does, the push can move the state
  // one node farther in a direction of its choosing, every step; from any node a run of pushes to the right
  // leaves the line, so no node is viable.
  Walk w(30, 1, 2, 1);
  TransitionCache cache(w.map);
  EXPECT_EQ(viability_kernel(cache, {}).size(), 0);
  // With a control of +-2 the push is cancelled exactly and every node stays.
  Walk w2(30, 1, 2, 2);
  TransitionCache c2(w2.map);
  EXPECT_EQ(viability_kernel(c2, {}).size(), 30);
}

TEST(Kernel, SensedActionsCancelWhatAnUnsensedActionCannot) {
  // Two nodes, aims -1..1, pushes +-1, no control. Unsensed, the aim is chosen before the push: from node 0
  // the aim +1 meets the push +1 at node 2, off the line, and the other aims meet the push -1 at -1 or -2;
  // so no node is viable. Sensed, the aim -j undoes the push j: both nodes stay.
  Walk w(2, 3, 1, 0);
  TransitionCache cache(w.map);
  EXPECT_EQ(viability_kernel(cache, {}).size(), 0);
  KernelOptions sensed;
  sensed.sensed = true;
  const KernelResult k = viability_kernel(cache, sensed);
  EXPECT_EQ(k.size(), 2);
}

TEST(Kernel, TheEdgeErodesByWhatTheActionsCannotCover) {
  // No control (C = 0), disturbance +-1, actions -1..1: a node i survives a step if for some a every
  // i + a + j (j = -1..1) stays in the kernel; the kernel [L, U] needs U - L >= 2, and every node of the
  // line can aim at the middle: from i = 0, a = +1 lands in {0, 1, 2}. So every node is viable and the
  // nodes at the ends keep only the action towards the middle.
  Walk w(10, 3, 1, 0);
  TransitionCache cache(w.map);
  const KernelResult k = viability_kernel(cache, {});
  EXPECT_EQ(k.size(), 10);
  EXPECT_FALSE(k.action_viable[0 * 3 + 0]);
  EXPECT_FALSE(k.action_viable[0 * 3 + 1]);
  EXPECT_TRUE(k.action_viable[0 * 3 + 2]);
  EXPECT_TRUE(k.action_viable[9 * 3 + 0]);
  EXPECT_FALSE(k.action_viable[9 * 3 + 2]);
  // A line of two nodes cannot absorb a push of +-1 with aim +-1: empty.
  Walk w2(2, 3, 1, 0);
  TransitionCache c2(w2.map);
  EXPECT_EQ(viability_kernel(c2, {}).size(), 0);
}

TEST(Kernel, TheKernelDoesNotDependOnTheWorkers) {
  Walk w(200, 5, 3, 2);
  TransitionCache c1(w.map), c2(w.map);
  KernelOptions one, two;
  two.workers = 2;
  const KernelResult a = viability_kernel(c1, one), b = viability_kernel(c2, two);
  EXPECT_EQ(a.viable, b.viable);
  EXPECT_EQ(a.action_viable, b.action_viable);
  EXPECT_EQ(a.witness, b.witness);
  EXPECT_EQ(a.transitions, b.transitions);
}

TEST(Kernel, ConservativeInsideOptimisticOnCells) {
  // A slice of two axes where next states fall between nodes: the conservative rule needs both corners,
  // the optimistic one either, so the optimistic kernel contains the conservative one.
  std::vector<double> x(21);
  for (int i = 0; i < 21; ++i) x[i] = i;
  StateGrid g(x, {0.0});
  TransitionMap map;
  map.grid = &g;
  map.actions = 1;
  map.disturbances = 2;
  map.controls = 1;
  // Drift 0.5 to the right or the left each step, no control: the state moves off the nodes.
  map.next = [&](int i, int, int j, int) { return g.cell(i + (j ? 0.5 : -0.5), 0.0); };
  TransitionCache cache(map);
  KernelOptions cons, opt;
  opt.rule = Rule::optimistic;
  const KernelResult c = viability_kernel(cache, cons), o = viability_kernel(cache, opt);
  EXPECT_EQ(count(c.viable), 0);  // conservative: the cell [20.5] does not exist, and the erosion runs inward
  // Optimistic: a node's own cell has the node as a corner, so it stays, but for the two end nodes, whose
  // drift outward leaves the box.
  EXPECT_EQ(count(o.viable), 19);
  EXPECT_FALSE(o.viable[0]);
  EXPECT_FALSE(o.viable[20]);
  for (int i = 0; i < 21; ++i) EXPECT_LE(c.viable[i], o.viable[i]);
}

TEST(Kernel, CaptureStepsAreTheDistanceToTheTarget) {
  // No disturbance; aim and control together move up to 2 nodes; a step from i lands at to + 0.5 (to within
  // i +- 2), inside a set when both to and to + 1 are in it. The target is {10, 11}. The basin after k steps
  // is [L_k, U_k] with to in [L_{k-1}, U_{k-1} - 1]: L_k = L_{k-1} - 2 from the left, U_k = U_{k-1} + 1 from
  // the right (the half-node bias of the landing), so node i needs ceil((10 - i) / 2) steps left of the
  // target and i - 11 right of it.
  Walk w(21, 3, 0, 1, 0.5);
  TransitionCache cache(w.map);
  const KernelResult k = viability_kernel(cache, {});
  ASSERT_EQ(k.size(), 21);
  std::vector<uint8_t> target(21, 0);
  target[10] = target[11] = 1;
  const std::vector<int> steps = capture_steps(cache, k, target, 50, {});
  for (int i = 0; i < 21; ++i) EXPECT_EQ(steps[i], i < 10 ? (10 - i + 1) / 2 : i <= 11 ? 0 : i - 11) << i;
}

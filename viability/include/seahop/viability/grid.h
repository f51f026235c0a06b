#pragma once
// The state grid of a viability computation: two axes (the first slowest), and the cell a next state lands
// in, as the grid nodes whose membership decides whether it counts as inside a set of nodes.
//
// A value v on an axis lies in the cell [x_lo, x_lo+1) with lo the last node <= v; its corners are lo and
// lo + 1 (only lo on the last node). An axis of one value is a slice: every value is projected onto it
// (the fixed energy of --energy). Beyond the first or last node the next state has left the grid's box:
// with EdgeRule::fail that is a failure, with EdgeRule::clamp it counts as the edge node (the rule of the
// grid-based viability codes that seahop is checked against).
#include <array>
#include <cstdint>
#include <vector>

namespace seahop::viability {

enum class EdgeRule { fail, clamp };

// A next state's cell: up to four corner nodes; code -1 is a failed step (or a state outside the box).
using CellCode = int32_t;
constexpr CellCode kFailed = -1;
// A failure that no control can avoid (the apex is below the touchdown height: the stance never starts), so
// that a search over the controls stops at once.
constexpr CellCode kFailedForAll = -2;

class StateGrid {
 public:
  StateGrid() = default;
  StateGrid(std::vector<double> axis0, std::vector<double> axis1, EdgeRule edges = EdgeRule::fail);

  int size0() const { return static_cast<int>(axis_[0].size()); }
  int size1() const { return static_cast<int>(axis_[1].size()); }
  int nodes() const { return size0() * size1(); }
  int node(int i0, int i1) const { return i0 * size1() + i1; }
  int index0(int node) const { return node / size1(); }
  int index1(int node) const { return node % size1(); }
  const std::vector<double>& axis(int k) const { return axis_[k]; }
  double value(int node, int k) const { return axis_[k][k == 0 ? index0(node) : index1(node)]; }
  EdgeRule edges() const { return edges_; }

  // The cell of the point (v0, v1), or kFailed outside the box (EdgeRule::fail) or for a non-finite value.
  CellCode cell(double v0, double v1) const;
  // The corner nodes of a cell (1, 2 or 4 of them) into out; returns how many.
  int corners(CellCode c, std::array<int, 4>& out) const;
  // The area of the cell with lower corner (i0, i1) in the axes' units; a slice's axis counts as 1, so
  // that a slice's "area" is its length along the other axis.
  double cell_area(int i0, int i1) const;

 private:
  // On one axis: the lower node and whether the cell is degenerate (a single node); false outside.
  bool locate(int k, double v, int* lo, bool* single) const;
  std::array<std::vector<double>, 2> axis_;
  EdgeRule edges_ = EdgeRule::fail;
};

// n values from lo to hi, both ends included (lo alone for n = 1), as numpy's linspace computes them
// (i * step + lo), so that grids given by range reproduce other codes' grids bit for bit.
std::vector<double> linspace(double lo, double hi, int n);

}  // namespace seahop::viability

// The state grid and its cells (grid.h).
#include "seahop/viability/grid.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace seahop::viability {

namespace {
// Cell codes: (lower node) * 4 + (single on axis 0) * 2 + (single on axis 1).
constexpr int kSingle0 = 2, kSingle1 = 1;
}  // namespace

StateGrid::StateGrid(std::vector<double> axis0, std::vector<double> axis1, EdgeRule edges)
    : axis_{std::move(axis0), std::move(axis1)}, edges_(edges) {
  for (const auto& a : axis_) {
    if (a.empty()) throw std::invalid_argument("viability grid: an axis without values");
    for (size_t i = 1; i < a.size(); ++i)
      if (!(a[i] > a[i - 1])) throw std::invalid_argument("viability grid: axis values must increase");
  }
  if (static_cast<double>(nodes()) * 4 > 2e9) throw std::invalid_argument("viability grid: too many nodes");
}

bool StateGrid::locate(int k, double v, int* lo, bool* single) const {
  const std::vector<double>& a = axis_[k];
  const int n = static_cast<int>(a.size());
  if (n == 1) {  // a slice: every value is projected onto it
    *lo = 0;
    *single = true;
    return true;
  }
  if (!std::isfinite(v)) return false;
  const int i = static_cast<int>(std::upper_bound(a.begin(), a.end(), v) - a.begin()) - 1;
  if (i < 0) {
    if (edges_ == EdgeRule::fail) return false;
    *lo = 0;
    *single = true;
    return true;
  }
  if (i == n - 1) {
    if (v > a[n - 1] && edges_ == EdgeRule::fail) return false;
    *lo = n - 1;
    *single = true;
    return true;
  }
  *lo = i;
  *single = false;
  return true;
}

CellCode StateGrid::cell(double v0, double v1) const {
  int lo0 = 0, lo1 = 0;
  bool s0 = false, s1 = false;
  if (!locate(0, v0, &lo0, &s0) || !locate(1, v1, &lo1, &s1)) return kFailed;
  return static_cast<CellCode>(node(lo0, lo1) * 4 + (s0 ? kSingle0 : 0) + (s1 ? kSingle1 : 0));
}

int StateGrid::corners(CellCode c, std::array<int, 4>& out) const {
  const int lower = c / 4;
  const int i0 = index0(lower), i1 = index1(lower);
  const int n0 = (c & kSingle0) ? 1 : 2, n1 = (c & kSingle1) ? 1 : 2;
  int k = 0;
  for (int d0 = 0; d0 < n0; ++d0)
    for (int d1 = 0; d1 < n1; ++d1) out[k++] = node(i0 + d0, i1 + d1);
  return k;
}

double StateGrid::cell_area(int i0, int i1) const {
  const double w0 = size0() > 1 ? axis_[0][i0 + 1] - axis_[0][i0] : 1;
  const double w1 = size1() > 1 ? axis_[1][i1 + 1] - axis_[1][i1] : 1;
  return w0 * w1;
}

std::vector<double> linspace(double lo, double hi, int n) {
  std::vector<double> v(std::max(n, 0));
  if (n == 1) v[0] = lo;
  if (n < 2) return v;
  const double step = (hi - lo) / (n - 1);
  for (int i = 0; i < n; ++i) v[i] = i * step + lo;
  v[n - 1] = hi;
  return v;
}

}  // namespace seahop::viability

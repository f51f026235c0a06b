// The passive SLIP's viability kernel against the grid-based reference of Heim & Sprowitz ("Beyond Basins of
// Attraction", IEEE TRO 2019; the vibly code's SLIP regression case): mass 80 kg, stiffness 8200 N/m, leg 1 m,
// no foot mass, apex energy of 0.85 m at 5.5 m/s, s = m g y / E on linspace(0.1, 1, 181) without its last
// value, angles of attack linspace(-10, 70, 161) deg from the vertical, a next state beyond the grid counted
// as the edge node, the conservative rule.
//
// What the reference reports of that case (its published arrays): 170 of the 180 states are viable, those
// with s >= 0.15 (indices 10..179); 5,066 state-action pairs are viable; the largest measure (viable angles
// over all) is 46/161; the measure sums to 31.4658 (= 5066 / 161). The test asserts these. Where the
// reference's arrays are at hand (SEAHOP_VIBLY_FIXTURE: a folder with Q_V.txt, Q_F.txt, Q_map.txt, S_M.txt,
// each "shape" on its first line and then rows of values), it compares every cell: the viable states equal
// but for at most one grid cell at each edge, the measure within 0.02 everywhere.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "seahop/viability/reference_case.h"

using namespace seahop;
using namespace seahop::viability;

namespace {

std::vector<double> read_array(const std::string& path) {
  std::ifstream in(path);
  std::string shape;
  std::getline(in, shape);
  std::vector<double> v;
  for (double x; in >> x;) v.push_back(x);
  return v;
}

}  // namespace

TEST(Vibly, PassiveSlipKernelMatchesTheReference) {
  const Params p = reference_slip();
  ViabilityOptions o = reference_slip_options(p);
  o.workers = 2;
  const ViabilityResult r = viability::viability(p, o);
  const int N = 180, A = 161;
  ASSERT_EQ(r.grid.nodes(), N);
  int first = -1, last = -1, pairs = 0;
  double max_measure = 0, sum_measure = 0;
  for (int i = 0; i < N; ++i) {
    if (r.conservative.viable[i]) {
      if (first < 0) first = i;
      last = i;
    }
    for (int a = 0; a < A; ++a) pairs += r.conservative.action_viable[i * A + a];
    max_measure = std::max(max_measure, r.measure[i]);
    sum_measure += r.measure[i];
  }
  EXPECT_EQ(r.conservative.size(), last - first + 1) << "the viable states are one interval of s";
  EXPECT_NEAR(first, 10, 1);
  EXPECT_NEAR(last, 179, 1);
  EXPECT_NEAR(max_measure, 46.0 / 161, 0.02);
  EXPECT_NEAR(pairs, 5066, 0.01 * 5066);
  EXPECT_NEAR(sum_measure, 5066.0 / 161, 0.01 * 5066.0 / 161);

  const char* dir = std::getenv("SEAHOP_VIBLY_FIXTURE");
  if (!dir) return;
  const std::string d = dir;
  const std::vector<double> QV = read_array(d + "/Q_V.txt"), SM = read_array(d + "/S_M.txt");
  ASSERT_EQ(QV.size(), size_t(N) * A);
  ASSERT_EQ(SM.size(), size_t(N));
  int differ = 0;
  double measure_gap = 0;
  for (int i = 0; i < N; ++i) {
    bool ref = false;
    for (int a = 0; a < A; ++a) ref = ref || QV[i * A + a] != 0;
    differ += ref != (r.conservative.viable[i] != 0);
    EXPECT_NEAR(r.measure[i], SM[i], 0.02) << "state " << i;
    measure_gap = std::max(measure_gap, std::fabs(r.measure[i] - SM[i]));
  }
  EXPECT_LE(differ, 2);
  int pair_differ = 0;
  for (int k = 0; k < N * A; ++k) pair_differ += (QV[k] != 0) != (r.conservative.action_viable[k] != 0);
  std::cout << "reference arrays: " << differ << " states and " << pair_differ
            << " state-action pairs differ; largest measure difference " << measure_gap << "\n";
}

// Region determinism and the region reader's ranges: the concave hull's vertex list and area are the
// same bytes whatever order the points come in (so for any thread count), and absurd coordinates or
// empty vertex lists are input errors.
#include <algorithm>
#include <random>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "seahop/base/errors.h"
#include "seahop/region/region.h"
#include "seahop/region/region_io.h"

using namespace seahop;

TEST(RegionHardening, ConcaveHullStartsAtItsSmallestVertexForAnyInputOrder) {
  std::vector<Point2> pts;  // an L-shaped grid with a jitter: a non-convex hull with many vertices
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> jitter(-0.01, 0.01);
  for (int i = 0; i < 30; ++i)
    for (int j = 0; j < 30; ++j)
      if (i < 12 || j < 12) pts.emplace_back(0.1 * i + jitter(gen), 0.1 * j + jitter(gen));
  const Region a = Region::concave_hull(pts);
  ASSERT_FALSE(a.empty());
  const std::string ref = to_json(a).dump();
  for (int trial = 0; trial < 5; ++trial) {
    std::shuffle(pts.begin(), pts.end(), gen);
    const Region b = Region::concave_hull(pts);
    EXPECT_EQ(to_json(b).dump(), ref) << "trial " << trial;
    EXPECT_EQ(b.area(), a.area());  // bit-identical, not just close
  }
  const auto& ring = a.boundary();
  EXPECT_EQ(*std::min_element(ring.begin(), ring.end()), ring.front());
}

TEST(RegionHardening, ReaderRejectsAbsurdCoordinates) {
  EXPECT_THROW(parse_region_text(R"({"vertices": [[0, 0], [1e200, 0], [0, 1]]})", "r.json"), InputError);
  EXPECT_THROW(parse_region_text(R"({"vertices": [[0, 0], [1, 0]], "x": )", "r.json"), InputError);
  const Region r = parse_region_text(R"({"vertices": [[0, 0], [1, 0], [0, 1]]})", "r.json");
  EXPECT_DOUBLE_EQ(r.area(), 0.5);
}

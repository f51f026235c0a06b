// `region compare` of polygons with many vertices: the exact kernel's sums stay shallow (region/src/
// boolean.cpp), so the work needs no more stack than a small polygon's. Run here with a 128 KiB stack,
// where the areas summed as one chain per ring (6000 terms deep) overflowed it, as 300,000 vertices
// overflowed the usual 8 MiB.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <fstream>
#include <iomanip>

#include <nlohmann/json.hpp>

#include "cli_run.h"

namespace {

// A regular n-gon inscribed in the ellipse with centre (cx, cy) and semi-axes a, b, turned by phase.
std::string ngon_file(const std::string& path, int n, double cx, double cy, double a, double b, double phase) {
  std::ofstream out(path);
  out << std::setprecision(17) << "{\"vertices\": [";
  for (int i = 0; i < n; ++i) {
    const double t = 2 * M_PI * i / n + phase;
    out << (i ? "," : "") << "[" << cx + a * std::cos(t) << "," << cy + b * std::sin(t) << "]";
  }
  out << "]}\n";
  return path;
}

}  // namespace

TEST(CliRegionLarge, ManyVerticesNeedNoDeepStack) {
  const std::string d = fresh_dir("region_large");
  const int n = 6000;
  const double a = 0.5, b = 0.2;
  const std::string p = ngon_file(d + "/a.json", n, 1.0, 0.7, a, b, 0.0);
  const std::string q = ngon_file(d + "/b.json", n, 1.05, 0.7, a, b, 0.1);
  const CliResult r = run_seahop("region compare " + p + " " + q, "ulimit -s 128 && ");
  ASSERT_EQ(r.code, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["status"], "ok");
  // The n-gon's area is n/2 a b sin(2 pi / n); both are the same n-gon, moved and turned.
  const double area = n / 2.0 * a * b * std::sin(2 * M_PI / n);
  EXPECT_NEAR(j["area_a"].get<double>(), area, 1e-12 * area);
  EXPECT_NEAR(j["area_b"].get<double>(), area, 1e-12 * area);
  // Each operand is its part inside the other plus its part outside it: three Boolean results that agree.
  const double inter = j["intersection_area"].get<double>();
  EXPECT_GT(inter, 0.5 * area);
  EXPECT_LT(inter, area);
  EXPECT_NEAR(inter + j["a_not_in_b_area"].get<double>(), area, 1e-12 * area);
  EXPECT_NEAR(inter + j["b_not_in_a_area"].get<double>(), area, 1e-12 * area);
  // Against itself: everything inside, nothing outside, no distance.
  const CliResult same = run_seahop("region compare " + p + " " + p, "ulimit -s 128 && ");
  ASSERT_EQ(same.code, 0) << same.err;
  const nlohmann::json k = nlohmann::json::parse(same.out);
  EXPECT_NEAR(k["intersection_area"].get<double>(), area, 1e-12 * area);
  EXPECT_EQ(k["a_not_in_b_area"].get<double>(), 0.0);
  EXPECT_EQ(k["hausdorff_distance"].get<double>(), 0.0);
}

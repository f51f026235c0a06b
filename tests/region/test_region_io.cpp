// Region JSON round trips, the three file layouts `seahop region compare` reads, and its bad-input messages.
#include <cstdio>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <unistd.h>

#include "seahop/base/errors.h"
#include "seahop/region/region_io.h"

namespace seahop {
namespace {

using nlohmann::json;

// The InputError message for `fn`, or "" if it did not throw one.
template <class F>
std::string input_error(F fn) {
  try {
    fn();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string temp_file(const std::string& name, const std::string& content) {
  const std::string path = ::testing::TempDir() + "seahop_region_" + std::to_string(::getpid()) + "_" + name;
  std::ofstream(path) << content;
  return path;
}

TEST(RegionJson, RoundTripOfAPolygon) {
  const Region r = Region::from_polygon({{0.1, 0.2}, {1.3, 0.2}, {0.7, 1.9}});
  const json j = to_json(r);
  EXPECT_EQ(j["vertices"].size(), 3u);
  EXPECT_DOUBLE_EQ(j["area"].get<double>(), r.area());
  EXPECT_FALSE(j.contains("status"));
  EXPECT_FALSE(j.contains("alpha"));
  const Region back = region_from_json(json::parse(j.dump()), "test");
  EXPECT_EQ(back.boundary(), r.boundary());
  EXPECT_EQ(back.area(), r.area());
}

TEST(RegionJson, RoundTripKeepsAlphaHolesPiecesAndStatus) {
  std::vector<Point2> pts;
  for (int i = 0; i <= 10; ++i)
    for (int k = 0; k <= 10; ++k)
      if (i <= 5 || k <= 5) pts.emplace_back(0.1 * i, 0.1 * k);
  const Region concave = Region::concave_hull(pts);
  const Region back = region_from_json(json::parse(to_json(concave).dump()), "test");
  ASSERT_TRUE(back.alpha().has_value());
  EXPECT_EQ(*back.alpha(), *concave.alpha());
  EXPECT_EQ(back.boundary(), concave.boundary());

  const Region holed = union_of(difference(Region::from_polygon({{0, 0}, {4, 0}, {4, 4}, {0, 4}}),
                                           Region::from_polygon({{1, 1}, {2, 1}, {2, 2}, {1, 2}})),
                                Region::from_polygon({{5, 0}, {6, 0}, {6, 1}}));
  const json hj = to_json(holed);
  ASSERT_TRUE(hj.contains("pieces"));
  const Region holed_back = region_from_json(json::parse(hj.dump()), "test");
  EXPECT_EQ(holed_back.area(), 15.0 + 0.5);
  EXPECT_EQ(holed_back.pieces().size(), 2u);
  EXPECT_FALSE(holed_back.contains(1.5, 1.5));

  const json ej = to_json(Region::concave_hull({{0, 0}, {1, 1}, {2, 2}}));
  EXPECT_EQ(ej["status"], "collinear");
  EXPECT_EQ(ej["area"], 0.0);
  EXPECT_TRUE(ej["vertices"].empty());
  EXPECT_EQ(region_from_json(ej, "test").status(), RegionStatus::collinear);
}

TEST(RegionJson, BadInputNamesSourceAndKey) {
  EXPECT_EQ(input_error([] { region_from_json(json::parse(R"({"area": 1})"), "a.json"); }),
            "a.json: key 'vertices': missing");
  EXPECT_EQ(input_error([] { region_from_json(json::parse(R"({"vertices": [[0, 0], [1, "x"]]})"), "a.json", "boundary"); }),
            "a.json: key 'boundary.vertices[1]': expected an array of [x, y] pairs of finite numbers");
  EXPECT_EQ(input_error([] { region_from_json(json::parse(R"({"vertices": 3})"), "a.json"); }),
            "a.json: key 'vertices': expected an array of [x, y] pairs of finite numbers");
  EXPECT_NE(input_error([] { region_from_json(json::parse(R"({"vertices": [[0,0],[1,1],[1,0],[0,1]]})"), "a.json"); })
                .find("a.json: key 'vertices': not a simple polygon"),
            std::string::npos);
  EXPECT_NE(input_error([] { region_from_json(json::parse(R"({"vertices": [], "status": "bad"})"), "a.json"); })
                .find("a.json: key 'status'"),
            std::string::npos);
}

TEST(RegionFiles, ReadsTheThreeLayouts) {
  const json square = {{"vertices", {{0, 0}, {1, 0}, {1, 1}, {0, 1}}}, {"area", 1.0}};
  const json tri = {{"vertices", {{0, 0}, {2, 0}, {0, 2}}}, {"area", 2.0}, {"alpha", 0.01}};
  const json fam = {{"convex_hull", square}, {"concave_hull", tri}};
  const json families = {
      {"preset", "initial"},
      {"families",
       {{"unit", {{"no_limit", {{"concave_hull", square}}}, {"limit", {{"convex_hull", square}}}}},
        {"accel", {{"no_limit", fam}, {"limit", {{"concave_hull", {{"area", 1.0}}}}}}}}}};
  EXPECT_EQ(region_from_document(families, "r.json").area(), 2.0);  // accel, no_limit, concave hull
  EXPECT_EQ(*region_from_document(families, "r.json").alpha(), 0.01);
  EXPECT_EQ(region_from_document(families, "r.json", {"unit", "no_limit"}).area(), 1.0);
  EXPECT_EQ(region_from_document({{"boundary", square}, {"solves", json::array()}}, "b.json").area(), 1.0);
  EXPECT_EQ(region_from_document(tri, "plain.json").area(), 2.0);

  EXPECT_EQ(input_error([&] { region_from_document(families, "r.json", {"ramp", "no_limit"}); }),
            "r.json: key 'families.ramp': missing");
  EXPECT_EQ(input_error([&] { region_from_document(families, "r.json", {"unit", "limit"}); }),
            "r.json: key 'families.unit.limit.concave_hull': missing");
  EXPECT_EQ(input_error([&] { region_from_document(families, "r.json", {"accel", "limit"}); }),
            "r.json: key 'families.accel.limit.concave_hull.vertices': missing");
  EXPECT_NE(input_error([] { region_from_document(json{{"x", 1}}, "o.json"); }).find("o.json: key 'boundary': missing"),
            std::string::npos);
}

TEST(RegionFiles, MissingAndMalformedFiles) {
  const std::string missing = ::testing::TempDir() + "seahop_no_such_region.json";
  EXPECT_EQ(input_error([&] { read_region_file(missing); }), missing + ": cannot open region file: no such file");
  const std::string bad = temp_file("bad.json", "{\"vertices\": [[0, 0], ");
  EXPECT_EQ(input_error([&] { read_region_file(bad); }).rfind(bad + ": not valid JSON", 0), 0u);
  const std::string huge = temp_file("huge.json", R"({"vertices": [[0, 0], [1e400, 1], [1, 0]]})");
  EXPECT_EQ(input_error([&] { read_region_file(huge); }).rfind(huge + ": not valid JSON", 0), 0u);
  const std::string good = temp_file("good.json", R"({"boundary": {"vertices": [[0,0],[3,0],[3,1]], "area": 1.5}})");
  EXPECT_EQ(read_region_file(good).area(), 1.5);
  std::remove(bad.c_str());
  std::remove(huge.c_str());
  std::remove(good.c_str());
}

TEST(RegionCompareJson, KeysAndNullForEmpty) {
  const Region a = Region::from_polygon({{0, 0}, {1, 0}, {1, 1}, {0, 1}});
  const json j = to_json(compare_regions(a, Region()));
  for (const char* key : {"area_a", "area_b", "intersection_area", "a_not_in_b_area", "b_not_in_a_area"})
    EXPECT_TRUE(j[key].is_number()) << key;
  EXPECT_EQ(j["a_not_in_b_area"], 1.0);
  EXPECT_TRUE(j["hausdorff_distance"].is_null());  // infinite: one region is empty
}

}  // namespace
}  // namespace seahop

// A value that could not be computed is null only beside a status that says so: under status ok a key is
// there with a number or a string, or it is left out (docs/json.md). Checked on the outputs that used to
// carry such nulls: the centre and probe solves of `reach --method ocp` (no error estimate) and `deadbeat`
// edges at the search limit (nothing searched beyond them).
#include <gtest/gtest.h>
#include <unistd.h>

#include <nlohmann/json.hpp>

#include "cli_run.h"

namespace {

// Paths of the nulls whose nearest enclosing status (of the object itself or above it) is "ok".
void nulls_under_ok(const nlohmann::json& j, const std::string& path, bool ok, std::vector<std::string>* out) {
  if (j.is_object()) {
    if (j.contains("status") && j["status"].is_string()) ok = j["status"] == "ok";
    for (auto it = j.begin(); it != j.end(); ++it) nulls_under_ok(*it, path + "." + it.key(), ok, out);
  } else if (j.is_array()) {
    for (size_t i = 0; i < j.size(); ++i) nulls_under_ok(j[i], path + "[" + std::to_string(i) + "]", ok, out);
  } else if (j.is_null() && ok) {
    out->push_back(path);
  }
}

std::vector<std::string> nulls_under_ok(const nlohmann::json& j) {
  std::vector<std::string> out;
  nulls_under_ok(j, "", false, &out);
  return out;
}

void expect_finite_text(const std::string& text) {
  for (const char* bad : {"NaN", "Infinity"})  // what a JSON writer that let them through would print
    EXPECT_EQ(text.find(bad), std::string::npos) << bad;
}

}  // namespace

TEST(CliNoNull, OcpCentreAndProbeSolvesLeaveTheErrorEstimateOut) {
  const std::string d = fresh_dir("no_null_ocp");
  const CliResult r = run_seahop("reach --method ocp --points 6 --intervals 12 --limits accel --preset new "
                                 "--spring-limit off --compare-grid 5x5 --step-length off --threads 2 --out " + d);
  ASSERT_EQ(r.code, 0) << r.err;
  const std::string text = slurp(d + "/boundary.json");
  expect_finite_text(text);
  const nlohmann::json j = nlohmann::json::parse(text);
  ASSERT_EQ(j["status"], "ok");
  EXPECT_EQ(nulls_under_ok(j), std::vector<std::string>{});
  int centre = 0, probes = 0, estimated = 0;
  for (const auto& s : j["solves"]) {
    if (s["role"] == "center") ++centre;
    if (s["role"] == "probe") ++probes;
    if (s["role"] == "center" || s["role"] == "probe") {
      EXPECT_FALSE(s.contains("error_estimate")) << s.dump();
    }
    if (s.contains("error_estimate")) {
      ++estimated;
      EXPECT_TRUE(s["error_estimate"].is_number()) << s.dump();
    }
  }
  EXPECT_EQ(centre, 1);
  EXPECT_GT(probes, 0);
  // The vertices keep theirs: every ray vertex of the polygon has one.
  EXPECT_GT(estimated, 0);
  for (const auto& e : j["boundary"]["error_estimate"]) EXPECT_TRUE(e.is_number());
}

TEST(CliNoNull, DeadbeatEdgesAtTheSearchLimitHaveNoStatusBeyondThem) {
  // xdot = 0: any drop is absorbed up to the search limit, the rise is bounded.
  const CliResult a = run_seahop("deadbeat --target 0,0.7 --dh-count 3 --json");
  ASSERT_EQ(a.code, 0) << a.err;
  expect_finite_text(a.out);
  const nlohmann::json j = nlohmann::json::parse(a.out);
  ASSERT_EQ(j["status"], "ok");
  EXPECT_EQ(nulls_under_ok(j), std::vector<std::string>{});
  EXPECT_TRUE(j["dh_min_at_search_limit"].get<bool>());
  EXPECT_FALSE(j.contains("beyond_dh_min"));
  EXPECT_FALSE(j["dh_max_at_search_limit"].get<bool>());
  EXPECT_TRUE(j["beyond_dh_max"].is_string());
  // A search limit smaller than either edge: both edges are the limit, neither has a status beyond it.
  const CliResult b = run_seahop("deadbeat --search-limit 0.001 --dh-count 3 --json");
  ASSERT_EQ(b.code, 0) << b.err;
  const nlohmann::json k = nlohmann::json::parse(b.out);
  ASSERT_EQ(k["status"], "ok");
  EXPECT_EQ(nulls_under_ok(k), std::vector<std::string>{});
  EXPECT_TRUE(k["dh_min_at_search_limit"].get<bool>());
  EXPECT_TRUE(k["dh_max_at_search_limit"].get<bool>());
  EXPECT_FALSE(k.contains("beyond_dh_min"));
  EXPECT_FALSE(k.contains("beyond_dh_max"));
  EXPECT_DOUBLE_EQ(k["dh_max"].get<double>(), 0.001);
}

// `seahop region compare A.json B.json`: areas, overlap and Hausdorff distance of two region files.
// A thin wrapper: reading is read_region_file, the numbers are compare_regions (reach/region*.h).
#include <iostream>
#include <memory>

#include "commands.h"
#include "common.h"
#include "seahop/base/errors.h"
#include "seahop/base/io.h"
#include "seahop/base/provenance.h"
#include "seahop/base/validate.h"
#include "seahop/region/region_io.h"

namespace seahop::cli {
namespace {

struct CompareOptions {
  std::string file_a, file_b;
  RegionSelector select;
  std::string family_b, limit_b;  // empty: as for A
};

}  // namespace

void add_region_commands(CLI::App& app) {
  auto* region = app.add_subcommand("region", "planar apex regions: compare region files (areas, overlap, Hausdorff distance)");
  region->require_subcommand(1);

  auto opts = std::make_shared<CompareOptions>();
  auto* cmp = region->add_subcommand(
      "compare",
      "Print, as JSON, the areas of regions A and B, the area of their intersection, the areas of A not in B and "
      "B not in A, and the Hausdorff distance between their boundaries. A file is an OCP boundary.json "
      "('boundary'), a sampled-families region.json ('families'; the concave hull selected by --family and "
      "--limit is used) or a plain {\"vertices\": [[x, y], ...]} object; region_a and region_b say which "
      "layout, family, limit and hull each file gave.");
  cmp->add_option("A", opts->file_a, "first region file")->required();
  cmp->add_option("B", opts->file_b, "second region file")->required();
  cmp->add_option("--family", opts->select.family, "family taken from a region.json")
      ->check(CLI::IsMember({"unit", "ramp", "accel"}))
      ->capture_default_str();
  cmp->add_option("--limit", opts->select.limit, "spring-limit setting taken from a region.json")
      ->check(CLI::IsMember({"no_limit", "limit"}))
      ->capture_default_str();
  cmp->add_option("--family-b", opts->family_b, "family taken from B if it is a region.json (default: --family)")
      ->check(CLI::IsMember({"unit", "ramp", "accel"}));
  cmp->add_option("--limit-b", opts->limit_b, "spring-limit setting taken from B (default: --limit)")
      ->check(CLI::IsMember({"no_limit", "limit"}));
  cmp->callback([opts] {
    RegionSelector select_b = opts->select;
    if (!opts->family_b.empty()) select_b.family = opts->family_b;
    if (!opts->limit_b.empty()) select_b.limit = opts->limit_b;
    nlohmann::json source_a, source_b;  // which family, limit and hull each file gave
    const Region a = read_region_file(opts->file_a, opts->select, &source_a);
    const Region b = read_region_file(opts->file_b, select_b, &source_b);
    // An empty operand makes every number trivially 0 (or the distance infinite): say so, with why it is empty.
    nlohmann::json j = to_json(compare_regions(a, b));
    const char* status = a.empty() && b.empty() ? "both_empty" : a.empty() ? "a_empty" : b.empty() ? "b_empty" : "ok";
    j["status"] = status;
    auto why = [](const Region& r) -> std::string {
      return !r.empty() ? "ok" : r.status() == RegionStatus::ok ? "empty" : to_string(r.status());
    };
    j["region_a_status"] = why(a);
    j["region_b_status"] = why(b);
    source_a["file"] = printable(opts->file_a, 4096);  // a file name need not be UTF-8, JSON text must
    source_b["file"] = printable(opts->file_b, 4096);
    j["region_a"] = source_a;
    j["region_b"] = source_b;
    if (a.empty() || b.empty())
      cli_stderr() << "note: region " << (a.empty() && b.empty() ? "A and B are" : a.empty() ? "A is" : "B is")
                << " empty (status " << status << "): areas are 0 and the Hausdorff distance is "
                << (a.empty() && b.empty() ? "0" : "infinite (null)") << "\n";
    print_json_result(with_provenance(j));
  });
}

}  // namespace seahop::cli

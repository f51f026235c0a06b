#pragma once
// Regions as JSON, and reading the region files other commands write (docs/regions.md lists the layouts).
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "seahop/region/region.h"

namespace seahop {

// {"vertices": [[x, y], ...], "area": A} with the outer ring of the largest piece; plus "pieces":
// [{"outer": [...], "holes": [[...], ...]}, ...] when there are several pieces or holes; "alpha" for a
// concave hull; "status" when not ok.
nlohmann::json to_json(const Region& r);
nlohmann::json to_json(const RegionComparison& c);

// Inverse of to_json (reads "pieces" if present, else "vertices"; "area" is recomputed, not trusted).
// Throws InputError "<source>: key '<key>': <what was expected>" for missing keys, non-numeric vertices,
// an unknown status or a polygon that is not simple. `key_prefix` names where `j` sits in its file.
Region region_from_json(const nlohmann::json& j, const std::string& source, const std::string& key_prefix = "");

// Which region of a sampled-families file (`seahop reach` region.json) to take.
struct RegionSelector {
  std::string family = "accel";   // unit | ramp | accel
  std::string limit = "no_limit";  // no_limit | limit
};

// A region from any of the three file layouts: an OCP boundary.json ("boundary"), a sampled-families
// region.json ("families" -> family -> limit -> "concave_hull"), or a plain region object ("vertices").
Region region_from_document(const nlohmann::json& doc, const std::string& source, const RegionSelector& sel = {});
// What region_from_document takes from `doc`, for a reader who compares regions: {"layout": "families" |
// "boundary" | "vertices", "key" (where in the file), "family", "limit" (no_limit | limit: the spring
// limit), "hull" (concave, with its "alpha"), "limits" (an OCP boundary's limit set)}, each of the last
// four only where it applies. Call it on a document region_from_document has read.
nlohmann::json region_source(const nlohmann::json& doc, const RegionSelector& sel);
// Reads and parses `path`, then region_from_document. Throws InputError naming the file (and key). With
// `source`, also region_source of the file.
Region read_region_file(const std::string& path, const RegionSelector& sel = {}, nlohmann::json* source = nullptr);
// The same from text already read (`source` names it in messages; for tests and the fuzz target).
Region parse_region_text(const std::string& text, const std::string& source, const RegionSelector& sel = {},
                         nlohmann::json* what = nullptr);

}  // namespace seahop

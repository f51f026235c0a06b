// Regions as JSON and the region files of `seahop reach` (sampled families and OCP boundaries).
#include "seahop/region/region_io.h"

#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "seahop/base/errors.h"
#include "seahop/base/input_file.h"
#include "seahop/base/io.h"
#include "seahop/base/validate.h"
#include "region_internal.h"

namespace seahop {
namespace {

using nlohmann::json;

json ring_json(const Ring& ring) {
  json a = json::array();
  for (const auto& [x, y] : ring) a.push_back({x, y});
  return a;
}

[[noreturn]] void fail(const std::string& source, const std::string& key, const std::string& what) {
  throw InputError(source + ": key '" + key + "': " + what);
}

std::string join_key(const std::string& prefix, const std::string& key) {
  return prefix.empty() ? key : prefix + "." + key;
}

const json& member(const json& j, const std::string& key, const std::string& source, const std::string& prefix) {
  if (!j.is_object()) fail(source, prefix.empty() ? "(top level)" : prefix, "expected a JSON object");
  const auto it = j.find(key);
  if (it == j.end()) fail(source, join_key(prefix, key), "missing");
  return *it;
}

Ring ring_from_json(const json& j, const std::string& source, const std::string& key) {
  const char* expected = "expected an array of [x, y] pairs of finite numbers";
  if (!j.is_array()) fail(source, key, expected);
  Ring ring;
  for (size_t i = 0; i < j.size(); ++i) {
    const json& v = j[i];
    if (!v.is_array() || v.size() != 2 || !v[0].is_number() || !v[1].is_number())
      fail(source, key + "[" + std::to_string(i) + "]", expected);
    // Apex states are metres and m/s: a coordinate beyond 1e6 is a corrupt file, and its area would overflow.
    const Range coordinate{-1e6, 1e6, ""};
    const double x = v[0].get<double>(), y = v[1].get<double>();
    if (!coordinate.contains(x) || !coordinate.contains(y))
      fail(source, key + "[" + std::to_string(i) + "]", "coordinate " + format_value(coordinate.contains(x) ? y : x) +
                                                          ": expected values in " + coordinate.text());
    ring.emplace_back(x, y);
  }
  return ring;
}

}  // namespace

json to_json(const Region& r) {
  json j;
  j["vertices"] = ring_json(r.boundary());
  j["area"] = finite_or_null(r.area());
  if (r.pieces().size() > 1 || (!r.empty() && !r.pieces()[0].holes.empty())) {
    json pieces = json::array();
    for (const auto& piece : r.pieces()) {
      json holes = json::array();
      for (const auto& h : piece.holes) holes.push_back(ring_json(h));
      pieces.push_back({{"outer", ring_json(piece.outer)}, {"holes", holes}});
    }
    j["pieces"] = pieces;
  }
  if (r.alpha()) j["alpha"] = finite_or_null(*r.alpha());
  if (r.status() != RegionStatus::ok) j["status"] = to_string(r.status());
  return j;
}

json to_json(const RegionComparison& c) {
  return {{"area_a", finite_or_null(c.area_a)},
          {"area_b", finite_or_null(c.area_b)},
          {"intersection_area", finite_or_null(c.intersection_area)},
          {"a_not_in_b_area", finite_or_null(c.a_not_in_b_area)},
          {"b_not_in_a_area", finite_or_null(c.b_not_in_a_area)},
          {"hausdorff_distance", finite_or_null(c.hausdorff_distance)}};  // null: one region is empty
}

Region region_from_json(const json& j, const std::string& source, const std::string& prefix) {
  RegionStatus status = RegionStatus::ok;
  if (j.is_object() && j.contains("status")) {
    const json& s = j["status"];
    if (!s.is_string() || !region_status_from_string(s.get<std::string>().c_str(), &status))
      fail(source, join_key(prefix, "status"),
           "expected one of ok, empty_input, too_few_points, collinear, all_failed, empty_spring_travel_exceeded, "
           "not_simple");
  }
  std::optional<double> alpha;
  if (j.is_object() && j.contains("alpha") && !j["alpha"].is_null()) {
    if (!j["alpha"].is_number()) fail(source, join_key(prefix, "alpha"), "expected a number");
    alpha = j["alpha"].get<double>();
  }

  Region r;
  if (j.is_object() && j.contains("pieces")) {
    const std::string key = join_key(prefix, "pieces");
    const json& pj = j["pieces"];
    if (!pj.is_array()) fail(source, key, "expected an array of {\"outer\": [...], \"holes\": [[...], ...]}");
    std::vector<RegionPiece> pieces;
    for (size_t i = 0; i < pj.size(); ++i) {
      const std::string pk = key + "[" + std::to_string(i) + "]";
      RegionPiece piece{ring_from_json(member(pj[i], "outer", source, pk), source, pk + ".outer"), {}};
      if (pj[i].contains("holes")) {
        const json& hj = pj[i]["holes"];
        if (!hj.is_array()) fail(source, pk + ".holes", "expected an array of rings");
        for (size_t h = 0; h < hj.size(); ++h)
          piece.holes.push_back(ring_from_json(hj[h], source, pk + ".holes[" + std::to_string(h) + "]"));
      }
      pieces.push_back(std::move(piece));
    }
    r = pieces.empty() ? Region() : Region::from_pieces(pieces);
    if (r.status() != RegionStatus::ok) fail(source, key, "a ring is not a simple polygon");
  } else {
    const std::string key = join_key(prefix, "vertices");
    const Ring ring = ring_from_json(member(j, "vertices", source, prefix), source, key);
    if (!ring.empty()) {
      r = Region::from_polygon(ring);
      if (r.status() != RegionStatus::ok)
        fail(source, key, std::string("not a simple polygon (") + to_string(r.status()) + ")");
    }
  }
  // A stored failure status only makes sense for an empty region; keep it so round trips are faithful.
  if (r.empty() && status != RegionStatus::ok) return Region::empty(status);
  return alpha && !r.empty() ? RegionBuilder::make(r.pieces(), r.area(), alpha) : r;
}

Region region_from_document(const json& doc, const std::string& source, const RegionSelector& sel) {
  if (!doc.is_object()) fail(source, "(top level)", "expected a JSON object with 'boundary', 'families' or 'vertices'");
  if (doc.contains("boundary")) return region_from_json(doc["boundary"], source, "boundary");
  if (doc.contains("families")) {
    const json& fam = member(member(doc, "families", source, ""), sel.family, source, "families");
    const std::string key = "families." + sel.family;
    const json& lim = member(fam, sel.limit, source, key);
    const std::string lkey = key + "." + sel.limit;
    return region_from_json(member(lim, "concave_hull", source, lkey), source, lkey + ".concave_hull");
  }
  if (doc.contains("vertices") || doc.contains("pieces")) return region_from_json(doc, source, "");
  fail(source, "boundary", "missing (expected an OCP boundary.json with 'boundary', a region.json with "
                           "'families', or a region object with 'vertices')");
}

json region_source(const json& doc, const RegionSelector& sel) {
  json s = {{"layout", "vertices"}, {"key", "(top level)"}};  // a key that does not apply is left out
  if (doc.contains("boundary")) {  // the OCP boundary: any motion within its limit set
    s["layout"] = s["key"] = "boundary";
    if (doc.contains("limits")) s["limits"] = doc["limits"];
    if (doc.contains("spring_limit") && doc["spring_limit"].is_string())
      s["limit"] = doc["spring_limit"] == "on" ? "limit" : "no_limit";
  } else if (doc.contains("families")) {
    s["layout"] = "families";
    s["key"] = "families." + sel.family + "." + sel.limit + ".concave_hull";
    s["family"] = sel.family;
    s["limit"] = sel.limit;
    s["hull"] = "concave";
    const json& hull = doc["families"][sel.family][sel.limit]["concave_hull"];
    if (hull.contains("alpha")) s["alpha"] = hull["alpha"];
  }
  return s;
}

Region read_region_file(const std::string& path, const RegionSelector& sel, json* source) {
  return parse_region_text(read_input_file(path, "region file"), path, sel, source);
}

Region parse_region_text(const std::string& text, const std::string& source, const RegionSelector& sel, json* what) {
  const std::string path = printable(source, 200);
  json doc;
  try {
    doc = json::parse(text);
  } catch (const json::exception& e) {  // syntax errors, and numbers out of range such as 1e400
    throw InputError(path + ": not valid JSON: " + printable(e.what(), 200));
  }
  Region r = region_from_document(doc, path, sel);
  if (what) *what = region_source(doc, sel);
  return r;
}

}  // namespace seahop

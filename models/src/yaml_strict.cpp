#include "seahop/models/yaml_strict.h"

#include <set>
#include <vector>

#include "seahop/models/errors.h"
#include "seahop/models/validate.h"

namespace seahop {
namespace {

// Aliases share nodes, so a small file can expand to an exponential tree ("billion laughs"): count visits.
constexpr long kMaxNodes = 200000;
constexpr int kMaxDepth = 64;

void check_node(const YAML::Node& n, const std::string& path, int depth, long* visited) {
  if (++*visited > kMaxNodes) throw InputError(path + ": YAML expands to more than 200000 nodes (aliases?)");
  if (depth > kMaxDepth) throw InputError(path + ":" + yaml_line(n) + ": YAML nested deeper than 64 levels");
  if (n.IsMap()) {
    std::set<std::string> keys;
    for (const auto& kv : n) {
      if (!kv.first.IsScalar())
        throw InputError(path + ":" + yaml_line(kv.first) + ": a complex or empty key: expected a plain key");
      if (!keys.insert(kv.first.Scalar()).second)
        throw InputError(path + ":" + yaml_line(kv.first) + ": key '" + printable(kv.first.Scalar()) +
                         "' appears twice (expected each key once)");
      check_node(kv.second, path, depth + 1, visited);
    }
  } else if (n.IsSequence()) {
    for (const auto& item : n) check_node(item, path, depth + 1, visited);
  }
}

}  // namespace

std::string yaml_line(const YAML::Node& n) { return std::to_string(n.Mark().line + 1); }

YAML::Node load_yaml_strict(const std::string& text, const std::string& path) {
  std::vector<YAML::Node> docs;
  try {
    docs = YAML::LoadAll(text);
    if (docs.size() > 1)
      throw InputError(path + ":" + yaml_line(docs[1]) + ": a second YAML document: expected exactly one");
    if (docs.empty()) return YAML::Node();
    long visited = 0;
    check_node(docs[0], path, 0, &visited);
  } catch (const YAML::Exception& e) {
    throw InputError(path + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + printable(e.msg, 200));
  }
  return docs[0];
}

}  // namespace seahop

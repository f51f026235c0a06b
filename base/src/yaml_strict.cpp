#include "seahop/base/yaml_strict.h"

#include <set>
#include <sstream>
#include <vector>

#include <yaml-cpp/eventhandler.h>

#include "seahop/base/errors.h"
#include "seahop/base/validate.h"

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

// Counts documents without building them. YAML::LoadAll is not used: on some malformed inputs (",L*")
// yaml-cpp 0.7's parser reports a new document forever without consuming input (found by the fuzz target),
// so documents are counted with a bounded number of HandleNextDocument calls instead.
struct IgnoreEvents : YAML::EventHandler {
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t, const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}
};

// Whether `text` holds a second document: at most two HandleNextDocument calls, whatever the input.
bool has_second_document(const std::string& text) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  IgnoreEvents ignore;
  return parser.HandleNextDocument(ignore) && parser.HandleNextDocument(ignore);
}

}  // namespace

std::string yaml_line(const YAML::Node& n) { return std::to_string(n.Mark().line + 1); }

YAML::Node load_yaml_strict(const std::string& text, const std::string& path) {
  std::vector<YAML::Node> docs;
  try {
    docs.push_back(YAML::Load(text));
    if (has_second_document(text)) throw InputError(path + ": a second YAML document ('---'): expected exactly one");
    long visited = 0;
    check_node(docs[0], path, 0, &visited);
  } catch (const YAML::Exception& e) {
    throw InputError(path + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + printable(e.msg, 200));
  }
  return docs[0];
}

}  // namespace seahop

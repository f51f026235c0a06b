#include "seahop/base/yaml_strict.h"

#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <yaml-cpp/eventhandler.h>

#include "seahop/base/errors.h"
#include "seahop/base/validate.h"

namespace seahop {
namespace {

// The nodes a file may hold (as written, and again as expanded through its aliases: aliases share nodes, so
// a small file can expand to an exponential tree, the "billion laughs").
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

// Counts the nodes of the text as the parser reads them, before any tree is built: a large file (a 62 MiB
// config of 5.5 million keys) is refused after its first 200000 nodes instead of after building them all,
// and nesting is refused at the level it passes 64.
struct CountNodes : YAML::EventHandler {
  std::string path;
  long nodes = 0;
  int depth = 0;
  explicit CountNodes(std::string p) : path(std::move(p)) {}
  void node(const YAML::Mark& m) {
    if (++nodes > kMaxNodes)
      throw InputError(path + ":" + std::to_string(m.line + 1) + ": more than " + std::to_string(kMaxNodes) +
                       " YAML nodes (keys, values, lists, mappings): expected a small file");
  }
  void open(const YAML::Mark& m) {
    node(m);
    if (++depth > kMaxDepth)
      throw InputError(path + ":" + std::to_string(m.line + 1) + ": YAML nested deeper than " +
                       std::to_string(kMaxDepth) + " levels");
  }
  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t) override { node(m); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { node(m); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t, const std::string&) override { node(m); }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    open(m);
  }
  void OnSequenceEnd() override { --depth; }
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t, YAML::EmitterStyle::value) override {
    open(m);
  }
  void OnMapEnd() override { --depth; }
};

// Reads the text's events once, counting them (CountNodes), and says whether it holds a second document.
// YAML::LoadAll is not used: on some malformed inputs (",L*") yaml-cpp 0.7's parser reports a new document
// forever without consuming input (found by the fuzz target), so at most two HandleNextDocument calls are
// made, whatever the input.
bool count_nodes_and_documents(const std::string& text, const std::string& path) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  CountNodes count(path);
  return parser.HandleNextDocument(count) && parser.HandleNextDocument(count);
}

}  // namespace

std::string yaml_line(const YAML::Node& n) { return std::to_string(n.Mark().line + 1); }

YAML::Node load_yaml_strict(const std::string& text, const std::string& path) {
  std::vector<YAML::Node> docs;
  try {
    if (count_nodes_and_documents(text, path))
      throw InputError(path + ": a second YAML document ('---'): expected exactly one");
    docs.push_back(YAML::Load(text));
    long visited = 0;
    check_node(docs[0], path, 0, &visited);
  } catch (const YAML::Exception& e) {
    throw InputError(path + ":" + std::to_string(e.mark.line + 1) + ": malformed YAML: " + printable(e.msg, 200));
  }
  return docs[0];
}

}  // namespace seahop

// docs/json.md against what the commands write: every key a command writes (to the second level) is
// documented, and every documented key is written. Runs each command once with small settings.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <nlohmann/json.hpp>

#include "cli_run.h"

namespace {


struct DocSection {
  int depth = 2;
  std::vector<std::string> keys;  // as written in the doc ('?' suffix: optional, '.*': any member)
};

// The "```keys" blocks of docs/json.md, by the file name in the heading above them ("## `NAME` ...");
// the block "```keys common" applies to every file.
std::map<std::string, DocSection> read_doc(std::vector<std::string>* common) {
  std::ifstream in(kData + "/../../docs/json.md");
  EXPECT_TRUE(in) << "docs/json.md not found";
  std::map<std::string, DocSection> out;
  std::string line, name;
  DocSection* block = nullptr;
  bool in_common = false;
  while (std::getline(in, line)) {
    if (line.rfind("## `", 0) == 0) {
      name = line.substr(4, line.find('`', 4) - 4);
      continue;
    }
    if (line.rfind("```keys", 0) == 0) {
      in_common = line.find("common") != std::string::npos;
      if (!in_common) {
        EXPECT_FALSE(name.empty()) << "a keys block without a '## `FILE`' heading";
        block = &out[name];
        if (line.find("depth=1") != std::string::npos) block->depth = 1;
      }
      continue;
    }
    if (line.rfind("```", 0) == 0) {
      block = nullptr;
      in_common = false;
      continue;
    }
    std::istringstream ss(line);
    std::string key;
    if (!(ss >> key)) continue;
    if (in_common) common->push_back(key);
    else if (block) block->keys.push_back(key);
  }
  return out;
}

// Keys to the given depth: "a", "a.b" (object member), "a[].b" (members of a list of objects).
std::set<std::string> written_keys(const nlohmann::json& j, int depth) {
  std::set<std::string> out;
  for (auto it = j.begin(); it != j.end(); ++it) {
    out.insert(it.key());
    if (depth < 2) continue;
    if (it->is_object())
      for (auto c = it->begin(); c != it->end(); ++c) out.insert(it.key() + "." + c.key());
    if (it->is_array())
      for (const auto& e : *it)
        if (e.is_object())
          for (auto c = e.begin(); c != e.end(); ++c) out.insert(it.key() + "[]." + c.key());
  }
  return out;
}

bool matches(const std::string& doc, const std::string& key) {
  if (doc.size() > 2 && doc.compare(doc.size() - 2, 2, ".*") == 0) {
    const std::string prefix = doc.substr(0, doc.size() - 1);  // "a."
    return key.rfind(prefix, 0) == 0 && key.size() > prefix.size() && key.find('.', prefix.size()) == std::string::npos;
  }
  return doc == key;
}

std::string bare(std::string k) {
  if (!k.empty() && k.back() == '?') k.pop_back();
  return k;
}

nlohmann::json parse_file(const std::string& path) { return nlohmann::json::parse(slurp(path)); }

}  // namespace

TEST(CliJsonDocs, EveryWrittenKeyIsDocumentedAndEveryDocumentedKeyWritten) {
  const std::string d = ::testing::TempDir() + "json_docs_" + std::to_string(::getpid());
  std::map<std::string, nlohmann::json> files;
  auto run = [&](const std::string& args) {
    const CliResult r = run_seahop(args);
    EXPECT_EQ(r.code, 0) << args << "\n" << r.err;
    return r;
  };
  files["apex.json"] = nlohmann::json::parse(
      run("apex --preset initial --apex 1.0,0.7 --alpha-td neutral --motion accel --t0 0.05 --amp 0.08 --json").out);
  files["neutral.json"] = nlohmann::json::parse(run("neutral --preset initial --apex 1.0,0.7 --json").out);
  run("reach --grid 5x5 --motion unit --out " + d + "/reach");
  files["region.json"] = parse_file(d + "/reach/region.json");
  run("precompression --values 0.04,0.06 --grid 5x5 --out " + d + "/pc");
  files["precompression.json"] = parse_file(d + "/pc/precompression.json");
  run("reach --method ocp --points 8 --intervals 16 --limits accel --preset new --spring-limit off "
      "--compare-grid 9x9 --step-length off --tol 1e-3 --out " + d + "/ocp");
  files["boundary.json"] = parse_file(d + "/ocp/boundary.json");
  run("deadbeat --preset new --dh-count 3 --dh-range -0.02,0.02 --out " + d + "/db");
  files["deadbeat.json"] = parse_file(d + "/db/deadbeat.json");
  run("run --preset new --random-terrain 0.03 --steps 3 --seed 1 --out " + d + "/run");
  files["run.json"] = parse_file(d + "/run/run.json");
  run("viability --grid 7x7 --alpha 90:118:5 --family-grid 3x3 --terrain 0.05 --terrain-grid 3 --max-terrain "
      "--max-terrain-hi 0.1 --out " + d + "/via");
  files["viability.json"] = parse_file(d + "/via/viability.json");
  run("run --policy " + d + "/via/viability.json --steps 5 --out " + d + "/prun");
  files["policy_run.json"] = parse_file(d + "/prun/policy_run.json");
  run("symmetry --preset symmetry --grid 3x3 --out " + d + "/sym");
  files["symmetry.json"] = parse_file(d + "/sym/symmetry.json");
  files["design.json"] = nlohmann::json::parse(run("design spring --sprung-mass 6 --hop 0.25 --deflection 0.25").out);
  files["compare.json"] = nlohmann::json::parse(
      run("region compare " + d + "/reach/region.json " + d + "/reach/region.json --family unit").out);
  run("sysid simulate --drops 2 --added-masses 0,1.5 --duration 1.5 --seed 3 --out " + d + "/drops");
  files["truth.json"] = parse_file(d + "/drops/truth.json");
  run("sysid fit " + d + "/drops/manifest.yaml --out " + d + "/fit");
  files["fit.json"] = parse_file(d + "/fit/fit.json");
  run("hopper-b step --out " + d + "/step");
  files["step.json"] = parse_file(d + "/step/step.json");
  run("hopper-b bode --points 20 --out " + d + "/bode");
  files["bode.json"] = parse_file(d + "/bode/bode.json");
  run("hopper-b limits --out " + d + "/lim");
  files["limits.json"] = parse_file(d + "/lim/limits.json");

  std::vector<std::string> common;
  const auto doc = read_doc(&common);
  ASSERT_EQ(common.size(), 3u) << "the provenance keys";
  for (const auto& [name, j] : files) EXPECT_TRUE(doc.count(name)) << name << " is not documented in docs/json.md";
  for (const auto& [name, section] : doc) {
    ASSERT_TRUE(files.count(name)) << "docs/json.md documents " << name << ", which this test does not produce";
    const std::set<std::string> keys = written_keys(files[name], section.depth);
    std::vector<std::string> documented = section.keys;
    documented.insert(documented.end(), common.begin(), common.end());
    for (const std::string& k : keys) {
      bool found = false;
      for (const auto& dk : documented) found = found || matches(bare(dk), k);
      EXPECT_TRUE(found) << name << ": key '" << k << "' is written but not documented in docs/json.md";
    }
    for (const auto& dk : documented) {
      if (dk.back() == '?' || (dk.size() > 2 && dk.compare(dk.size() - 2, 2, ".*") == 0)) continue;
      EXPECT_TRUE(keys.count(dk)) << name << ": docs/json.md documents '" << dk << "', which is not written";
    }
  }
}

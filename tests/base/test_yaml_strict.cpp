// Strict YAML: each key once at every level, and the size of the node tree bounded while the text is read.
#include <gtest/gtest.h>

#include <string>

#include "seahop/base/errors.h"
#include "seahop/base/yaml_strict.h"
#include "../support/input_error_message.h"

using namespace seahop;
using test_support::message_of;

namespace {

std::string strict_error(const std::string& text) {
  return message_of([&] { load_yaml_strict(text, "spec.yaml"); });
}

}  // namespace

// yaml-cpp itself keeps both entries of a repeated key and a lookup finds the first: `vary: {k: [1000],
// k: [2000, 3000]}` would label designs with 1000 that ran 2000 and 3000. Every level is checked.
TEST(StrictYaml, ARepeatedKeyIsAnErrorAtEveryLevel) {
  EXPECT_EQ(strict_error("preset: new\nvary: {k: [1]}\npreset: initial\n"),
            "spec.yaml:3: key 'preset' appears twice (expected each key once)");
  EXPECT_EQ(strict_error("vary: {k: [1000], k: [2000, 3000]}\n"), "spec.yaml:1: key 'k' appears twice (expected each key once)");
  EXPECT_EQ(strict_error("options:\n  family_area:\n    grid: 7x7\n    grid: 9x9\n"),
            "spec.yaml:4: key 'grid' appears twice (expected each key once)");
  EXPECT_EQ(strict_error("logs:\n  - {file: a.csv, added_mass: 0}\n  - {file: b.csv, file: c.csv}\n"),
            "spec.yaml:3: key 'file' appears twice (expected each key once)");
  // The same key in two different mappings is no repetition.
  EXPECT_EQ(strict_error("a: {k: 1}\nb: {k: 2}\nc: [{k: 1}, {k: 2}]\n"), "");
}

// The count runs while the parser reads: the message names the line where the 200001st node stands (node 1
// is the root mapping, line i holds nodes 2i and 2i + 1), which a count over a finished tree could not.
TEST(StrictYaml, TheNodeCountStopsTheReadingAtItsLimit) {
  std::string text;
  for (int i = 1; i <= 150000; ++i) text += "k" + std::to_string(i) + ": 1\n";
  EXPECT_EQ(strict_error(text),
            "spec.yaml:100000: more than 200000 YAML nodes (keys, values, lists, mappings): expected a small file");
  std::string small;
  for (int i = 1; i <= 1000; ++i) small += "k" + std::to_string(i) + ": 1\n";
  EXPECT_EQ(load_yaml_strict(small, "spec.yaml").size(), 1000u);
}

TEST(StrictYaml, NestingIsBoundedWhereItIsWritten) {
  auto nested = [](int levels) { return "a: " + std::string(levels, '[') + std::string(levels, ']') + "\n"; };
  EXPECT_EQ(strict_error(nested(63)), "");                      // 64 levels with the root mapping
  EXPECT_EQ(strict_error(nested(64)), "spec.yaml:1: YAML nested deeper than 64 levels");
  EXPECT_EQ(strict_error(nested(100000)), "spec.yaml:1: YAML nested deeper than 64 levels");
}

TEST(StrictYaml, AliasExpansionIsStillBounded) {
  std::string text = "a: &a [1, 1, 1, 1, 1, 1, 1, 1, 1, 1]\n";
  for (char c = 'b'; c <= 'h'; ++c)
    text += std::string(1, c) + ": &" + c + " [*" + char(c - 1) + ", *" + char(c - 1) + ", *" + char(c - 1) + ", *" +
            char(c - 1) + ", *" + char(c - 1) + ", *" + char(c - 1) + ", *" + char(c - 1) + ", *" + char(c - 1) +
            ", *" + char(c - 1) + ", *" + char(c - 1) + "]\n";
  EXPECT_EQ(strict_error(text), "spec.yaml: YAML expands to more than 200000 nodes (aliases?)");
}

TEST(StrictYaml, OneDocumentOnly) {
  EXPECT_EQ(strict_error("k: 1\n---\nk: 2\n"), "spec.yaml: a second YAML document ('---'): expected exactly one");
  EXPECT_TRUE(load_yaml_strict("", "spec.yaml").IsNull());
}

#pragma once
// Strict YAML for every file seahop reads (configs, truths, manifests): one document, mappings with plain
// scalar keys that appear once. yaml-cpp itself accepts duplicate keys (the last wins), complex keys and
// several documents (all but the first ignored); each of those is a user mistake, so it is an error here.
// Include only from .cpp files: it brings yaml-cpp.
#include <string>

#include <yaml-cpp/yaml.h>

namespace seahop {

// Parses `text` (read from `path`, which names it in messages). Throws InputError "PATH:LINE: ..." for
// malformed YAML, a second document, a complex or null key, a duplicate key or an oversized node tree.
// Empty text gives a null node.
YAML::Node load_yaml_strict(const std::string& text, const std::string& path);

// The 1-based line of a node, for "PATH:LINE" messages.
std::string yaml_line(const YAML::Node& n);

}  // namespace seahop

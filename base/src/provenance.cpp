#include "seahop/base/provenance.h"

#include <fstream>
#include <iterator>

#include <nlohmann/json.hpp>

#ifndef SEAHOP_VERSION
#define SEAHOP_VERSION "unknown"
#endif
#ifndef SEAHOP_GIT_COMMIT
#define SEAHOP_GIT_COMMIT ""
#endif

namespace seahop {

const char* seahop_version() { return SEAHOP_VERSION; }
const char* seahop_git_commit() { return SEAHOP_GIT_COMMIT; }

std::string command_line() {
  std::ifstream in("/proc/self/cmdline", std::ios::binary);
  std::string raw((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  while (!raw.empty() && raw.back() == '\0') raw.pop_back();
  for (char& c : raw)
    if (c == '\0') c = ' ';
  return raw;
}

void add_provenance(nlohmann::json& j) {
  if (!j.is_object()) return;
  j["seahop_version"] = seahop_version();
  j["git_commit"] = *seahop_git_commit() ? nlohmann::json(seahop_git_commit()) : nlohmann::json();
  j["command_line"] = command_line();
}

nlohmann::json with_provenance(nlohmann::json j) {
  add_provenance(j);
  return j;
}

}  // namespace seahop

#pragma once
// Where a result came from: the seahop version, the git commit it was built from (when known) and the
// command line, added to every JSON result so a file found later says how to make it again.
#include <string>

#include <nlohmann/json_fwd.hpp>

namespace seahop {

// "0.1.0" (the project version).
const char* seahop_version();
// The commit the build was configured from ("" when the source is not a git checkout).
const char* seahop_git_commit();
// The running program's command line, arguments separated by single spaces (Linux: /proc/self/cmdline;
// "" elsewhere).
std::string command_line();
// Adds "seahop_version", "git_commit" (null when unknown) and "command_line" to a JSON object.
void add_provenance(nlohmann::json& j);
// A copy of j with the provenance keys (for JSON printed on stdout).
nlohmann::json with_provenance(nlohmann::json j);

}  // namespace seahop

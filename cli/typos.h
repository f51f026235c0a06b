#pragma once
// Messages for command lines that CLI11 alone answers unhelpfully: a misspelt command or option gets the
// nearest known name ("unknown option --motoin for seahop apex; did you mean --motion?"), and a pair given
// with a space ("--apex 1.0 0.7") is told that its values take a comma.
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace seahop::cli {

// The optimal string alignment distance (Levenshtein with adjacent transpositions, each edit costing 1).
std::size_t edit_distance(const std::string& a, const std::string& b);

// The name in `names` nearest to `word`, if it is near enough to be the word meant (at most a third of its
// letters edited, at least one); else "".
std::string nearest_name(const std::string& word, const std::vector<std::string>& names);

// Throws InputError for a command path that names no (sub)command at some level, or stops at a group of
// subcommands ("seahop hopper-b"): "unknown command 'aepx'; did you mean 'apex'? (expected one of: ...)".
void check_command_path(const CLI::App& app, const std::vector<std::string>& args);

// The first option of the command line that its command does not know, with the nearest known one:
// "unknown option --motoin for seahop apex; did you mean --motion? (see seahop apex --help)"; "" for none.
std::string unknown_option(const CLI::App& app, const std::vector<std::string>& args);

// For a command line CLI11 found extra words in: a value after an option that takes one word ("--apex
// takes its values as one word, joined by commas without spaces: --apex 1.0,0.7"); "" if that is not it.
std::string split_values(const CLI::App& app, const std::vector<std::string>& args);

}  // namespace seahop::cli

#include "typos.h"

#include <algorithm>
#include <regex>

#include <CLI/CLI.hpp>

#include "seahop/base/errors.h"
#include "seahop/base/validate.h"

namespace seahop::cli {

std::size_t edit_distance(const std::string& a, const std::string& b) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1));
  for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
  for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
  for (std::size_t i = 1; i <= n; ++i)
    for (std::size_t j = 1; j <= m; ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
    }
  return d[n][m];
}

std::string nearest_name(const std::string& word, const std::vector<std::string>& names) {
  auto bare = [](const std::string& s) { return s.substr(std::min(s.find_first_not_of('-'), s.size())); };
  const std::string w = bare(word);
  const std::size_t allowed = std::max<std::size_t>(1, w.size() / 3);
  std::string best;
  std::size_t best_d = allowed + 1;
  for (const auto& n : names) {
    const std::size_t d = edit_distance(w, bare(n));
    if (d < best_d) best_d = d, best = n;
  }
  return best;
}

namespace {

std::vector<const CLI::App*> subcommands_of(const CLI::App& app) {
  return app.get_subcommands([](const CLI::App*) { return true; });
}

const CLI::App* find_sub(const CLI::App& app, const std::string& name) {
  for (const CLI::App* s : subcommands_of(app))
    if (s->get_name() == name) return s;
  return nullptr;
}

// "seahop hopper-b": the program name and the command path down to `app`.
std::string path_of(const CLI::App& app) {
  std::string path;
  for (const CLI::App* a = &app; a; a = a->get_parent()) path = a->get_name() + (path.empty() ? "" : " " + path);
  return path;
}

// The command the words name, and the index of its first own word.
std::pair<const CLI::App*, std::size_t> command_of(const CLI::App& app, const std::vector<std::string>& args) {
  const CLI::App* cur = &app;
  std::size_t i = 0;
  while (i < args.size())
    if (const CLI::App* s = find_sub(*cur, args[i])) cur = s, ++i;
    else break;
  return {cur, i};
}

std::vector<std::string> long_names(const CLI::App& cmd) {
  std::vector<std::string> names;
  for (const CLI::Option* o : cmd.get_options({}))
    for (const auto& l : o->get_lnames()) names.push_back("--" + l);
  return names;
}

// A value that lists numbers with commas: its default ("1.0,0.7") or its help ("A,B [s]", "XDOT_MPS,Y_M").
bool takes_comma_list(const CLI::Option& o) {
  static const std::regex list(R"([A-Za-z0-9_.]+,[A-Za-z0-9_.]+)");
  return std::regex_search(o.get_default_str(), list) || std::regex_search(o.get_description(), list);
}

bool looks_like_value(const std::string& s) { return !s.empty() && (s[0] != '-' || (s.size() > 1 && (std::isdigit(s[1]) || s[1] == '.'))); }

}  // namespace

void check_command_path(const CLI::App& app, const std::vector<std::string>& args) {
  const CLI::App* cur = &app;
  for (std::size_t i = 0;; ++i) {
    const auto subs = subcommands_of(*cur);
    if (subs.empty()) return;
    if (i >= args.size() || args[i].empty() || args[i][0] == '-') {
      if (cur == &app) return;  // CLI11 answers `seahop` and `seahop --help` itself
      if (i < args.size() && (args[i] == "--help" || args[i] == "-h")) return;
    } else if (const CLI::App* s = find_sub(*cur, args[i])) {
      cur = s;
      continue;
    }
    std::vector<std::string> names;
    std::string known;
    for (const CLI::App* s : subs) {
      names.push_back(s->get_name());
      known += (known.empty() ? "" : ", ") + s->get_name();
    }
    const std::string where = path_of(*cur);
    if (i >= args.size() || args[i].empty() || args[i][0] == '-')
      throw InputError(cur->get_name() + ": expected a subcommand: one of " + known + " (see " + where + " --help)");
    const std::string near = nearest_name(args[i], names);
    throw InputError("unknown command '" + printable(args[i]) + "'" + (near.empty() ? "" : "; did you mean '" + near + "'?") +
                     " (expected one of: " + known + "; see " + where + " --help)");
  }
}

std::string unknown_option(const CLI::App& app, const std::vector<std::string>& args) {
  const auto [cmd, first] = command_of(app, args);
  const std::string where = path_of(*cmd);
  for (std::size_t i = first; i < args.size() && args[i] != "--"; ++i) {
    const std::string& t = args[i];
    if (t.size() < 2 || t[0] != '-' || looks_like_value(t)) continue;
    const std::string name = t.substr(0, t.find('='));
    if (cmd->get_option_no_throw(name)) continue;
    const std::string near = nearest_name(name, long_names(*cmd));
    return "unknown option " + printable(name) + " for " + where + (near.empty() ? "" : "; did you mean " + near + "?") +
           " (see " + where + " --help)";
  }
  return "";
}

std::string split_values(const CLI::App& app, const std::vector<std::string>& args) {
  const auto [cmd, first] = command_of(app, args);
  const std::string where = path_of(*cmd);
  std::size_t positionals = 0;
  for (const CLI::Option* o : cmd->get_options({})) positionals += o->get_positional();
  for (std::size_t i = first; i < args.size() && args[i] != "--"; ++i) {
    const std::string& t = args[i];
    if (looks_like_value(t)) {
      if (positionals > 0) {
        --positionals;
        continue;
      }
      return "";  // a stray word not after an option's value: CLI11's message names it
    }
    const CLI::Option* o = cmd->get_option_no_throw(t.substr(0, t.find('=')));
    if (!o || o->get_expected_max() == 0) continue;  // a flag
    std::size_t v = t.find('=') == std::string::npos ? i + 1 : i;  // the option's value
    if (v >= args.size() || v + 1 >= args.size() || !looks_like_value(args[v + 1])) {
      i = v;
      continue;
    }
    std::string joined = v == i ? t.substr(t.find('=') + 1) : args[v];
    for (std::size_t k = v + 1; k < args.size() && looks_like_value(args[k]); ++k) joined += "," + args[k];
    const std::string opt = o->get_name();
    if (takes_comma_list(*o))
      return opt + " takes its values as one word, joined by commas without spaces: " + opt + " " + printable(joined);
    return opt + " takes one value; '" + printable(args[v + 1]) + "' was not expected (see " + where + " --help)";
  }
  return "";
}

}  // namespace seahop::cli

#include "app.h"

#include <algorithm>

#include <CLI/CLI.hpp>

#include "commands.h"
#include "typos.h"
#include "seahop/base/errors.h"
#include "seahop/base/validate.h"

namespace seahop::cli {

namespace {

// An empty --out would name no folder: the files would land in the working directory under their bare
// names and the JSON would be dropped. Every command's --out is checked the same way, at parse time (exit 2).
void require_folder_names(CLI::App& app) {
  for (CLI::App* sub : app.get_subcommands([](CLI::App*) { return true; })) {
    require_folder_names(*sub);
    if (CLI::Option* out = sub->get_option_no_throw("--out"))
      out->check(CLI::Validator(
          [](std::string& text) { return text.empty() ? std::string("empty: expected a folder name") : std::string(); },
          ""));  // no description: --help stays as it is
  }
}

}  // namespace

std::unique_ptr<CLI::App> make_app() {
  auto app = std::make_unique<CLI::App>(
      "seahop: reachable apex sets, optimal actuator motions and system identification for "
      "series-elastic hopping robots (actuated lossy SLIP).\nRun 'seahop COMMAND --help' for a command.",
      "seahop");
  app->require_subcommand(1);
  app->set_version_flag("--version", "seahop 0.1.0");
  for (auto add : {add_apex_commands, add_deadbeat_command, add_design_commands, add_hopper_b_commands,
                   add_reach_commands, add_region_commands, add_run_command, add_sweep_command,
                   add_symmetry_command, add_sysid_commands, add_viability_command})
    add(*app);
  require_folder_names(*app);
  return app;
}

void run_command(CLI::App& app, const std::vector<std::string>& args, OutputSession& session) {
  // CLI11 alone would say "A subcommand is required" (or name the word as an extra argument); every caller of
  // run_command (the command line, the Python module) gets the same message, with the nearest name.
  check_command_path(app, args);
  ScopedOutputSession scope(session);
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes them last first
  try {
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {  // thrown before the command runs
    session.end_progress();
    if (e.get_exit_code() == 0) throw;  // --help, --version
    // A misspelt option first: an error of another option (one that has no effect without the option meant,
    // say) is its consequence.
    std::string why = unknown_option(app, args);
    if (why.empty() && dynamic_cast<const CLI::ExtrasError*>(&e)) why = split_values(app, args);
    if (why.empty()) throw;
    throw InputError(why);
  } catch (...) {
    session.end_progress();  // the error message starts on a line of its own
    throw;
  }
  session.commit();
}

namespace {

void describe(const CLI::App* app, std::vector<std::string> path, nlohmann::json& out) {
  if (app->get_parent()) path.push_back(app->get_name());  // not the program name
  const auto subs = app->get_subcommands({});
  if (!path.empty() && subs.empty()) {
    nlohmann::json c{{"path", path}, {"help", app->get_description()}, {"options", nlohmann::json::array()}};
    for (const CLI::Option* o : app->get_options({})) {
      if (o->get_name() == "--help" || o->get_name() == "--help-all") continue;
      std::string name = o->get_positional() ? o->get_name() : o->get_lnames().empty() ? o->get_name()
                                                                                          : o->get_lnames().front();
      name.erase(0, name.find_first_not_of('-'));
      c["options"].push_back({{"name", name},
                              {"flag", o->get_expected_max() == 0},  // takes no value (a bool flag's type size is 1)
                              {"positional", o->get_positional()},
                              {"required", o->get_required()},
                              {"repeatable", o->get_items_expected_max() > 1},
                              {"default", o->get_default_str()},
                              {"help", o->get_description()}});
    }
    out.push_back(c);
  }
  for (const CLI::App* s : subs) describe(s, path, out);
}

}  // namespace

nlohmann::json describe_commands() {
  nlohmann::json out = nlohmann::json::array();
  const auto app = make_app();
  describe(app.get(), {}, out);
  return out;
}

}  // namespace seahop::cli

// `seahop run`: a multi-hop run of the deadbeat controller over foothold heights.
#include <cmath>
#include <iostream>

#include "commands.h"
#include "common.h"
#include "option_checks.h"
#include "option_effects.h"
#include "seahop/base/errors.h"
#include "seahop/base/io.h"
#include "seahop/deadbeat/terrain.h"
#include "seahop/viability/policy.h"

namespace seahop::cli {
namespace {

struct RunArgs {
  ParamOptions params;
  std::string target = "1.0,0.7";
  std::string terrain;
  double sigma = -1;
  int steps = 30;
  std::uint64_t seed = 1;
  std::string motion = "accel";
  std::string spring_limit = "on";
  std::string out;
  bool json = false;
  std::string progress = "auto";
  std::string policy;       // viability.json: run the kernel's policy instead of the deadbeat controller
  std::string apex = "1.0,0.7";
  double uniform = -1;      // --uniform-terrain D
};

// `run --policy`: the viability kernel's policy in closed loop over footholds drawn uniformly within +-D of
// the last (viability/policy.h).
void run_policy_command(const RunArgs& a, const CLI::App* cmd) {
  for (const char* name : {"--preset", "--config", "--set", "--target", "--terrain", "--random-terrain", "--motion",
                           "--spring-limit"})
    if (cmd->count(name) > 0)
      throw InputError(std::string(name) + " has no effect with --policy: the policy file fixes the parameters, the "
                                           "motions and the limits (give --apex, --uniform-terrain, --steps, --seed)");
  const viability::KernelPolicy k = viability::read_policy(a.policy);
  const auto start = parse_apex(a.apex, "--apex");
  viability::PolicyRunOptions o;
  o.xdot = start[0];
  o.y = start[1];
  o.terrain = a.uniform >= 0 ? a.uniform : k.terrain;
  o.steps = a.steps;
  o.seed = a.seed;
  o.progress = output().progress(a.progress);
  check_output_dir(a.out);
  const viability::PolicyRun run = viability::run_policy(k, o);
  nlohmann::json j = viability::to_json(run);
  j["policy"] = a.policy;
  j["apex_start"] = {{"xdot", o.xdot}, {"y", o.y}};
  j["terrain"] = {{"uniform_D_m", o.terrain}, {"kernel_D_m", k.terrain}, {"seed", a.seed}};
  j["hops_requested"] = o.steps;
  j["parameters"] = to_json(k.params);
  output().end_progress();
  write_text_file(a.out, "policy_run.csv", viability::policy_run_csv(run));
  write_json_result(j, a.out, "policy_run.json", a.json);
  if (!a.json)
    cli_stdout() << "status: " << viability::to_string(run.status) << " (start " << (run.start_in_kernel ? "inside" : "outside")
                 << " the kernel)\nhops completed: " << run.hops_completed << " of " << o.steps << ", "
                 << run.left_kernel << " left the kernel\nwrote " << a.out << "/policy_run.csv, policy_run.json\n";
}

}  // namespace

void add_run_command(CLI::App& app) {
  auto args = std::make_shared<RunArgs>();
  args->params.preset = "new";
  auto* cmd = app.add_subcommand("run",
                                 "multi-hop run of the deadbeat controller over unsensed foothold heights: "
                                 "writes DIR/run.csv (per hop), DIR/run.svg (COM path) and DIR/run.json");
  args->params.add_to(cmd);
  cmd->add_option("--target", args->target, "target apex XDOT_MPS,Y_M above each foothold")->capture_default_str();
  auto* t = cmd->add_option("--terrain", args->terrain, "foothold heights CSV (one height_m per line)");
  auto* r = cmd->add_option("--random-terrain", args->sigma, "random-walk foothold heights, step std. dev. SIGMA [m]")
                ->check(in_range({0.0, 1.0, "m"}));
  t->excludes(r);
  cmd->add_option("--steps", args->steps, "hops (at most the rows of --terrain; --policy: up to 1000000)")
      ->transform(count_in(1, 1000000))
      ->capture_default_str();
  cmd->add_option("--seed", args->seed, "seed of --random-terrain")->transform(seed_value())->capture_default_str();
  cmd->add_option("--motion", args->motion, "actuator step class: unit|ramp|accel")->capture_default_str();
  cmd->add_option("--spring-limit", args->spring_limit, "spring-travel limit L_k >= Lk_min on every hop: on|off")->capture_default_str();
  cmd->add_option("--policy", args->policy,
                  "viability.json of `seahop viability`: follow its kernel's policy (the angle of the nearest kernel "
                  "state, the motion landing deepest in the kernel) instead of the deadbeat controller");
  cmd->add_option("--apex", args->apex, "[policy] start apex XDOT_MPS,Y_M")->capture_default_str();
  cmd->add_option("--uniform-terrain", args->uniform,
                  "[policy] each foothold drawn uniformly within +-D of the last [m] (default: the kernel's D)")
      ->check(in_range({0.0, 5.0, "m"}));
  cmd->add_option("--out", args->out, "output folder")->required();
  cmd->add_flag("--json", args->json, "also print run.json");
  add_progress_option(cmd, &args->progress);
  only_when(
      cmd, "--seed", "with --random-terrain or --policy",
      [](const CLI::App& c) { return c.count("--random-terrain") > 0 || c.count("--policy") > 0; },
      [](const CLI::App& c) { return std::string(c.count("--terrain") > 0 ? "with --terrain" : "without --random-terrain"); });
  cmd->callback([args, cmd] {
    if (!args->policy.empty()) return run_policy_command(*args, cmd);
    for (const char* name : {"--apex", "--uniform-terrain"})
      if (cmd->count(name) > 0) throw InputError(std::string(name) + " belongs to --policy; the deadbeat run starts at --target");
    const Params p = args->params.resolve();
    const auto target = parse_apex(args->target, "--target");
    if (!(target[1] > 0)) throw InputError("--target '" + args->target + "': expected an apex height > 0");
    if (args->steps > 100000)  // the option takes up to 1000000 (--policy); the deadbeat run stops at 100000
      throw InputError("--steps = " + std::to_string(args->steps) + ": expected a whole number in [1, 100000] hops "
                       "(up to 1000000 with --policy)");
    DeadbeatOptions opt;
    if (args->motion != "unit" && args->motion != "ramp" && args->motion != "accel")
      throw InputError("--motion '" + args->motion + "': expected unit, ramp or accel");
    opt.motion = parse_motion_class(args->motion);
    if (args->spring_limit != "on" && args->spring_limit != "off")
      throw InputError("--spring-limit '" + args->spring_limit + "': expected on or off");
    opt.spring_limit = args->spring_limit == "on";
    std::vector<double> heights;
    nlohmann::json source;
    if (!args->terrain.empty()) {
      heights = read_terrain_csv(args->terrain);
      if (static_cast<int>(heights.size()) > args->steps) heights.resize(args->steps);
      source = {{"file", args->terrain}};
    } else if (args->sigma >= 0) {
      if (!std::isfinite(args->sigma) || args->sigma > 1)
        throw InputError("--random-terrain: expected a step standard deviation in [0, 1] m");
      heights = random_terrain(args->steps, args->sigma, args->seed);
      source = {{"random_walk_sigma_m", args->sigma}, {"seed", args->seed}};
    } else {
      throw InputError("give --terrain FILE.csv or --random-terrain SIGMA");
    }
    const RunResult run = run_terrain(p, heights, target[0], target[1], {opt, output().progress(args->progress)});
    nlohmann::json j;
    j["status"] = to_string(run.status);
    j["message"] = run.message;
    j["hops_requested"] = heights.size();
    j["hops_completed"] = run.hops_completed;
    j["max_apex_error"] = finite_or_null(run.max_apex_error);
    j["alpha_td_deg"] = run.status == RunStatus::no_neutral_angle ? nlohmann::json() : nlohmann::json(run.alpha_td * 180 / M_PI);
    j["target"] = {{"xdot", target[0]}, {"y", target[1]}};
    j["motion"] = args->motion;
    j["spring_limit"] = opt.spring_limit;
    j["terrain"] = source;
    j["heights_m"] = heights;
    j["preset"] = args->params.preset_used();
    j["parameters"] = to_json(p);
    write_text_file(args->out, "run.csv", run_csv(run));
    write_text_file(args->out, "run.svg", run_svg(run));
    write_json_result(j, args->out, "run.json", args->json);
    if (!args->json)
      cli_stdout() << "status: " << to_string(run.status) << (run.message.empty() ? "" : " (" + run.message + ")") << "\n"
                << "hops completed: " << run.hops_completed << " of " << heights.size()
                << ", max apex error " << run.max_apex_error << "\nwrote " << args->out
                << "/run.csv, run.svg, run.json\n";
  });
}

}  // namespace seahop::cli

// `seahop apex` (one apex-to-apex step) and `seahop neutral` (the neutral touchdown angle).
#include <cmath>
#include <cstdio>
#include <iostream>

#include "commands.h"
#include "common.h"
#include "option_checks.h"
#include "option_effects.h"
#include "seahop/base/errors.h"
#include "seahop/base/io.h"
#include "seahop/base/provenance.h"
#include "seahop/models/simulator.h"
#include "seahop/reach/apex_batch.h"
#include "seahop/reach/families.h"

namespace seahop::cli {
namespace {

struct ApexArgs {
  ParamOptions params;
  std::string apex = "1.0,0.7";
  std::string alpha = "neutral";
  std::string motion = "none";
  double t0 = 0, amp = 0;
  double rtol = 1e-10;
  double dh = 0;
  std::string trajectory;
  bool json = false;
};

// Below a few ulps the integrator's step control cannot meet the tolerance at all.
const Range kRtol{1e-14, 1e-2, "", false, true};

// What the step's numbers do not say by themselves: apex applies no spring-travel limit, so a step that
// bottoms out the spring (below Lk_min, or below zero length: the leg collapsing) is still "ok".
std::vector<std::string> step_warnings(const Params& p, const StepResult& r) {
  if (r.status == StepStatus::no_touchdown || !std::isfinite(r.min_spring_length)) return {};
  char shortest[64];
  std::snprintf(shortest, sizeof shortest, "min_spring_length %.3g m", r.min_spring_length);  // to read, not to copy
  if (r.min_spring_length < 0)
    return {std::string(shortest) + " < 0: the spring is compressed past zero length (the leg collapses); apex applies no "
                       "spring-travel limit, so the step is the model's, not a hopper's"};
  if (r.bottomed_out)
    return {std::string(shortest) + " below Lk_min = " + format_value(p.Lk_min) + " m: the spring bottoms out; apex applies no "
                       "spring-travel limit"};
  return {};
}

void add_apex_command(CLI::App& app) {
  auto args = std::make_shared<ApexArgs>();
  auto* cmd = app.add_subcommand("apex", "one apex-to-apex step of the actuated lossy SLIP");
  args->params.add_to(cmd);
  cmd->add_option("--apex", args->apex, "apex start XDOT_MPS,Y_M (COM speed in " + ranges::apex_speed.text() + ", height in " +
                                              ranges::apex_height.text() + ")")->capture_default_str();
  cmd->add_option("--alpha-td", args->alpha, "touchdown angle [deg, CCW from +x] or 'neutral'")->capture_default_str();
  cmd->add_option("--motion", args->motion, "actuator motion: none|unit|ramp|accel")->capture_default_str();
  cmd->add_option("--t0", args->t0, "motion start after touchdown [s]")
      ->check(in_range(ranges::time_span))
      ->capture_default_str();
  cmd->add_option("--amp", args->amp, "motion amplitude A [m] (positive lengthens the actuator)")
      ->check(in_range(kApexAmplitudeRange))  // the range seahop::apex_batch checks each element against
      ->capture_default_str();
  cmd->add_option("--dh", args->dh,
                  "the ground of the stance this far above the one the step left [m] (an unsensed step: the angle "
                  "is committed for the apex above the old ground; the next apex is above the new one)")
      ->check(in_range({-5.0, 5.0, "m"}))
      ->capture_default_str();
  cmd->add_option("--rtol", args->rtol, "integrator relative tolerance")->check(in_range(kRtol))->capture_default_str();
  cmd->add_option("--trajectory", args->trajectory, "write the stance trajectory to FILE.csv");
  cmd->add_flag("--json", args->json, "print the result as JSON");
  for (const char* name : {"--t0", "--amp"}) only_with(cmd, name, "--motion", {"unit", "ramp", "accel"});
  cmd->callback([args, cmd] {
    const Params p = args->params.resolve();
    const auto a = parse_apex(args->apex, "--apex");
    if (!std::isfinite(args->t0) || args->t0 < 0) throw InputError("--t0: expected a time >= 0 [s]");
    if (!std::isfinite(args->amp)) throw InputError("--amp: expected a finite amplitude [m]");
    check_range(args->rtol, "--rtol", kRtol);
    if (args->amp < p.La_min || args->amp > p.La_max)
      throw InputError("--amp " + format_value(args->amp) + ": outside the actuator travel [La_min, La_max] = [" +
                       format_value(p.La_min) + ", " + format_value(p.La_max) + "] m");
    const MotionClass mc = parse_motion_class(args->motion);
    // The stance starts at y - dh above the new ground: at or below zero the hopper would be under it.
    if (args->dh >= a[1])
      throw InputError("--dh = " + format_value(args->dh) + ": the new ground would be at or above the apex (height " +
                       format_value(a[1]) + " m): expected metres below " + format_value(a[1]) +
                       (args->dh >= 1 && args->dh / 100 < a[1] ? " (" + format_value(args->dh) + " looks like centimetres: " +
                                                                     format_value(args->dh / 100) + " m)"
                                                               : ""));
    if (!args->trajectory.empty()) check_output_file(args->trajectory, "--trajectory");
    const double alpha = resolve_touchdown_angle(p, a[0], a[1], args->alpha);
    if (mc != MotionClass::none)
      check_motion_start(args->t0, "--t0", passive_stance_time(p, {a[0], a[1] - args->dh, alpha}), p.t_max);
    StepOptions opt;
    opt.rtol = args->rtol;
    opt.record_trajectory = !args->trajectory.empty();
    const StepResult r = apex_step(p, a[0], a[1] - args->dh, alpha,
                                   ActuatorProfile::step(mc, args->t0, args->amp, p.v_max, p.a_max), opt);
    const bool has_dh = cmd->count("--dh") > 0;
    const std::vector<std::string> warnings = step_warnings(p, r);
    for (const std::string& w : warnings) cli_stderr() << "warning: " << w << "\n";
    if (!args->trajectory.empty()) write_output_file(args->trajectory, trajectory_csv(r));
    if (args->json) {
      nlohmann::json j = to_json(r);
      j["warnings"] = warnings;
      if (has_dh) {
        j["dh_m"] = args->dh;
        j["apex_in"]["y"] = a[1];  // above the ground the step left; the step ran from y - dh
      }
      print_json_result(with_provenance(j));
      return;
    }
    cli_stdout() << "status: " << to_string(r.status) << "\n"
              << "touchdown angle: " << alpha * 180 / M_PI << " deg\n";
    if (r.status == StepStatus::ok)
      cli_stdout() << "next apex: x = " << r.x << " m, xdot = " << r.xdot << " m/s, y = " << r.y << " m\n";
    if (r.status != StepStatus::no_touchdown)
      cli_stdout() << "stance time: " << r.stance_time << " s, min spring length: " << r.min_spring_length << " m"
                << (r.bottomed_out ? " (bottomed out)" : "") << "\n"
                << "energy: lost at TD " << r.lost_touchdown << " J, lost at TO " << r.lost_takeoff
                << " J, actuator work " << r.actuator_work << " J\n";
  });
}

void add_neutral_command(CLI::App& app) {
  auto params = std::make_shared<ParamOptions>();
  auto apex = std::make_shared<std::string>("1.0,0.7");
  auto json = std::make_shared<bool>(false);
  auto* cmd = app.add_subcommand("neutral", "touchdown angle for which the passive step keeps the apex speed");
  params->add_to(cmd);
  cmd->add_option("--apex", *apex, "apex start XDOT_MPS,Y_M (speed in " + ranges::apex_speed.text() + ", height in " +
                                         ranges::apex_height.text() + ")")->capture_default_str();
  cmd->add_flag("--json", *json, "print the result as JSON");
  cmd->callback([params, apex, json] {
    const Params p = params->resolve();
    const auto a = parse_apex(*apex, "--apex");
    const NeutralResult n = neutral_touchdown_angle(p, a[0], a[1]);
    if (!n.ok) throw InputError("no neutral touchdown angle for apex " + *apex + ": " + n.message);
    if (*json)
      print_json_result(with_provenance({{"alpha_td_deg", n.alpha_td * 180 / M_PI}}));
    else
      cli_stdout() << "neutral touchdown angle: " << n.alpha_td * 180 / M_PI << " deg\n";
  });
}

}  // namespace

void add_apex_commands(CLI::App& app) {
  add_apex_command(app);
  add_neutral_command(app);
}

}  // namespace seahop::cli

// `seahop deadbeat`: terrain tolerance of the deadbeat controller (largest unsensed drop and rise).
#include <algorithm>
#include <cmath>
#include <iostream>
#include <thread>

#include "commands.h"
#include "common.h"
#include "option_checks.h"
#include "seahop/base/errors.h"
#include "seahop/base/io.h"
#include "seahop/base/provenance.h"
#include "seahop/plot/svg.h"
#include "seahop/deadbeat/deadbeat.h"
#include "seahop/deadbeat/deadbeat_ocp.h"
#include "seahop/deadbeat/plots.h"

namespace seahop::cli {
namespace {

struct DeadbeatArgs {
  ParamOptions params;
  std::string target = "1.0,0.7";
  std::string motion = "accel";
  std::string spring_limit = "on";
  std::string limits = "accel";
  int intervals = 32;
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));  // results do not depend on it
  std::string dh_range = "-0.15,0.15";
  int dh_count = 31;
  double tol = 1e-9, bisect_tol = 1e-4, search_limit = 0.5;
  std::string out;
  bool json = false;
  std::string progress = "auto";
  FigureArgs figure;
};

// Tolerances with a lower end: a residual or bracket below what the integrator resolves is never reached,
// and the search would run to its iteration limits on every node.
const Range kRootTol{1e-12, 1e-2, "m/s, m", false, true};
const Range kBisectTol{1e-9, 0.1, "m", false, true};
const Range kSearchLimit{0.0, 5.0, "m", true};

}  // namespace

void add_deadbeat_command(CLI::App& app) {
  auto args = std::make_shared<DeadbeatArgs>();
  args->params.preset = "new";
  auto* cmd = app.add_subcommand(
      "deadbeat",
      "terrain tolerance of the deadbeat controller: after an unsensed ground change dh the stance command "
      "(t0, A) is solved so that the next apex is the target; reports the largest drop dh_min and rise dh_max "
      "(bisection) and a grid of dh");
  args->params.add_to(cmd);
  cmd->add_option("--target", args->target, "target apex XDOT_MPS,Y_M (above the new foothold)")->capture_default_str();
  cmd->add_option("--motion", args->motion,
                  "actuator step class unit|ramp|accel, or ocp: any L_a(t) within --limits (stance OCP with the "
                  "target as end constraint)")->capture_default_str();
  cmd->add_option("--limits", args->limits, "with --motion ocp: the limit set unit|ramp|accel (docs/model.md §2)")->capture_default_str();
  cmd->add_option("--intervals", args->intervals, "with --motion ocp: collocation intervals")
      ->transform(count_in(4, 400))
      ->capture_default_str();
  cmd->add_option("--threads", args->threads,
                  "with --motion ocp: worker processes (default and 0: every core; the result does not depend on it)")
      ->transform(count_in(0, 256))
      ->capture_default_str();
  cmd->add_option("--spring-limit", args->spring_limit, "on|off: commands must keep L_k >= Lk_min")->capture_default_str();
  cmd->add_option("--dh-range", args->dh_range, "grid of dh LO,HI [m]")->capture_default_str();
  cmd->add_option("--dh-count", args->dh_count, "grid nodes")->transform(count_in(0, 2001))->capture_default_str();
  cmd->add_option("--tol", args->tol, "residual tolerance of the root solve [m/s, m]")
      ->check(in_range(kRootTol))
      ->capture_default_str();
  cmd->add_option("--bisect-tol", args->bisect_tol, "dh_min/dh_max bracket width [m]")
      ->check(in_range(kBisectTol))
      ->capture_default_str();
  cmd->add_option("--search-limit", args->search_limit, "largest |dh| searched [m]")
      ->check(in_range(kSearchLimit))
      ->capture_default_str();
  cmd->add_option("--out", args->out, "also write DIR/deadbeat.json and DIR/deadbeat.svg");
  cmd->add_flag("--json", args->json, "print the result as JSON");
  add_progress_option(cmd, &args->progress);
  add_figure_options(cmd, &args->figure);
  cmd->callback([args, cmd] {
    const Params p = args->params.resolve();
    const auto target = parse_apex(args->target, "--target");
    if (!(target[1] > 0)) throw InputError("--target '" + args->target + "': expected an apex height > 0");
    DeadbeatOptions opt;
    if (args->motion != "unit" && args->motion != "ramp" && args->motion != "accel" && args->motion != "ocp")
      throw InputError("--motion '" + args->motion + "': expected unit, ramp, accel or ocp");
    const bool ocp_mode = args->motion == "ocp";
    if (!ocp_mode)
      for (const char* name : {"--limits", "--intervals", "--threads"})
        if (cmd->count(name) > 0)
          throw InputError(std::string(name) + " belongs to --motion ocp; it has no effect with --motion " + args->motion);
    opt.motion = ocp_mode ? MotionClass::accel : parse_motion_class(args->motion);
    if (opt.motion == MotionClass::none) throw InputError("--motion none: the controller needs an actuator class");
    opt.spring_limit = parse_on_off(args->spring_limit, "--spring-limit");
    opt.tol = check_range(args->tol, "--tol", kRootTol);
    ToleranceOptions topt;
    const auto r = parse_list_in(args->dh_range, "--dh-range", 2, {-5.0, 5.0, "m"});
    if (!(r[0] <= r[1])) throw InputError("--dh-range '" + args->dh_range + "': expected LO <= HI");
    topt.grid_lo = r[0];
    topt.grid_hi = r[1];
    topt.grid_count = args->dh_count;  // --dh-count, --intervals, --threads: count_in above
    topt.bisect_tol = check_range(args->bisect_tol, "--bisect-tol", kBisectTol);
    topt.search_limit = check_range(args->search_limit, "--search-limit", kSearchLimit);
    topt.progress = output().progress(args->progress);

    if (ocp_mode) {
      DeadbeatOcpOptions oo;
      oo.ocp.limits = ocp::parse_limits(args->limits, "--limits");
      oo.ocp.spring_limit = opt.spring_limit;
      oo.ocp.intervals = args->intervals;
      oo.workers = std::min(threads_or_every_core(args->threads), 256);  // the default is the core count
      const OcpToleranceOptions to{topt, oo};
      const OcpTolerance t = terrain_tolerance_ocp(p, target[0], target[1], to);
      nlohmann::json j = to_json(t, to);
      j["preset"] = args->params.preset_used();
      j["parameters"] = to_json(p);
      if (!args->out.empty()) {
        const FigureOptions fig = args->figure.resolve();
        write_figure(args->out, "deadbeat.svg", ocp_tolerance_svg(t, fig), fig);
        write_json_result(j, args->out, "deadbeat.json", false);
      }
      if (t.dh_min_at_search_limit || t.dh_max_at_search_limit)
        cli_stderr() << "note: a tolerance edge reached --search-limit " << topt.search_limit
                  << " m: it is the search limit, not a bound\n";
      if (args->json)
        print_json_result(with_provenance(j));
      else
        cli_stdout() << "deadbeat controller, true " << args->limits << " limits (OCP): status " << to_string(t.status)
                  << ", dh_min = " << t.dh_min << " m" << (t.dh_min_at_search_limit ? " (search limit)" : "")
                  << ", dh_max = " << t.dh_max << " m" << (t.dh_max_at_search_limit ? " (search limit)" : "") << "\n";
      return;
    }
    const TerrainToleranceOptions to{topt, opt};
    const TerrainTolerance t = terrain_tolerance(p, target[0], target[1], to);
    nlohmann::json j = to_json(t, to);
    j["preset"] = args->params.preset_used();
    j["parameters"] = to_json(p);
    if (!args->out.empty()) {
      const FigureOptions fig = args->figure.resolve();
      write_figure(args->out, "deadbeat.svg", tolerance_svg(p, t, opt, fig), fig);
      write_json_result(j, args->out, "deadbeat.json", false);
    }
    if (args->json) {
      print_json_result(with_provenance(j));
      return;
    }
    cli_stdout() << "deadbeat controller, " << to_string(opt.motion) << " step, spring limit " << args->spring_limit
              << ", target xdot = " << target[0] << " m/s, y = " << target[1] << " m\n";
    if (t.status != DeadbeatStatus::ok) {
      cli_stdout() << "status: " << to_string(t.status) << " (the target is not held even on flat ground)\n";
      return;
    }
    cli_stdout() << "touchdown angle (neutral for the target): " << t.alpha_td * 180 / M_PI << " deg\n"
              << "dh_min = " << t.dh_min << " m" << (t.dh_min_at_search_limit ? " (search limit)" : "")
              << ", dh_max = " << t.dh_max << " m" << (t.dh_max_at_search_limit ? " (search limit)" : "") << "\n";
  });
}

}  // namespace seahop::cli

// `seahop symmetry`: the enforced-symmetry stance (paper Sec. II-C) over a grid of apex starts.
#include <cmath>
#include <iostream>

#include "commands.h"
#include "common.h"
#include "option_checks.h"
#include "seahop/base/errors.h"
#include "seahop/base/io.h"
#include "seahop/symmetry/symmetry.h"

namespace seahop::cli {
namespace {

struct SymmetryArgs {
  ParamOptions params;
  std::string grid = "35x29";
  std::string xdot_range = "0.5,1.2";
  std::string y_range = "0.53,0.70";
  double alpha_td_deg = 100.0;
  double vmax = NAN;  // default: the preset's v_max
  int samples = 41;
  std::string out;
  bool json = false;
  std::string progress = "auto";
};

// "NxM" -> {N, M}: N apex speeds by M apex heights, each in [1, 2000].
std::pair<int, int> parse_grid(const std::string& text, const std::string& option) {
  const auto n = parse_grid_size(text, option, "N", "M", 2000);
  return {static_cast<int>(n.first), static_cast<int>(n.second)};
}

}  // namespace

void add_symmetry_command(CLI::App& app) {
  auto args = std::make_shared<SymmetryArgs>();
  args->params.preset = "symmetry";
  auto* cmd = app.add_subcommand("symmetry",
                                 "enforced-symmetry stance (alpha' = a sin(alpha) + b, eq. 6-7) over a grid of apex "
                                 "starts: actuator motion, speed feasibility, Figs. 7-8");
  args->params.add_to(cmd);
  cmd->add_option("--grid", args->grid, "grid NxM: N apex speeds by M apex heights")->capture_default_str();
  cmd->add_option("--xdot-range", args->xdot_range, "apex speeds LO,HI [m/s]")->capture_default_str();
  cmd->add_option("--y-range", args->y_range, "apex heights LO,HI [m]")->capture_default_str();
  cmd->add_option("--alpha-td", args->alpha_td_deg, "touchdown angle [deg, CCW from +x]")
      ->check(touchdown_angle_deg())
      ->capture_default_str();
  cmd->add_option("--vmax", args->vmax, "actuator speed limit for feasibility [m/s] (default: the preset's v_max)")
      ->check(in_range({0.0, 100.0, "m/s", true}));
  cmd->add_option("--samples", args->samples, "samples of L_a(t), L_a'(t), L_k(t) kept per start")
      ->transform(count_in(2, 10000))
      ->capture_default_str();
  cmd->add_option("--out", args->out, "output folder: symmetry.json, symmetry_fig7.svg, symmetry_fig8.svg")->required();
  cmd->add_flag("--json", args->json, "also print symmetry.json to stdout");
  add_progress_option(cmd, &args->progress);
  cmd->callback([args] {
    const Params p = args->params.resolve();
    SymmetryGrid grid;
    std::tie(grid.n_xdot, grid.n_y) = parse_grid(args->grid, "--grid");
    if (long(grid.n_xdot) * grid.n_y * args->samples > 50 * limits::kMaxGridNodes)
      throw InputError("--grid " + args->grid + " with --samples " + std::to_string(args->samples) + ": " +
                       std::to_string(long(grid.n_xdot) * grid.n_y) + " starts x " + std::to_string(args->samples) +
                       " samples exceeds the cap of " + std::to_string(50 * limits::kMaxGridNodes) +
                       " stored samples");
    const auto xr = parse_list_in(args->xdot_range, "--xdot-range", 2, ranges::apex_speed);
    const auto yr = parse_list_in(args->y_range, "--y-range", 2, ranges::apex_height);
    if (!(xr[0] <= xr[1])) throw InputError("--xdot-range '" + args->xdot_range + "': expected LO <= HI");
    if (!(yr[0] <= yr[1] && yr[0] > 0)) throw InputError("--y-range '" + args->y_range + "': expected 0 < LO <= HI");
    grid.xdot_lo = xr[0];
    grid.xdot_hi = xr[1];
    grid.y_lo = yr[0];
    grid.y_hi = yr[1];
    grid.alpha_td = check_touchdown_deg(args->alpha_td_deg, "--alpha-td") * M_PI / 180;
    SymmetryOptions& opt = grid.point;
    opt.v_max = std::isnan(args->vmax) ? p.v_max : args->vmax;
    if (!(opt.v_max > 0) || !std::isfinite(opt.v_max)) throw InputError("--vmax: expected a positive speed [m/s]");
    if (args->samples < 2 || args->samples > 10000) throw InputError("--samples: expected 2..10000");
    opt.curve_samples = args->samples;

    grid.progress = output().progress(args->progress);
    const SymmetrySummary s = symmetry_grid(p, grid);
    nlohmann::json j = to_json(s, grid);
    j["preset"] = args->params.preset_used();
    j["parameters"] = to_json(p);
    // Pictures first, the JSON last: a folder with symmetry.json is complete.
    write_text_file(args->out, "symmetry_fig7.svg", symmetry_fig7_svg(s, opt));
    write_text_file(args->out, "symmetry_fig8.svg", symmetry_fig8_svg(s, p));
    write_json_result(j, args->out, "symmetry.json", args->json);
    if (!args->json) {
      cli_stdout() << "feasible starts: " << s.feasible_count << " of " << s.total << " (|La'| <= " << opt.v_max
                << " m/s)\n";
      if (s.any_feasible)
        cli_stdout() << "La over the feasible set: [" << s.La_min << ", " << s.La_max << "] m, Lk: [" << s.Lk_min << ", "
                  << s.Lk_max << "] m\n";
      cli_stdout() << "wrote " << args->out << "/symmetry.json, symmetry_fig7.svg, symmetry_fig8.svg\n";
    }
  });
}

}  // namespace seahop::cli

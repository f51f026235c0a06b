// `seahop reach` (sampled families: Fig. 4; other methods register themselves) and
// `seahop precompression` (Figs. 5-6).
#include <cmath>
#include <iostream>
#include <thread>

#include "commands.h"
#include "common.h"
#include "option_checks.h"
#include "seahop/models/config.h"
#include "seahop/models/errors.h"
#include "seahop/models/io.h"
#include "seahop/reach/families.h"
#include "seahop/reach/plots.h"
#include "seahop/reach/region_io.h"

namespace seahop::cli {
namespace {

struct SampleArgs {
  std::string motion = "all";
  std::string grid = "41x41";
  std::string amp_range = "-0.1,0.1";
  std::string t0_range;  // default: TD .. passive stance end
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));  // results do not depend on it
};
SampleArgs g_sample;

FamilyGrid parse_grid(const Params& p, const SampleArgs& s) {
  FamilyGrid g;
  const auto x = s.grid.find('x');
  if (x == std::string::npos) throw InputError("--grid '" + s.grid + "': expected N_T0xN_A, e.g. 41x41");
  g.n_t0 = static_cast<int>(parse_count(s.grid.substr(0, x), "--grid N_T0", 1, 100000));
  g.n_A = static_cast<int>(parse_count(s.grid.substr(x + 1), "--grid N_A", 1, 100000));
  check_grid_size(long(g.n_t0) * g.n_A, "--grid " + s.grid);
  const auto amp = parse_list(s.amp_range, "--amp-range", 2);
  if (amp[0] > amp[1] || amp[0] < p.La_min - 1e-12 || amp[1] > p.La_max + 1e-12)
    throw InputError("--amp-range '" + s.amp_range + "': expected A_MIN,A_MAX [m] inside the actuator travel [" +
                     std::to_string(p.La_min) + ", " + std::to_string(p.La_max) + "]");
  g.A_min = amp[0];
  g.A_max = amp[1];
  if (!s.t0_range.empty()) {
    const auto t = parse_list_in(s.t0_range, "--t0-range", 2, ranges::time_span);
    if (t[0] < 0 || t[0] > t[1]) throw InputError("--t0-range '" + s.t0_range + "': expected 0 <= A <= B [s]");
    g.t0_min = t[0];
    g.t0_max = t[1];
  }
  if (s.threads < 1 || s.threads > 256) throw InputError("--threads: expected 1..256");
  g.threads = s.threads;
  return g;
}

std::vector<MotionClass> parse_motions(const std::string& text) {
  if (text == "all") return {MotionClass::unit, MotionClass::ramp, MotionClass::accel};
  const MotionClass c = parse_motion_class(text);
  if (c == MotionClass::none) throw InputError("--motion none: expected unit, ramp, accel or all");
  return {c};
}

// Which limit settings to compute and draw: on -> limit, off -> no_limit.
std::pair<bool, bool> parse_spring_limit(const std::string& text) {
  if (text.empty() || text == "both") return {true, true};
  if (text == "on") return {false, true};
  if (text == "off") return {true, false};
  throw InputError("--spring-limit '" + text + "': expected on, off or both");
}

ApexStart resolve_start(const Params& p, const ReachArgs& a) {
  const auto v = parse_apex(a.apex, "--apex");
  return {v[0], v[1], resolve_touchdown_angle(p, v[0], v[1], a.alpha)};
}

void add_sample_options(CLI::App* cmd) {
  cmd->add_option("--motion", g_sample.motion, "[sample] actuator class: unit|ramp|accel|all")->capture_default_str();
  cmd->add_option("--grid", g_sample.grid, "[sample] grid N_T0xN_A over start time and amplitude")->capture_default_str();
  cmd->add_option("--amp-range", g_sample.amp_range, "[sample] amplitude range A_MIN,A_MAX [m]")->capture_default_str();
  cmd->add_option("--t0-range", g_sample.t0_range, "[sample] start-time range A,B [s] (default: TD .. passive take-off)");
  cmd->add_option("--threads", g_sample.threads, "[sample] worker threads")->capture_default_str();
}

void run_sample(const ReachArgs& a) {
  const Params p = a.params.resolve();
  const auto [no_limit, limit] = parse_spring_limit(a.spring_limit);
  const auto motions = parse_motions(g_sample.motion);
  const FamilyGrid grid = parse_grid(p, g_sample);
  const ApexStart start = resolve_start(p, a);
  ensure_directory(a.out);

  nlohmann::json j;
  j["preset"] = a.params.preset;
  j["parameters"] = to_json(p);
  j["alpha_td_deg"] = start.alpha_td * 180 / M_PI;
  j["apex_in"] = {{"xdot", start.xdot}, {"y", start.y}};
  j["grid"] = {{"n_t0", grid.n_t0}, {"n_A", grid.n_A}, {"A_range", {grid.A_min, grid.A_max}},
               {"t0_range", {grid.t0_min, grid.t0_max < 0 ? passive_stance_time(p, start) : grid.t0_max}}};
  SvgPlot plot = apex_plot("Reachable next apex states (" + a.params.preset + " set, apex " + a.apex + ")");
  for (const FamilyRegions& f : family_regions(p, start, motions, grid)) {
    j["families"][to_string(f.motion)] = to_json(f, p, no_limit, limit);
    draw_family(plot, f, family_color(f.motion), to_string(f.motion), no_limit, limit, true);
  }
  write_text_file(a.out, "region.svg", plot.render(820, 620));
  write_json_result(j, a.out, "region.json", a.json);
  if (!a.json) std::cerr << "wrote " << a.out << "/region.json and " << a.out << "/region.svg\n";
}

const bool sample_registered = register_reach_method("sample", &add_sample_options, &run_sample);

void add_reach_command(CLI::App& app) {
  auto args = std::make_shared<ReachArgs>();
  auto* cmd = app.add_subcommand("reach", "reachable next-apex sets: sampled actuator families (--method sample) "
                                          "or true boundaries by optimal control (--method ocp)");
  args->params.add_to(cmd);
  std::string names;
  for (const auto& m : reach_methods()) names += (names.empty() ? "" : "|") + m.name;
  cmd->add_option("--method", args->method, "method: " + names)->capture_default_str();
  cmd->add_option("--apex", args->apex, "apex start XDOT_MPS,Y_M")->capture_default_str();
  cmd->add_option("--alpha-td", args->alpha, "touchdown angle [deg] or 'neutral'")->capture_default_str();
  cmd->add_option("--spring-limit", args->spring_limit, "spring-travel limit L_k >= Lk_min: on|off|both (sample default both)");
  cmd->add_option("--out", args->out, "output folder")->capture_default_str();
  cmd->add_flag("--json", args->json, "also print the JSON result on stdout");
  for (const auto& m : reach_methods()) m.add_options(cmd);
  cmd->callback([args] {
    for (const auto& m : reach_methods())
      if (m.name == args->method) return m.run(*args);
    throw InputError("--method '" + args->method + "': expected one of the built methods");
  });
}

void add_precompression_command(CLI::App& app) {
  auto args = std::make_shared<ReachArgs>();
  auto values = std::make_shared<std::string>("0,0.02,0.04,0.06,0.08");
  auto motion = std::make_shared<std::string>("accel");
  auto grid = std::make_shared<SampleArgs>();
  auto* cmd = app.add_subcommand("precompression", "reachable regions for several spring precompressions (Figs. 5-6)");
  args->params.add_to(cmd);
  cmd->add_option("--values", *values, "precompressions p = L_k0 - (L0 - L_f) [m], comma-separated")->capture_default_str();
  cmd->add_option("--motion", *motion, "actuator class drawn: unit|ramp|accel (areas are given for all)")->capture_default_str();
  cmd->add_option("--apex", args->apex, "apex start XDOT_MPS,Y_M")->capture_default_str();
  cmd->add_option("--grid", grid->grid, "grid N_T0xN_A")->capture_default_str();
  cmd->add_option("--threads", grid->threads, "worker threads")->capture_default_str();
  cmd->add_option("--out", args->out, "output folder")->capture_default_str();
  cmd->add_flag("--json", args->json, "also print the JSON result on stdout");
  cmd->callback([args, values, motion, grid] {
    const Params base = args->params.resolve();
    const auto pcs = parse_list_in(*values, "--values", 0, {-10.0, 10.0, "m"});
    const MotionClass drawn = parse_motion_class(*motion);
    const auto a = parse_apex(args->apex, "--apex");
    parse_grid(base, *grid);  // the grid's size is checked before any work, not at the first value
    nlohmann::json j;
    j["preset"] = args->params.preset;
    j["apex_in"] = {{"xdot", a[0]}, {"y", a[1]}};
    j["values"] = nlohmann::json::array();
    SvgPlot plot = apex_plot("Precompression sweep (" + args->params.preset + " set): dashed no limit, filled with limit");
    for (double pc : pcs) {
      Params p = base;
      set_param(p, "precompression", pc);
      validate(p, "--values " + std::to_string(pc));
      ApexStart start{a[0], a[1], 0};
      const NeutralResult n = neutral_touchdown_angle(p, a[0], a[1]);
      nlohmann::json v{{"precompression", pc}};
      if (!n.ok) {
        v["status"] = "no_neutral_angle";
        v["alpha_td_deg"] = nullptr;
        j["values"].push_back(v);
        continue;
      }
      start.alpha_td = n.alpha_td;
      v["status"] = "ok";
      v["alpha_td_deg"] = n.alpha_td * 180 / M_PI;
      const FamilyGrid g = parse_grid(p, *grid);
      for (MotionClass m : {MotionClass::unit, MotionClass::ramp, MotionClass::accel}) {
        const FamilyRegions f = family_regions(p, start, m, g);
        v["areas"][to_string(m)] = {{"no_limit", f.concave[0].area()}, {"limit", f.concave[1].area()}};
        if (m == drawn) {
          draw_region(plot, f.concave[0], "#d62728", 0.05, "", true);
          draw_region(plot, f.concave[1], "#2e9e44", 0.35, "", false);
          v["regions"] = {{"no_limit", to_json(f.concave[0])}, {"limit", to_json(f.concave[1])}};
        }
      }
      j["values"].push_back(v);
    }
    j["min_precompression_passive"] = finite_or_null(min_precompression_passive(base, a[0], a[1]));
    write_text_file(args->out, "precompression.svg", plot.render(820, 620));
    write_json_result(j, args->out, "precompression.json", args->json);
    if (!args->json) std::cerr << "wrote " << args->out << "/precompression.json and .svg\n";
  });
}

void add_commands(CLI::App& app) {
  add_reach_command(app);
  add_precompression_command(app);
}

const bool registered = register_commands(&add_commands);

}  // namespace
}  // namespace seahop::cli

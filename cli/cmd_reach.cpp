// `seahop reach` (sampled families: Fig. 4; other methods register themselves) and
// `seahop precompression` (Figs. 5-6).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <thread>

#include "commands.h"
#include "common.h"
#include "reach_ocp.h"
#include "option_checks.h"
#include "option_effects.h"
#include "seahop/base/input_file.h"
#include "seahop/base/errors.h"
#include "seahop/base/io.h"
#include "seahop/reach/families.h"
#include "seahop/reach/plots.h"
#include "seahop/reach/precompression.h"
#include "seahop/region/region_io.h"

namespace seahop::cli {
namespace {

struct SampleArgs {
  std::string motion = "all";
  std::string grid = "41x41";
  std::string amp_range = "-0.1,0.1";
  std::string t0_range;  // default: TD .. passive stance end
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));  // results do not depend on it
};
thread_local SampleArgs g_sample;  // per thread and reset per app: the Python module runs commands in threads

FamilyGrid parse_grid(const Params& p, const SampleArgs& s) {
  FamilyGrid g;
  const auto n = parse_grid_size(s.grid, "--grid", "N_T0", "N_A", 100000);
  g.n_t0 = static_cast<int>(n.first);
  g.n_A = static_cast<int>(n.second);
  check_grid_size(long(g.n_t0) * g.n_A, "--grid " + s.grid);
  const auto amp = parse_list(s.amp_range, "--amp-range", 2);
  if (amp[0] > amp[1] || amp[0] < p.La_min - 1e-12 || amp[1] > p.La_max + 1e-12)
    throw InputError("--amp-range '" + s.amp_range + "': expected A_MIN,A_MAX [m] inside the actuator travel [" +
                     format_value(p.La_min) + ", " + format_value(p.La_max) + "]");
  g.A_min = amp[0];
  g.A_max = amp[1];
  if (!s.t0_range.empty()) {
    const auto t = parse_list_in(s.t0_range, "--t0-range", 2, ranges::time_span);
    if (t[0] < 0 || t[0] > t[1]) throw InputError("--t0-range '" + s.t0_range + "': expected 0 <= A <= B [s]");
    check_motion_start(t[1], "--t0-range B", NAN, p.t_max);
    g.t0_min = t[0];
    g.t0_max = t[1];
  }
  if (s.threads < 0 || s.threads > 256) throw InputError("--threads: expected 0 (every core) .. 256");
  g.workers = threads_or_every_core(s.threads);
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

// --summary: areas, statuses and counts only; the point lists and hull vertices (most of a big grid's
// megabytes) are left out.
void summarise(nlohmann::json& families) {
  for (auto& fam : families)
    for (auto& setting : fam) {
      if (!setting.is_object() || !setting.contains("points")) continue;
      nlohmann::json counts = nlohmann::json::object();
      for (const auto& q : setting["points"]) counts[q["status"].get<std::string>()] = counts.value(q["status"].get<std::string>(), 0) + 1;
      setting["point_count"] = setting["points"].size();
      setting["status_counts"] = counts;
      setting.erase("points");
      for (const char* hull : {"convex_hull", "concave_hull"}) {
        setting[hull]["vertex_count"] = setting[hull]["vertices"].size();
        setting[hull].erase("vertices");
        setting[hull].erase("pieces");
      }
    }
}

void add_sample_options(CLI::App* cmd) {
  g_sample = SampleArgs{};
  cmd->add_option("--motion", g_sample.motion, "[sample] actuator class: unit|ramp|accel|all")->capture_default_str();
  cmd->add_option("--grid", g_sample.grid, "[sample] grid N_T0xN_A over start time and amplitude")->capture_default_str();
  cmd->add_option("--amp-range", g_sample.amp_range, "[sample] amplitude range A_MIN,A_MAX [m]")->capture_default_str();
  cmd->add_option("--t0-range", g_sample.t0_range, "[sample] start-time range A,B [s] (default: TD .. passive take-off)");
  cmd->add_option("--threads", g_sample.threads, "[sample, ocp] worker threads (ocp: processes; 0: every core)")
      ->transform(count_in(0, 256))
      ->capture_default_str();
}

void run_sample(const ReachArgs& a) {
  if (a.format != "json" && a.format != "csv")
    throw InputError("--format '" + a.format + "': expected json or csv");
  const Params p = a.params.resolve();
  const auto [no_limit, limit] = parse_spring_limit(a.spring_limit);
  const auto motions = parse_motions(g_sample.motion);
  FamilyGrid grid = parse_grid(p, g_sample);
  grid.progress = output().progress(a.progress);
  const ApexStart start = resolve_start(p, a);
  if (!g_sample.t0_range.empty()) check_motion_start(grid.t0_min, "--t0-range A", passive_stance_time(p, start), p.t_max);
  check_output_dir(a.out);

  nlohmann::json j;
  j["preset"] = a.params.preset_used();
  j["parameters"] = to_json(p);
  j["alpha_td_deg"] = start.alpha_td * 180 / M_PI;
  j["apex_in"] = {{"xdot", start.xdot}, {"y", start.y}};
  j["grid"] = {{"n_t0", grid.n_t0}, {"n_A", grid.n_A}, {"A_range", {grid.A_min, grid.A_max}},
               {"t0_range", {grid.t0_min, grid.t0_max < 0 ? passive_stance_time(p, start) : grid.t0_max}}};
  char start_text[96];
  std::snprintf(start_text, sizeof start_text, "from apex xdot = %.3g m/s, y = %.3g m", start.xdot, start.y);
  SvgPlot plot = apex_plot("Reachable next apex states (" + a.params.set_label() + ") " + start_text);
  const std::vector<FamilyRegions> fams = family_regions(p, start, motions, grid);
  for (const FamilyRegions& f : fams) {
    j["families"][to_string(f.motion)] = to_json(f, p, no_limit, limit);
    draw_family(plot, f, family_color(f.motion), to_string(f.motion), no_limit, limit, true);
    // An empty region is said on stderr with its reason: region.json alone may never be read by a person.
    for (int lim = 0; lim < 2; ++lim)
      if ((lim == 0 ? no_limit : limit) && f.concave[lim].status() == RegionStatus::empty_spring_travel_exceeded)
        cli_stderr() << "note: " << to_string(f.motion) << " family, spring limit " << (lim ? "on" : "off")
                     << ": empty: all points exceed the spring travel (every completed step bottoms out below Lk_min = "
                     << p.Lk_min << " m)\n";
  }
  Style apex_mark = series_style(6, 2.2);
  apex_mark.marker = Marker::diamond;
  plot.points({{start.xdot, start.y}}, apex_mark, "apex start");
  if (a.summary) summarise(j["families"]);
  const FigureOptions fig = a.figure.resolve();
  write_figure(a.out, "region.svg", plot.render(fig, 0.75), fig);
  if (a.format == "csv") write_text_file(a.out, "region.csv", family_regions_csv(fams, no_limit, limit));
  // region.json always (summary form with --format csv): region compare and scripts read it.
  if (a.format == "csv" && !a.summary) summarise(j["families"]);
  write_json_result(j, a.out, "region.json", a.json);
  if (!a.json)
    cli_stderr() << "wrote " << a.out << "/region.json" << (a.format == "csv" ? ", region.csv" : "") << " and "
              << a.out << "/" << figure_names("region.svg", fig) << "\n";
}

// The methods of `reach`, in the order --help lists them.
const std::vector<ReachMethod>& reach_methods() {
  static const std::vector<ReachMethod> methods{{"sample", &add_sample_options, &run_sample},
                                                {"ocp", &add_reach_ocp_options, &run_reach_ocp}};
  return methods;
}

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
  cmd->add_option("--spring-limit", args->spring_limit, "spring-travel limit L_k >= Lk_min: on|off|both (default: both for --method sample, off for --method ocp, which takes on|off)");
  cmd->add_option("--out", args->out, "output folder")->capture_default_str();
  cmd->add_flag("--json", args->json, "also print the JSON result on stdout");
  cmd->add_option("--format", args->format, "json, or csv: region.csv (points and hull vertices) / "
                                            "boundary.csv (vertices) next to a summary JSON")->capture_default_str();
  cmd->add_flag("--summary", args->summary, "areas, statuses and counts only: no point lists, vertices or per-solve "
                                            "records (for big grids)");
  add_progress_option(cmd, &args->progress);
  only_with(cmd, "--summary", "--format", {"json"});  // --format csv writes the summary JSON already
  add_figure_options(cmd, &args->figure);
  // Which options each method added: one given to another method is an error, not silently ignored.
  auto owned = std::make_shared<std::vector<std::pair<std::string, std::vector<const CLI::Option*>>>>();
  for (const auto& m : reach_methods()) {
    const auto before = cmd->get_options();
    m.add_options(cmd);
    std::vector<const CLI::Option*> added;
    for (const CLI::Option* o : cmd->get_options())
      if (std::find(before.begin(), before.end(), o) == before.end()) added.push_back(o);
    owned->emplace_back(m.name, added);
  }
  cmd->callback([args, owned] {
    bool known = false;
    for (const auto& m : reach_methods()) known = known || m.name == args->method;
    if (!known) throw InputError("--method '" + args->method + "': expected one of the built methods");
    for (const auto& [method, options] : *owned)
      if (method != args->method)
        for (const CLI::Option* o : options)
          if (o->count() > 0 && o->get_name() != "--threads")  // --threads: sample and ocp both use it
            throw InputError(o->get_name() + " belongs to --method " + method + "; it has no effect with --method " +
                             args->method + " (leave it out, or run --method " + method + ")");
    for (const auto& m : reach_methods())
      if (m.name == args->method) return m.run(*args);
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
  cmd->add_option("--threads", grid->threads, "worker threads (0: every core)")->transform(count_in(0, 256))->capture_default_str();
  cmd->add_option("--out", args->out, "output folder")->capture_default_str();
  cmd->add_flag("--json", args->json, "also print the JSON result on stdout");
  add_progress_option(cmd, &args->progress);
  add_figure_options(cmd, &args->figure);
  cmd->callback([args, values, motion, grid] {
    const Params base = args->params.resolve();
    PrecompressionOptions o;
    o.values = parse_list_in(*values, "--values", 0, {-10.0, 10.0, "m"});
    const MotionClass drawn = parse_motion_class(*motion);
    const auto a = parse_apex(args->apex, "--apex");
    o.xdot = a[0];
    o.y = a[1];
    o.grid = parse_grid(base, *grid);  // the grid's size is checked before any work, not at the first value
    for (const double pc : o.values) {  // every value's parameters, named in the message, before any work
      Params p = base;
      set_param(p, "precompression", pc);
      validate(p, "--values " + format_value(pc));
    }
    o.progress = output().progress(args->progress);
    const PrecompressionResult r = precompression_regions(base, o);
    for (const PrecompressionValue& v : r.values) {  // the regions the spring limit empties, as reach says them
      std::string empty;
      for (const FamilyRegions& f : v.families)
        if (f.concave[1].status() == RegionStatus::empty_spring_travel_exceeded)
          empty += (empty.empty() ? "" : ", ") + to_string(f.motion);
      if (!empty.empty())
        cli_stderr() << "note: precompression " << v.precompression << " m, spring limit on: empty for " << empty
                     << ": all points exceed the spring travel\n";
    }
    nlohmann::json j = to_json(r, drawn);
    j["preset"] = args->params.preset_used();
    j["apex_in"] = {{"xdot", a[0]}, {"y", a[1]}};
    const SvgPlot plot =
        precompression_figure(r, drawn, "Precompression sweep, " + *motion + " step (" + args->params.set_label() + ")");
    const FigureOptions fig = args->figure.resolve();
    write_figure(args->out, "precompression.svg", plot.render(fig, 0.75), fig);
    write_json_result(j, args->out, "precompression.json", args->json);
    if (!args->json) {
      std::string exts;
      for (FigureFormat f : fig.formats) exts += std::string(exts.empty() ? "." : ", .") + to_string(f);
      cli_stderr() << "wrote " << args->out << "/precompression.json and " << exts << "\n";
    }
  });
}

}  // namespace

void add_reach_commands(CLI::App& app) {
  add_reach_command(app);
  add_precompression_command(app);
}

}  // namespace seahop::cli

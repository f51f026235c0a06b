// `seahop hopper-b step|bode|limits`: the vertical Hopper B model (paper Sec. III, V; docs/hopper_b.md).
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "common.h"
#include "option_checks.h"
#include "option_effects.h"
#include "seahop/base/input_file.h"
#include "seahop/base/errors.h"
#include "seahop/models/hopper_b/bode.h"
#include "seahop/models/hopper_b/limits.h"
#include "seahop/models/hopper_b/step.h"
#include "seahop/base/io.h"
#include "seahop/base/provenance.h"
#include "seahop/plot/svg.h"

namespace seahop::cli {
namespace {

// The two ball screws of Table IV, by their lead in m/rev: the unit of the `pitch` key (--set, --config),
// so that the option and the key read the same number.
constexpr double kScrewLeads[] = {0.002, 0.005};

struct HopperBOptions {
  double pitch = 0.002;  // [m/rev]
  double added_mass = 0.0;
  std::string config;
  std::vector<std::string> overrides;
  void add_to(CLI::App* cmd, double default_pitch) {
    pitch = default_pitch;
    cmd->add_option("--pitch", pitch, "ball-screw lead [m/rev], as the pitch key: 0.002 or 0.005 (Table IV's "
                                      "2 and 5 mm screws)")
        ->check(finite_number())
        ->capture_default_str();
    cmd->add_option("--added-mass", added_mass, "load on the frame over the base configuration [kg]")
        ->check(in_range({0.0, 1e4, "kg"}))
        ->capture_default_str();
    cmd->add_option("--config", config, "YAML file of hopper-b parameter keys (SI units) over the preset");
    cmd->add_option("--set", overrides, "override KEY=VALUE (repeatable, SI units); keys and ranges: " +
                                            hopper_b_key_help());
    only_when(  // --set pitch= replaces the preset's screw
        cmd, "--pitch", "without --set pitch=",
        [](const CLI::App& c) {
          for (const std::string& o : c.get_option("--set")->results())
            if (o.rfind("pitch=", 0) == 0) return false;
          return true;
        },
        [](const CLI::App&) { return std::string("with --set pitch="); });
  }
  HopperBParams resolve() const {
    if (pitch != kScrewLeads[0] && pitch != kScrewLeads[1]) {
      const bool mm = pitch == kScrewLeads[0] * 1e3 || pitch == kScrewLeads[1] * 1e3;
      throw InputError("--pitch " + format_value(pitch) + ": expected the ball-screw lead in m/rev, 0.002 or 0.005 " +
                       "(Table IV)" + (mm ? "; " + format_value(pitch) + " looks like mm/rev: " +
                                                format_value(pitch * 1e-3) : std::string()));
    }
    return resolve_hopper_b_params(pitch * 1e3, config, overrides, added_mass);  // the preset takes mm
  }
};

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}

struct StepArgs {
  HopperBOptions hb;
  HopperBStepOptions opt;
  std::string out = "hopper_b_step";
};

void run_step(const StepArgs& a) {
  if (a.opt.duration > a.opt.total_time) {  // the current beyond the simulated time changes nothing
    const double ms = a.opt.duration / 1000;
    throw InputError("--duration = " + format_value(a.opt.duration) + ": beyond --total-time " +
                     format_value(a.opt.total_time) + " s: expected seconds, at most " + format_value(a.opt.total_time) +
                     (a.opt.duration >= 1 && ms <= a.opt.total_time
                          ? " (" + format_value(a.opt.duration) + " looks like milliseconds: " + format_value(ms) + " s)"
                          : ""));
  }
  const HopperBParams p = a.hb.resolve();  // the options' ranges are checked by CLI11 (option_checks.h)
  const HopperBStepResult r = hopper_b_step(p, a.opt);
  std::string csv = "t_s,La_m,q_m,La_dot_m_per_s,q_dot_m_per_s,body_m,foot_m,current_A,energy_J\n";
  std::vector<Point2> body, vel, foot;
  for (const auto& s : r.samples) {
    csv += num(s.t) + "," + num(s.La) + "," + num(s.q) + "," + num(s.La_dot) + "," + num(s.q_dot) + "," +
           num(s.body) + "," + num(s.foot) + "," + num(s.current) + "," + num(s.energy) + "\n";
    body.push_back({s.t, 1e3 * s.body});
    foot.push_back({s.t, 1e3 * s.foot});
    vel.push_back({s.t, s.La_dot});
  }
  char title[160];
  std::snprintf(title, sizeof title, "Hopper B: %.3g A for %.3g s, pitch %.0f mm, added mass %.3g kg", a.opt.current,
                a.opt.duration, p.pitch * 1e3, p.added_mass);
  SvgPlot pb(std::string(title) + " - body position", "t [s]", "body y_M [mm] (0: spring on its stop, L_a = 0)");
  pb.line(body, series_style(0), "body (frame)").line(foot, series_style(1, 1.2), "foot clearance (airborne > 0)");
  SvgPlot pv("Actuator velocity", "t [s]", "L_a' [m/s]");
  pv.line(vel, series_style(2), "actuator velocity");
  write_text_file(a.out, "step.csv", csv);
  write_text_file(a.out, "step.svg", svg_document({pb, pv}));
  nlohmann::json j = {{"status", to_string(r.status)},
                      {"airborne_time_s", finite_or_null(r.airborne_time)},
                      {"max_foot_clearance_m", finite_or_null(r.max_foot)},
                      {"peak_actuator_velocity_m_per_s", finite_or_null(r.peak_La_dot)},
                      {"holding_current_A", finite_or_null(r.holding_current)},
                      {"current_A", a.opt.current},
                      {"duration_s", a.opt.duration},
                      {"parameters", to_json(p)}};
  write_json_result(j, a.out, "step.json", false);
  cli_stderr() << "step: " << to_string(r.status) << ", airborne " << r.airborne_time << " s; wrote " << a.out
            << "/step.csv, step.svg, step.json\n";
}

struct BodeArgs {
  HopperBOptions hb;
  double f_min = 0.1, f_max = 100.0;
  int points = 200;
  std::string out = "hopper_b_bode";
};

void run_bode(const BodeArgs& a) {
  const HopperBParams p = a.hb.resolve();
  if (!(a.f_max > a.f_min)) throw InputError("--f-min/--f-max: expected f_min < f_max [Hz]");
  const auto pts = hopper_b_bode(p, a.f_min, a.f_max, a.points);
  const std::string status = hopper_b_bode_status(p, pts);
  std::string csv = "f_Hz,actuator_m_per_A,body_m_per_A,actuator_dB,body_dB,actuator_phase_deg,body_phase_deg\n";
  std::vector<Point2> act, body, act_ph, body_ph;
  for (const auto& b : pts) {
    if (status != "ok") break;  // no rows rather than -inf dB: the status says why
    const double da = 20 * std::log10(b.actuator), db = 20 * std::log10(b.body);
    csv += num(b.f_hz) + "," + num(b.actuator) + "," + num(b.body) + "," + num(da) + "," + num(db) + "," +
           num(b.actuator_phase_deg) + "," + num(b.body_phase_deg) + "\n";
    act.push_back({b.f_hz, da});
    body.push_back({b.f_hz, db});
    act_ph.push_back({b.f_hz, b.actuator_phase_deg});
    body_ph.push_back({b.f_hz, b.body_phase_deg});
  }
  SvgPlot plot("Hopper B linearised standing model: magnitude", "frequency [Hz]", "|X / i| [dB re 1 m/A]");
  SvgPlot phase("Phase", "frequency [Hz]", "arg(X / i) [deg]");
  for (SvgPlot* panel : {&plot, &phase}) {
    const bool mag = panel == &plot;
    panel->log_x().line(mag ? act : act_ph, series_style(0), "actuator position L_a / current");
    panel->line(mag ? body : body_ph, series_style(1), "body position / current");
    Style lm = series_style(2, 1.0);
    lm.color = kLimitColor;
    lm.dash = "8,3";
    panel->vline(hopper_b_actuator_zero(p) / (2 * M_PI), lm, "actuator zero sqrt(k/M1)");
    lm.dash = "2,2";
    panel->vline(hopper_b_resonance(p) / (2 * M_PI), lm, "resonance");
  }
  write_text_file(a.out, "bode.csv", csv);
  write_text_file(a.out, "bode.svg", svg_document({plot, phase}));
  nlohmann::json j = {{"status", status},
                      {"actuator_zero_rad_per_s", finite_or_null(hopper_b_actuator_zero(p))},
                      {"resonance_rad_per_s", finite_or_null(hopper_b_resonance(p))},
                      {"points", status == "ok" ? pts.size() : 0},
                      {"parameters", to_json(p)}};
  write_json_result(j, a.out, "bode.json", false);
  cli_stderr() << "bode: " << status << "; wrote " << a.out << "/bode.csv, bode.svg, bode.json\n";
}

struct LimitsArgs {
  HopperBOptions hb;
  std::string out;
};

void run_limits(const LimitsArgs& a) {
  const HopperBParams p = a.hb.resolve();
  const HopperBLimits l = hopper_b_limits(p);
  nlohmann::json j = to_json(l);
  const bool finite = std::isfinite(l.force_max) && std::isfinite(l.v_no_load) && std::isfinite(l.v_max) &&
                      std::isfinite(l.a_max) && std::isfinite(l.spring_force_max);
  j["status"] = finite ? "ok" : "non_finite";
  j["units"] = {{"v_max", "m/s"}, {"a_max", "m/s^2"}};
  j["slip_params"] = to_json(hopper_b_slip_params(p));
  j["parameters"] = to_json(p);
  if (a.out.empty())
    print_json_result(with_provenance(j));
  else
    write_json_result(j, a.out, "limits.json", true);
}

}  // namespace

void add_hopper_b_commands(CLI::App& app) {
  auto* hb = app.add_subcommand("hopper-b", "Hopper B vertical 1-D series-elastic model (paper Sec. III, V)");
  hb->require_subcommand(1);

  auto sa = std::make_shared<StepArgs>();
  auto* step = hb->add_subcommand("step", "Current-step response from standing (Fig. 14): CSV, SVG and JSON");
  sa->hb.add_to(step, 0.005);
  step->add_option("--current", sa->opt.current, "step current [A]")
      ->check(in_range({-1e3, 1e3, "A"}))
      ->capture_default_str();
  step->add_option("--duration", sa->opt.duration, "how long the current is applied [s]")
      ->check(in_range({0.0, 60.0, "s"}))
      ->capture_default_str();
  step->add_option("--total-time", sa->opt.total_time, "simulated time [s] (RK4 steps of 10 us)")
      ->check(in_range({0.0, 60.0, "s", true}))
      ->capture_default_str();
  step->add_option("--out", sa->out, "output folder")->capture_default_str();
  step->callback([sa] { run_step(*sa); });

  auto ba = std::make_shared<BodeArgs>();
  auto* bode = hb->add_subcommand("bode", "Frequency response (magnitude and phase) of the linearised standing model (Fig. 13)");
  ba->hb.add_to(bode, 0.002);
  const Range frequency{1e-4, 1e6, "Hz"};
  bode->add_option("--f-min", ba->f_min, "lowest frequency [Hz]")->check(in_range(frequency))->capture_default_str();
  bode->add_option("--f-max", ba->f_max, "highest frequency [Hz]")->check(in_range(frequency))->capture_default_str();
  bode->add_option("--points", ba->points, "log-spaced frequencies")
      ->transform(count_in(2, limits::kMaxBodePoints))
      ->capture_default_str();
  bode->add_option("--out", ba->out, "output folder")->capture_default_str();
  bode->callback([ba] { run_bode(*ba); });

  auto la = std::make_shared<LimitsArgs>();
  auto* lim = hb->add_subcommand("limits", "SLIP actuator limits v_max [m/s] and worst-case a_max [m/s^2] from "
                                           "motor, screw and supply (JSON on stdout)");
  la->hb.add_to(lim, 0.002);
  lim->add_option("--out", la->out, "also write DIR/limits.json");
  lim->callback([la] { run_limits(*la); });
}

}  // namespace seahop::cli

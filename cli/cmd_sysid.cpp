// `seahop sysid simulate|fit`: synthetic drop-test logs and the joint Ceres fit (docs/sysid.md).
#include <filesystem>
#include <iostream>
#include <memory>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "common.h"
#include "option_checks.h"
#include "seahop/base/errors.h"
#include "seahop/base/io.h"
#include "seahop/base/provenance.h"
#include "seahop/plot/svg.h"
#include "seahop/base/validate.h"
#include "seahop/sysid/fit.h"
#include "seahop/sysid/simulate.h"

namespace seahop::cli {
namespace {

struct SimulateArgs {
  std::string truth, added = "0,1.5", out = "drops";
  sysid::SimulateOptions opt;
  double duration = 3.0;  // mean log length [s]
  FigureArgs figure;
};

// Each log is --duration +- 0.5 s long and holds up to 0.5 s before the release, so the shortest log must be
// longer than 0.5 s: --duration > 1 s.
const Range kDuration{1.0, 600.0, "s", true};
// The synthetic rig's sample rate and sensors (sysid/simulate.h checks the same ranges).
const Range kRate{1.0, 1e6, "Hz"}, kSensor{0.0, 0.01, "m"}, kSpikes{0.0, 1.0, "", false, true};

struct FitArgs {
  std::string manifest, out = ".";
  bool json = false;
  std::string covariance = "per-log";
  std::string progress = "auto";
  sysid::FitOptions opt;
  FigureArgs figure;
};

void run_simulate(const SimulateArgs& a) {
  sysid::DropTruth truth;
  if (!a.truth.empty()) truth = sysid::load_drop_truth(a.truth);
  sysid::SimulateOptions opt = a.opt;
  opt.added_masses = parse_list(a.added, "--added-masses");
  check_range(a.duration, "--duration", kDuration);
  opt.length_min = a.duration - 0.5;
  opt.length_max = a.duration + 0.5;
  const std::vector<sysid::SimulatedDrop> drops = sysid::simulate_drops(truth, opt);
  check_output_dir(a.out);
  std::vector<sysid::DropLog> logs;
  SvgPlot plot("Synthetic drop tests (first log per added mass)", "t [s]", "leg compression [mm]");
  double last_mass = -1;
  int series = 0;
  nlohmann::json nuisance = nlohmann::json::array();
  for (const auto& d : drops) {
    write_text_file(a.out, d.log.file, sysid::drop_log_csv(d.log));
    logs.push_back(d.log);
    nuisance.push_back({{"file", d.log.file}, {"added_mass", d.log.added_mass}, {"t_release", d.t_release},
                        {"height_offset", d.height_offset}});
    if (d.log.added_mass != last_mass && series < 5) {
      std::vector<Point2> pts;
      for (size_t j = 0; j < d.log.size(); j += 2) pts.push_back({d.log.t[j], 1e3 * d.log.leg_compression[j]});
      char label[64];
      std::snprintf(label, sizeof label, "%s, +%.2f kg", d.log.file.c_str(), d.log.added_mass);
      plot.line(pts, series_style(size_t(series++), 1.2), label);
      last_mass = d.log.added_mass;
    }
  }
  nlohmann::json truth_json = {{"k", truth.k}, {"precompression", truth.precompression}, {"M", truth.mass},
                               {"c_k", truth.damping}, {"F_k", truth.friction}, {"g", truth.g},
                               {"omega_n", std::sqrt(truth.k / truth.mass)},
                               {"zeta", truth.damping / (2 * std::sqrt(truth.k * truth.mass))},
                               {"seed", opt.seed}, {"logs", nuisance}};
  write_json_result(truth_json, a.out, "truth.json", false);
  const FigureOptions fig = a.figure.resolve();
  write_figure(a.out, "drops.svg", svg_document({plot}, fig), fig);
  // The manifest last: a folder with a manifest is complete.
  write_text_file(a.out, "manifest.yaml", sysid::manifest_yaml(logs));
  cli_stderr() << "wrote " << drops.size() << " logs and manifest.yaml to " << a.out << "\n";
}

void run_fit(const FitArgs& a) {
  sysid::validate(a.opt);  // ranges of --noise, --huber, --quantization, --max-iterations, --nominal-mass
  sysid::FitOptions opt = a.opt;
  if (a.covariance == "per-log") opt.covariance = sysid::FitOptions::Covariance::per_log_robust;
  else if (a.covariance == "white") opt.covariance = sysid::FitOptions::Covariance::white;
  else throw InputError("--covariance '" + a.covariance + "': expected per-log or white");
  const std::vector<sysid::DropLog> logs = sysid::read_manifest(a.manifest);
  opt.progress = output().progress(a.progress);
  const sysid::FitResult r = sysid::fit_drops(logs, opt);
  const nlohmann::json j = sysid::to_json(r);
  if (opt.covariance == sysid::FitOptions::Covariance::per_log_robust &&
      r.covariance_model == sysid::FitOptions::Covariance::white)
    cli_stderr() << "note: --covariance per-log needs at least 10 logs, " << logs.size()
              << " given: the sigmas use the white-noise model (solver.covariance_model = white)\n";
  const FigureOptions fig = a.figure.resolve();
  write_figure(a.out, "fit.svg", sysid::fit_plot_svg(logs, r, a.opt.g, fig), fig);
  // fitted.yaml only for a converged fit: a file that --config reads must not carry a failed estimate.
  if (r.status == sysid::FitStatus::converged)
    write_text_file(a.out, "fitted.yaml", sysid::fitted_yaml(r, a.opt.g));
  else {  // and an earlier converged fit's fitted.yaml must not stand beside this fit.json
    output().retire(a.out, "fitted.yaml");
    cli_stderr() << "fitted.yaml not written: fit status " << to_string(r.status)
                 << (r.status == sysid::FitStatus::implausible ? ": " + r.message : std::string()) << "\n";
  }
  write_json_result(j, a.out, "fit.json", a.json);
  if (!a.json)
    cli_stderr() << "fit " << to_string(r.status) << ", covariance " << to_string(r.covariance_status) << ": k = "
              << r.k.value << " N/m, M = " << r.mass.value << " kg; wrote " << a.out << "/fit.json, "
                 << (r.status == sysid::FitStatus::converged ? "fitted.yaml and " : "") << figure_names("fit.svg", fig) << "\n";
}

}  // namespace

void add_sysid_commands(CLI::App& app) {
  auto* sysid = app.add_subcommand("sysid", "System identification from Hopper B drop-test logs (Ceres)");
  sysid->require_subcommand(1);

  auto sa = std::make_shared<SimulateArgs>();
  auto* sim = sysid->add_subcommand("simulate", "Write synthetic drop-test logs (CSV) and their manifest");
  sim->add_option("--truth", sa->truth,
                  "YAML truth: k [N/m], precompression [m], M [kg], c_k [N s/m] or zeta [-], F_k [N], "
                  "g [m/s^2] (default: Table V, zeta 0.13, friction 2 N)");
  sim->add_option("--drops", sa->opt.drops_per_mass, "drops per added mass")
      ->transform(count_in(1, limits::kMaxDrops))
      ->capture_default_str();
  sim->add_option("--added-masses", sa->added, "comma-separated added masses [kg]")->capture_default_str();
  sim->add_option("--rate", sa->opt.rate, "sample rate [Hz]")->check(in_range(kRate))->capture_default_str();
  sim->add_option("--quantization", sa->opt.quantization, "encoder resolution [m] (0: none)")
      ->check(in_range(kSensor))
      ->capture_default_str();
  sim->add_option("--noise", sa->opt.noise, "Gaussian noise sigma per channel [m]")
      ->check(in_range(kSensor))
      ->capture_default_str();
  sim->add_option("--spikes", sa->opt.spikes, "fraction of samples hit by an outlier spike of 0.5-5 mm [0-1)")
      ->check(in_range(kSpikes))
      ->capture_default_str();
  sim->add_option("--duration", sa->duration, "mean log length [s] (each log is +-0.5 s of it)")
      ->check(in_range(kDuration))
      ->capture_default_str();
  sim->add_option("--seed", sa->opt.seed, "random seed (same seed, same logs)")->transform(seed_value())->capture_default_str();
  sim->add_option("--out", sa->out, "output folder (logs, manifest.yaml, truth.json, drops.svg)")->capture_default_str();
  add_figure_options(sim, &sa->figure);
  sim->callback([sa] { run_simulate(*sa); });

  auto fa = std::make_shared<FitArgs>();
  auto* fit = sysid->add_subcommand("fit", "Fit k, precompression, M, c_k, F_k jointly over the logs; writes fit.json, fitted.yaml, fit.svg");
  fit->add_option("manifest", fa->manifest, "manifest YAML listing the logs and their added_mass [kg]")->required();
  fit->add_flag("--json", fa->json, "also print the result JSON on stdout");
  fit->add_option("--noise", fa->opt.noise,
                  "measurement noise sigma [m] in [0, 0.01]; 0: estimated, sigmas scaled by the residual variance")
      ->check(finite_number())
      ->capture_default_str();
  fit->add_option("--huber", fa->opt.huber, "Huber threshold in noise sigmas, per sample, in [0.1, 100] (0: least "
                                            "squares; e.g. 1.345 for logs with spikes)")
      ->check(finite_number())
      ->capture_default_str();
  fit->add_option("--max-iterations", fa->opt.max_iterations, "Levenberg-Marquardt iteration limit")
      ->transform(count_in(1, 100000))
      ->capture_default_str();
  fit->add_option("--quantization", fa->opt.quantization,
                  "encoder resolution [m] in [0, 0.01]: -1 detects it from the readings, 0 treats them as unrounded")
      ->check(finite_number())
      ->capture_default_str();
  fit->add_option("--covariance", fa->covariance,
                  "sigma model: per-log (sandwich over logs, default) or white (ceres::Covariance x residual variance)")
      ->capture_default_str();
  fit->add_flag("--numeric-diff", fa->opt.numeric_diff, "central differences instead of autodiff (slower)");
  fit->add_flag("--verbose", fa->opt.verbose, "let Ceres' own log messages through to stderr");
  fit->add_option("--nominal-mass", fa->opt.nominal_mass,
                  "starting base mass [kg] in [0.01, 1e4] when k and M are not separable")
      ->check(finite_number())
      ->capture_default_str();
  fit->add_option("--out", fa->out, "output folder for fit.json, fitted.yaml (a --config file) and fit.svg")->capture_default_str();
  add_progress_option(fit, &fa->progress);
  add_figure_options(fit, &fa->figure);
  fit->callback([fa] { run_fit(*fa); });
}

}  // namespace seahop::cli

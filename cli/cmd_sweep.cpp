// `seahop sweep SPEC.yaml --out DIR`: a design sweep over the parameter space on all cores of one machine
// (threads) or a cluster (mpirun/srun), resumable from its journal.

#include <csignal>
#include <iostream>

#include "commands.h"
#include "common.h"
#include "farm_command.h"
#include "option_checks.h"
#include "option_effects.h"
#include "seahop/base/errors.h"
#include "seahop/base/io.h"
#include "seahop/sweep/sweep.h"

namespace seahop::cli {
namespace {

struct SweepCommandOptions {
  std::string spec, out;
  FarmCommandOptions farm;
  bool resume = false;
  bool time_column = true;
  std::string progress = "auto";  // --progress on|off|auto
};

// Heartbeat silence before a worker counts as lost: bounded, so that the deadline it sets never overflows.
const Range kWorkerTimeout{0.0, 1e6, "s", true};

// Rank 0 or the only process: journal, run, files. `remote` is null for the threads engine.
int coordinate(const SweepCommandOptions& o, const SweepSpec& spec, const std::vector<SweepDesign>& designs,
               parallel::RemoteWorkers* remote, int threads) {
  const Progress progress = output().progress(o.progress);  // checks the mode before anything is written
  ensure_directory(o.out);
  SweepJournal journal(o.out, spec, static_cast<int>(designs.size()), o.resume);
  const int n = static_cast<int>(designs.size());
  const int already = static_cast<int>(journal.done().size());
  if (already > 0) std::cerr << "resuming: " << already << " of " << n << " designs in " << journal.path() << "\n";
  const int signal_after = farm_test_signal_after();  // tests: SIGTERM after that many designs
  SweepRunOptions run;
  run.threads = threads;
  if (const auto hook = farm_test_hooks()) run.on_start = [hook](int index, int attempt) { hook(0, index, attempt); };
  run.interrupted = farm_interrupted;
  run.on_result = [&](int done, int total, const SweepResult&) {
    report(progress, "designs", done, total);
    if (signal_after >= 0 && done - already == signal_after) std::raise(SIGTERM);
  };
  const std::vector<SweepResult> results = run_sweep(spec, designs, journal, run, remote);
  output().end_progress();
  if (farm_interrupted()) {
    int done = 0;
    for (const auto& r : results) done += r.index >= 0;
    std::cerr << "seahop sweep: interrupted (signal " << farm_signal() << "): " << done << " of " << n
              << " designs are in " << journal.path() << "; run again with --resume for the rest\n";
    std::_Exit(128 + farm_signal());  // designs in flight are abandoned, not waited for
  }
  // Pictures and sweep.json first, sweep.csv last: a folder with sweep.csv is complete.
  for (const auto& [name, svg] : sweep_pictures(spec, designs, results)) write_text_file(o.out, name, svg);
  write_json_result(sweep_json(spec, designs, results), o.out, "sweep.json", false);
  write_text_file(o.out, "sweep.csv", sweep_csv(spec, designs, results, o.time_column));
  int failed = 0;
  for (const auto& r : results) failed += r.status != "ok";
  cli_stderr() << "wrote " << o.out << "/sweep.csv, sweep.json and the pictures: " << n << " designs, " << failed
            << " with a failed metric (see status)\n";
  return 0;
}

}  // namespace

void add_sweep_command(CLI::App& app) {
  auto o = std::make_shared<SweepCommandOptions>();
  auto* cmd = app.add_subcommand(
      "sweep",
      "design sweep: the figures of the analysis commands (neutral angle, passive precompression, family and "
      "true-boundary areas, deadbeat terrain tolerance, enforced-symmetry feasibility, passive bottoming-out) over a "
      "grid of parameters, on all cores or under mpirun/srun; resumable. Writes DIR/sweep.csv, sweep.json, "
      "journal.jsonl and sweep_METRIC.svg (docs/sweep.md)");
  cmd->add_option("spec", o->spec, "sweep spec (YAML): preset/config/set, apex, alpha_td, vary, combine, metrics, options")
      ->required();
  cmd->add_option("--out", o->out, "output folder (required unless --dry-run)");
  cmd->add_option("--threads", o->farm.threads,
                  "worker threads per process (default: all cores; under MPI the cores of a node shared among its ranks)")
      ->transform(count_in(0, 1024));  // 0: all cores, as the default
  cmd->add_flag("--resume", o->resume, "continue the sweep whose journal is in DIR: compute only the missing designs");
  auto no_time = std::make_shared<bool>(false);
  cmd->add_flag("--no-time", *no_time,
                "leave the time_s column out of sweep.csv (then the file is byte-for-byte reproducible across runs and engines)");
  auto dry_run = std::make_shared<bool>(false);
  add_progress_option(cmd, &o->progress);
  cmd->add_flag("--dry-run", *dry_run, "check the spec and every design, print the designs and columns, compute nothing");
  cmd->add_option("--engine", o->farm.engine, "auto (MPI when started by mpirun/srun, else threads), threads or mpi")
      ->capture_default_str();
  cmd->add_option("--worker-timeout", o->farm.worker_timeout_s,
                  "[mpi] seconds without a heartbeat after which a worker's designs are handed out again")
      ->check(in_range(kWorkerTimeout))
      ->capture_default_str();
  only_with(cmd, "--worker-timeout", "--engine", {"auto", "mpi"});
  cmd->callback([o, no_time, dry_run] {
    o->time_column = !*no_time;
    check_farm_options(o->farm);
    // The spec and every design are checked before MPI starts or anything is written.
    const SweepSpec spec = load_sweep_spec(o->spec);
    const std::vector<SweepDesign> designs = sweep_designs(spec);
    if (*dry_run) {
      cli_stdout() << "spec " << o->spec << ": " << designs.size() << " designs (" << (spec.zip ? "zip" : "product")
                << " of";
      for (const auto& a : spec.axes) cli_stdout() << " " << a.key << "[" << a.values.size() << "]";
      cli_stdout() << ")\ncolumns:";
      for (const auto& a : spec.axes) cli_stdout() << " " << a.key;
      for (const auto& m : spec.metrics)
        for (const auto& c : m->columns()) cli_stdout() << " " << c;
      cli_stdout() << " status" << (o->time_column ? " time_s" : "") << "\n";
      return;
    }
    if (o->out.empty()) throw InputError("--out DIR is required");
    install_farm_signal_handlers();
    parallel::FarmTasks tasks = sweep_tasks(spec, designs);  // what the worker ranks run
    tasks.on_start = farm_test_hooks();
    const int code = run_farm_command(o->farm, tasks, [&](parallel::RemoteWorkers* remote, int threads) {
      return coordinate(*o, spec, designs, remote, threads);
    });
    if (code != 0) std::exit(code);
  });
}

}  // namespace seahop::cli

// `seahop viability`: robust viability kernels and capture basins over unsensed terrain (viability/), its
// first round's transition maps on a farm (threads, or the ranks of an MPI job; viability/farm.h), journaled
// in the output folder so that a killed run resumes.
#include <sched.h>

#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <memory>
#include <thread>

#include <nlohmann/json.hpp>

#include "commands.h"
#include "common.h"
#include "farm_command.h"
#include "option_effects.h"
#include "output_session.h"
#include "seahop/base/errors.h"
#include "seahop/base/io.h"
#include "seahop/viability/farm.h"
#include "viability_options.h"

namespace seahop::cli {
namespace {

// Rank 0 or the only process: the journal, phase 1 on the farm, phase 2 on this process's threads, the files.
int coordinate(const ViabilityArgs& args, const viability::ViabilityProblem& problem, parallel::FarmTasks tasks,
               parallel::RemoteWorkers* remote, int threads) {
  const auto t_start = std::chrono::steady_clock::now();
  const Params& p = problem.params();
  viability::ViabilityOptions o = problem.options();
  o.workers = threads;
  o.progress = output().progress(args.progress);  // checks the mode before anything is written
  // A run that writes no files (the Python module without out=) journals into a folder of its own, removed
  // after: nothing appears in the output folder, and nothing is there to resume from.
  std::string journal_dir = args.out;
  struct RemovedAfter {
    std::string dir;
    ~RemovedAfter() {
      std::error_code ec;
      if (!dir.empty()) std::filesystem::remove_all(dir, ec);
    }
  } scratch;
  if (!output().writes_files()) {
    if (args.resume) throw InputError("--resume: this run writes no files, so it has no journal to resume");
    char name[] = "/tmp/seahop_viability_XXXXXX";
    if (!mkdtemp(name)) throw std::runtime_error("seahop viability: cannot create a folder for the journal in /tmp");
    journal_dir = scratch.dir = name;
  }
  ensure_directory(journal_dir);
  viability::ViabilityJournal journal(journal_dir, problem, args.resume);
  const int already = static_cast<int>(journal.done().size());
  if (already > 0)
    std::cerr << "resuming: " << already << " of " << tasks.n << " chunks of the first round in " << journal.path() << "\n";
  const int signal_after = farm_test_signal_after();
  parallel::FarmOptions fo;
  fo.threads = threads;
  fo.interrupted = farm_interrupted;
  fo.on_result = [&](int done, int total, int, const std::string&) {
    report(o.progress, "first round (transition maps)", done, total);
    if (signal_after >= 0 && done - already == signal_after) std::raise(SIGTERM);
  };
  const std::vector<std::string> lines = parallel::run_farm(tasks, journal.file(), fo, remote);
  if (farm_interrupted()) {
    output().end_progress();
    int done = 0;
    for (const auto& l : lines) done += !l.empty();
    std::cerr << "seahop viability: interrupted (signal " << farm_signal() << "): " << done << " of " << tasks.n
              << " chunks of the first round are in " << journal.path() << "; run again with --resume for the rest\n";
    std::_Exit(128 + farm_signal());  // chunks in flight are abandoned, not waited for
  }
  viability::TransitionCache cache(problem.map());
  for (const std::string& line : lines) viability::preload(cache, viability::FirstRoundCodec::from_json(nlohmann::json::parse(line)));
  const long farmed = cache.transitions();
  // Phase 2 is rank 0's alone. Under MPI with the threads left to seahop (--threads 0), each rank had its share
  // of its node's cores during the farm; the node's other ranks are idle now, so rank 0 takes all of its cores,
  // as a run on threads does (on 2 cores, `mpirun -n 2` would otherwise run the later rounds on one).
  const int phase2_threads = remote && args.farm.threads == 0
                                 ? static_cast<int>(std::max(1u, std::thread::hardware_concurrency()))
                                 : threads;
  o.workers = phase2_threads;  // --max-terrain's kernels too
  if (remote && args.farm.threads == 0) {
    cpu_set_t cpus;
    CPU_ZERO(&cpus);
    const int bound = sched_getaffinity(0, sizeof cpus, &cpus) == 0 ? CPU_COUNT(&cpus) : phase2_threads;
    if (bound < phase2_threads)
      std::cerr << "note: rank 0 is bound to " << bound << " of this node's " << phase2_threads
                << " cores (mpirun binds each rank to a core), so the rounds after the first run on "
                << (bound == 1 ? "it" : "them") << " alone; mpirun --bind-to none lets them use every core\n";
  }
  viability::ViabilityResult r = viability::viability(problem, cache, phase2_threads);
  r.time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  nlohmann::json j = viability::to_json(r);
  if (args.max_terrain) {
    // Kernels of other terrain bounds: problems of their own, on this process's threads.
    const viability::MaxTerrain m = viability::max_terrain(p, o, args.max_terrain_hi);
    j["max_terrain"] = {{"D_m", finite_or_null(m.D)},
                        {"bracket_m", m.bracket},
                        {"search_hi_m", args.max_terrain_hi},
                        {"at_search_hi", std::isfinite(m.D) && m.D >= args.max_terrain_hi},
                        {"kernels", m.kernels},
                        {"class", to_string(o.motion)}};
  }
  j["preset"] = args.params.preset_used();
  j["parameters"] = to_json(p);
  output().end_progress();
  const std::string title = "Viability kernel, " + to_string(o.motion) + " stance, unsensed |dh| <= " +
                            std::to_string(o.terrain).substr(0, 5) + " m (" + args.params.set_label() + ")";
  const FigureOptions fig = args.figure.resolve();
  write_figure(args.out, "viability.svg", viability::viability_svg(r, title, fig), fig);
  write_text_file(args.out, "viability.csv", viability::viability_csv(r));
  write_json_result(j, args.out, "viability.json", args.json);
  if (!args.json)
    cli_stderr() << "wrote " << args.out << "/viability.json, viability.csv and " << figure_names("viability.svg", fig) << " (kernel "
                 << r.conservative.size() << " of " << r.grid.nodes() << " states, optimistic " << r.optimistic.size()
                 << "; " << r.transitions << " apex maps, " << farmed << " of them in the first round on the farm, in "
                 << r.time_s << " s)\n";
  return 0;
}

}  // namespace

void add_viability_command(CLI::App& app) {
  auto args = std::make_shared<ViabilityArgs>();
  args->params.preset = "new";
  auto* cmd = app.add_subcommand(
      "viability",
      "robust viability kernel over unsensed terrain: the apex states from which the hopper keeps running "
      "forever whatever ground change |dh| <= D each step meets, with the touchdown angle committed at the apex "
      "and the stance motion chosen after touchdown; conservative and optimistic kernels, the fraction of "
      "viable angles, a policy, capture basins of a target and the largest D (docs/viability.md)");
  add_viability_options(cmd, *args);
  only_with(cmd, "--worker-timeout", "--engine", {"auto", "mpi"});
  cmd->callback([args, cmd] {
    check_farm_options(args->farm);
    const Params p = args->params.resolve();
    const viability::ViabilityOptions o = viability_options(*args, *cmd, p);
    check_output_dir(args->out);
    // Every rank builds the same problem from the same options; its first round is the farm's tasks.
    const viability::ViabilityProblem problem(p, o);
    install_farm_signal_handlers();
    parallel::FarmTasks tasks = viability::first_round_farm_tasks(problem);
    tasks.on_start = farm_test_hooks();
    const int code = run_farm_command(args->farm, tasks, [&](parallel::RemoteWorkers* remote, int threads) {
      return coordinate(*args, problem, tasks, remote, threads);
    });
    if (code != 0) std::exit(code);
  });
}

}  // namespace seahop::cli

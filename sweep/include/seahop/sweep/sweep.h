#pragma once
// Design sweeps: a grid (or zip) of parameter values, and for every design the figures of the analysis
// commands (neutral angle, passive precompression, sampled-family areas, true-boundary area, deadbeat
// terrain tolerance, enforced-symmetry feasibility, passive bottoming-out), each computed by the same library
// call with the same defaults as the matching command, so a sweep row equals what the commands print.
//
// The spec is YAML (docs/sweep.md):
//   preset: initial        config: FILE.yaml        set: {key: value}
//   apex: [1.0, 0.7]       alpha_td: neutral        (or degrees)
//   vary: {KEY: [v, ...] | {from: A, to: B, steps: N, scale: linear|log}}   KEY: a parameter, apex_xdot,
//         apex_y or alpha_td [deg]
//   combine: product | zip
//   metrics: [NAME, ...]   options: {NAME: {option: value}}
// load_sweep_spec checks all of it, and every design's parameters, before any work: a bad spec throws
// InputError "FILE:LINE: key: what was expected".
//
// Results are plain data (SweepResult) so that any engine of the farm (threads or processes here, MPI in the
// command) produces the same rows: a result travels as one JSON line (the journal format), and the CSV is
// written from it.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "seahop/models/params.h"
#include "seahop/parallel/farm.h"
#include "seahop/parallel/journal.h"
#include "seahop/plot/figure.h"

namespace seahop {

// One varied key and its values, in design order.
struct SweepAxis {
  std::string key;            // a parameter key, "apex_xdot", "apex_y" or "alpha_td" [deg]
  std::vector<double> values;
  bool log_scale = false;     // {scale: log}: pictures use a log axis
  int line = 0;               // spec line (messages)
};

class SweepMetric;  // sweep/src/metrics.cpp: one per metric name

struct SweepSpec {
  std::string file;                 // the spec's path (messages)
  nlohmann::json source;            // the spec as read (sweep.json, journal identity)
  Params base;                      // preset -> config -> set
  double apex_xdot = 1.0, apex_y = 0.7;  // [m/s], [m]
  bool alpha_neutral = true;        // alpha_td: neutral ...
  double alpha_td_deg = 0;          // ... or this [deg]
  std::vector<SweepAxis> axes;
  bool zip = false;                 // combine: zip (else product, the first key slowest)
  std::vector<std::shared_ptr<const SweepMetric>> metrics;
};

// One point of the sweep.
struct SweepDesign {
  int index = 0;
  std::vector<double> values;       // one per axis
  Params p;
  double xdot = 1.0, y = 0.7;       // apex start
  bool alpha_neutral = true;
  double alpha_td_deg = 0;
};

// Parses and checks the spec file, expands the designs and validates each one's parameters. Throws
// InputError("FILE:LINE: KEY: ...").
SweepSpec load_sweep_spec(const std::string& path);
std::vector<SweepDesign> sweep_designs(const SweepSpec& spec);

// The figures one metric gives for one design. `values` has one entry per column of the metric, null when
// the metric failed for this design (status says why; never NaN).
struct MetricResult {
  std::string name;
  std::string status = "ok";
  std::vector<std::string> columns;  // CSV names, e.g. "family_area.accel.limit"
  nlohmann::json values = nlohmann::json::array();
};

class SweepMetric {
 public:
  virtual ~SweepMetric() = default;
  virtual std::string name() const = 0;
  // The CSV column names (fixed by the options, so a failed design still fills every column).
  virtual std::vector<std::string> columns() const = 0;
  // The options as given and defaulted (sweep.json).
  virtual nlohmann::json options_json() const = 0;
  // Rejects a design the options do not fit (InputError naming the option's line), before any work.
  virtual void check(const SweepDesign& d) const;
  virtual MetricResult evaluate(const SweepDesign& d) const = 0;
  // False for metrics that solve OCPs: Ipopt's sequential MUMPS keeps global state, so designs of a sweep
  // with such a metric run in worker processes instead of threads.
  virtual bool thread_safe() const { return true; }
};

// The metric names, and one metric from its name and options (a YAML mapping read into JSON, with the spec
// line of every key in `lines`). Throws InputError naming `where` for an unknown metric or option.
const std::vector<std::string>& sweep_metric_names();
std::shared_ptr<const SweepMetric> make_sweep_metric(const std::string& name, const nlohmann::json& options,
                                                     const std::function<std::string(const std::string&)>& where);

// The outcome of one design: what travels from a worker, what the journal holds.
struct SweepResult {
  int index = -1;
  std::vector<MetricResult> metrics;
  std::string status = "ok";        // "ok", or "METRIC:STATUS;..." for the metrics that failed
  double time_s = 0;
};
SweepResult evaluate_design(const SweepSpec& spec, const SweepDesign& d);
nlohmann::json to_json(const SweepResult& r);        // one journal line
SweepResult sweep_result_from_json(const nlohmann::json& j);  // throws std::runtime_error on a bad line

// The output files. csv: the varied keys, every metric column, status, time_s (unless !time_column); one row
// per design in design order; numbers in their shortest exact form, empty cells for failed values.
std::string sweep_csv(const SweepSpec& spec, const std::vector<SweepDesign>& designs,
                      const std::vector<SweepResult>& results, bool time_column = true);
nlohmann::json sweep_json(const SweepSpec& spec, const std::vector<SweepDesign>& designs,
                          const std::vector<SweepResult>& results);
// Pictures: {file name, SVG}. Two varied keys: a heat map per metric (one panel per column); one key (or zip):
// line plots; more keys: one picture per pair of keys with the others at their first value (said in the title).
std::vector<std::pair<std::string, std::string>> sweep_pictures(const SweepSpec& spec,
                                                                const std::vector<SweepDesign>& designs,
                                                                const std::vector<SweepResult>& results,
                                                                const FigureOptions& fig = {});

// A design's result as a journal line (the codec of parallel::Journal and of the farm's results).
struct SweepCodec {
  using Result = SweepResult;
  static nlohmann::json to_json(const SweepResult& r);
  static SweepResult from_json(const nlohmann::json& j) { return sweep_result_from_json(j); }
  static int index(const SweepResult& r) { return r.index; }
};

// The journal DIR/journal.jsonl (seahop/parallel/journal.h): a header line naming the spec, then one line per
// finished design, each written, flushed and fsynced at once. Reading skips a torn last line (a run killed
// while writing). done() holds the designs read back on resume; append(r) journals one.
class SweepJournal : public parallel::Journal<SweepCodec> {
 public:
  // Opens DIR/journal.jsonl. With resume, the existing journal must belong to this spec (else InputError);
  // without resume an existing journal is an InputError (nothing is overwritten), and so is a journal path
  // that is not a file.
  SweepJournal(const std::string& dir, const SweepSpec& spec, int designs, bool resume);
};

// Identity of a sweep (spec and designs) for the journal header.
std::string sweep_identity(const SweepSpec& spec, int designs);

// The designs as the tasks of a farm (seahop/parallel/farm.h): a task's result is its journal line; the
// local workers are processes when a metric is not thread-safe. The engines (threads here, MPI in the
// command) run these same tasks.
parallel::FarmTasks sweep_tasks(const SweepSpec& spec, const std::vector<SweepDesign>& designs);

struct SweepRunOptions {
  int threads = 1;                    // local workers (threads, or processes when a metric is not thread-safe)
  std::function<bool()> interrupted;  // polled; true: stop handing out, return (journal kept)
  std::function<void(int done, int total, const SweepResult&)> on_result;  // after each journal line
  std::function<void(int index, int attempt)> on_start;  // FarmTasks::on_start of the local workers
};

// Runs every design not yet in the journal on the farm; returns the results in design order (entries of
// designs not run, when interrupted, have index -1). Results come back in any order and are journaled as
// they arrive.
std::vector<SweepResult> run_sweep(const SweepSpec& spec, const std::vector<SweepDesign>& designs,
                                   SweepJournal& journal, const SweepRunOptions& opt,
                                   parallel::RemoteWorkers* remote = nullptr);

// Number formatting shared by the CSV and the tests: the shortest text that reads back as the same double.
std::string shortest_number(double v);

}  // namespace seahop

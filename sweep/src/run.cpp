// Running a sweep: its journal and its designs as the tasks of a farm (seahop/parallel/farm.h), which hands
// them out one at a time to whichever worker is free, local or remote.
#include <algorithm>
#include <charconv>

#include "seahop/base/errors.h"
#include "seahop/sweep/sweep.h"

namespace seahop {

std::string shortest_number(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

nlohmann::json to_json(const SweepResult& r) {
  nlohmann::json m = nlohmann::json::object();
  for (const MetricResult& x : r.metrics) {
    nlohmann::json vals = nlohmann::json::object();
    for (size_t i = 0; i < x.columns.size(); ++i) vals[x.columns[i]] = x.values[i];
    m[x.name] = {{"status", x.status}, {"values", vals}};
  }
  return {{"index", r.index}, {"status", r.status}, {"time_s", r.time_s}, {"metrics", m}};
}

SweepResult sweep_result_from_json(const nlohmann::json& j) {
  SweepResult r;
  r.index = j.at("index").get<int>();
  r.status = j.at("status").get<std::string>();
  r.time_s = j.at("time_s").get<double>();
  for (auto it = j.at("metrics").begin(); it != j.at("metrics").end(); ++it) {
    MetricResult x;
    x.name = it.key();
    x.status = it.value().at("status").get<std::string>();
    for (auto v = it.value().at("values").begin(); v != it.value().at("values").end(); ++v) {
      x.columns.push_back(v.key());
      x.values.push_back(v.value());
    }
    r.metrics.push_back(std::move(x));
  }
  return r;
}

std::string sweep_identity(const SweepSpec& spec, int designs) {
  nlohmann::json metrics = nlohmann::json::object();
  for (const auto& m : spec.metrics) metrics[m->name()] = m->options_json();
  const std::string text = nlohmann::json({{"spec", spec.source}, {"metrics", metrics}, {"designs", designs}}).dump();
  return parallel::journal_identity(text);  // a change of the spec is a different sweep
}

namespace {

// The journal's words: a task is a design, the run is a spec.
parallel::JournalWords sweep_words() {
  parallel::JournalWords w;
  w.task = "design";
  w.earlier_run = "a journal of an earlier run is here: pass --resume to continue it, or choose another --out";
  w.other_run =
      "written for a different spec or seahop build; --resume needs the same spec (choose another --out for a new sweep)";
  return w;
}

}  // namespace

nlohmann::json SweepCodec::to_json(const SweepResult& r) { return seahop::to_json(r); }

SweepJournal::SweepJournal(const std::string& dir, const SweepSpec& spec, int designs, bool resume)
    : Journal(dir + "/journal.jsonl", {{"journal", "seahop sweep"}, {"designs", designs}, {"spec", spec.file}},
              "sweep_identity", sweep_identity(spec, designs), designs, resume, sweep_words()) {}

parallel::FarmTasks sweep_tasks(const SweepSpec& spec, const std::vector<SweepDesign>& designs) {
  parallel::FarmTasks t;
  t.n = static_cast<int>(designs.size());
  t.name = "sweep";
  t.task = "design";
  t.thread_safe = std::all_of(spec.metrics.begin(), spec.metrics.end(), [](const auto& m) { return m->thread_safe(); });
  t.run = [&spec, &designs](int index) { return to_json(evaluate_design(spec, designs[index])).dump(); };
  // A design that killed two workers: every metric failed with worker_died.
  t.died = [&spec](int index) {
    SweepResult r;
    r.index = index;
    for (const auto& m : spec.metrics) {
      MetricResult x{m->name(), "worker_died", m->columns(), nlohmann::json::array()};
      for (size_t i = 0; i < x.columns.size(); ++i) x.values.push_back(nullptr);
      r.metrics.push_back(std::move(x));
      r.status += (r.status.empty() ? "" : ";") + m->name() + ":worker_died";
    }
    return to_json(r).dump();
  };
  return t;
}

std::vector<SweepResult> run_sweep(const SweepSpec& spec, const std::vector<SweepDesign>& designs,
                                   SweepJournal& journal, const SweepRunOptions& opt,
                                   parallel::RemoteWorkers* remote) {
  parallel::FarmTasks tasks = sweep_tasks(spec, designs);
  if (opt.on_start) tasks.on_start = [f = opt.on_start](int, int index, int attempt) { f(index, attempt); };
  const int n = tasks.n;
  parallel::FarmOptions fo;
  fo.threads = opt.threads;
  fo.interrupted = opt.interrupted;
  if (opt.on_result)
    fo.on_result = [&](int done, int total, int, const std::string& line) {
      opt.on_result(done, total, sweep_result_from_json(nlohmann::json::parse(line)));
    };
  const std::vector<std::string> lines = parallel::run_farm(tasks, journal.file(), fo, remote);
  std::vector<SweepResult> results(n);  // index -1: not run
  for (int i = 0; i < n; ++i)
    if (!lines[i].empty()) results[i] = sweep_result_from_json(nlohmann::json::parse(lines[i]));
  return results;
}

}  // namespace seahop

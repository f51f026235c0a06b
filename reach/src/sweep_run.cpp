// Running a sweep: the journal (one fsynced JSON line per finished design), the worker threads, and the
// coordinator that hands designs out one at a time to whichever worker is free, local or remote.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <charconv>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

#include "seahop/models/errors.h"
#include "seahop/reach/sweep.h"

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
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a: a change of the spec is a different sweep
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

SweepJournal::SweepJournal(const std::string& dir, const SweepSpec& spec, int designs, bool resume)
    : path_(dir + "/journal.jsonl") {
  const std::string id = sweep_identity(spec, designs);
  struct stat st {};
  const bool exists = ::stat(path_.c_str(), &st) == 0;
  if (exists && !resume)
    throw InputError(path_ + ": a journal of an earlier run is here: pass --resume to continue it, or choose another --out");
  off_t good_end = 0;
  if (exists) {
    std::ifstream in(path_, std::ios::binary);
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    size_t pos = 0;
    int line = 0;
    std::vector<bool> seen(designs, false);
    while (pos < text.size()) {
      const size_t nl = text.find('\n', pos);
      if (nl == std::string::npos) break;  // a torn last line: the design was in flight, it runs again
      ++line;
      nlohmann::json j;
      try {
        j = nlohmann::json::parse(text.substr(pos, nl - pos));
      } catch (const std::exception&) {
        throw InputError(path_ + ":" + std::to_string(line) + ": not a journal line (the journal is damaged)");
      }
      if (line == 1) {
        if (!j.contains("sweep_identity") || j["sweep_identity"] != id)
          throw InputError(path_ + ": written for a different spec or seahop build; --resume needs the same spec "
                           "(choose another --out for a new sweep)");
      } else {
        SweepResult r;
        try {
          r = sweep_result_from_json(j);
        } catch (const std::exception&) {
          throw InputError(path_ + ":" + std::to_string(line) + ": not a design result (the journal is damaged)");
        }
        if (r.index < 0 || r.index >= designs)
          throw InputError(path_ + ":" + std::to_string(line) + ": design index out of range");
        if (!seen[r.index]) done_.push_back(std::move(r));
        seen[r.index] = true;
      }
      pos = nl + 1;
      good_end = static_cast<off_t>(pos);
    }
  }
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  if (fd_ < 0) throw InputError(path_ + ": cannot open the journal for writing");
  if (exists && ::ftruncate(fd_, good_end) != 0) throw std::runtime_error(path_ + ": cannot drop the torn last line");
  if (good_end == 0) {
    const std::string header =
        nlohmann::json({{"journal", "seahop sweep"}, {"sweep_identity", id}, {"designs", designs}, {"spec", spec.file}})
            .dump() + "\n";
    if (::write(fd_, header.data(), header.size()) != static_cast<ssize_t>(header.size()) || ::fsync(fd_) != 0)
      throw std::runtime_error(path_ + ": cannot write the journal");
  }
}

SweepJournal::~SweepJournal() {
  if (fd_ >= 0) ::close(fd_);
}

void SweepJournal::append(const SweepResult& r) {
  const std::string line = to_json(r).dump() + "\n";
  // One write of the whole line, then fsync: a crash leaves whole lines and at most one torn last line.
  if (::write(fd_, line.data(), line.size()) != static_cast<ssize_t>(line.size()) || ::fsync(fd_) != 0)
    throw std::runtime_error(path_ + ": cannot append to the journal");
}

struct SweepWorkerPool::Impl {
  const SweepSpec& spec;
  const std::vector<SweepDesign>& designs;
  std::mutex mu;
  std::condition_variable work_cv, done_cv;
  std::deque<int> todo;
  std::deque<SweepResult> finished;
  int busy = 0;
  bool stop = false;
  std::vector<std::thread> threads;
  std::function<void(int)> on_start;

  Impl(const SweepSpec& s, const std::vector<SweepDesign>& d) : spec(s), designs(d) {}
  void loop() {
    for (;;) {
      int index;
      {
        std::unique_lock<std::mutex> lock(mu);
        work_cv.wait(lock, [&] { return stop || !todo.empty(); });
        if (stop) return;
        index = todo.front();
        todo.pop_front();
      }
      if (on_start) on_start(index);
      SweepResult r = evaluate_design(spec, designs[index]);
      {
        std::lock_guard<std::mutex> lock(mu);
        finished.push_back(std::move(r));
      }
      done_cv.notify_all();
    }
  }
};

SweepWorkerPool::SweepWorkerPool(const SweepSpec& spec, const std::vector<SweepDesign>& designs, int threads)
    : impl_(new Impl(spec, designs)) {
  Impl* im = impl_.get();  // not `this`: abandoned threads outlive the pool object
  for (int i = 0; i < threads; ++i) impl_->threads.emplace_back([im] { im->loop(); });
}

SweepWorkerPool::~SweepWorkerPool() {
  {
    std::lock_guard<std::mutex> lock(impl_->mu);
    impl_->stop = true;
  }
  impl_->work_cv.notify_all();
  for (auto& t : impl_->threads) {
    // A design in flight when the run is interrupted is abandoned, not waited for (the caller exits).
    if (abandon_) t.detach();
    else t.join();
  }
  if (abandon_) impl_.release();  // the detached threads may still use it until the process exits
}

void SweepWorkerPool::give(int index) {
  {
    std::lock_guard<std::mutex> lock(impl_->mu);
    impl_->todo.push_back(index);
    ++impl_->busy;
  }
  impl_->work_cv.notify_one();
}

bool SweepWorkerPool::take(SweepResult* r) {
  std::lock_guard<std::mutex> lock(impl_->mu);
  if (impl_->finished.empty()) return false;
  *r = std::move(impl_->finished.front());
  impl_->finished.pop_front();
  --impl_->busy;
  return true;
}

int SweepWorkerPool::busy() const {
  std::lock_guard<std::mutex> lock(impl_->mu);
  return impl_->busy;
}

void SweepWorkerPool::wait(double seconds) {
  std::unique_lock<std::mutex> lock(impl_->mu);
  impl_->done_cv.wait_for(lock, std::chrono::duration<double>(seconds), [&] { return !impl_->finished.empty(); });
}

void SweepWorkerPool::on_start(std::function<void(int)> f) { impl_->on_start = std::move(f); }

std::vector<SweepResult> run_sweep(const SweepSpec& spec, const std::vector<SweepDesign>& designs,
                                   SweepJournal& journal, const SweepRunOptions& opt, RemoteWorkers* remote) {
  const int n = static_cast<int>(designs.size());
  std::vector<SweepResult> results(n);
  int done = 0;
  for (const SweepResult& r : journal.done()) {
    results[r.index] = r;
    ++done;
  }
  std::deque<int> pending;
  for (int i = 0; i < n; ++i)
    if (results[i].index < 0) pending.push_back(i);

  SweepWorkerPool local(spec, designs, opt.threads);
  std::deque<int> free_remote;  // one entry per free remote slot (worker id)
  auto record = [&](SweepResult&& r) {
    if (r.index < 0 || r.index >= n || results[r.index].index >= 0) return;  // a late duplicate of a re-run design
    journal.append(r);
    const int i = r.index;
    results[i] = std::move(r);
    ++done;
    if (opt.on_result) opt.on_result(done, n, results[i]);
  };
  while (done < n) {
    if (opt.interrupted && opt.interrupted()) {
      local.abandon();
      return results;
    }
    while (!pending.empty() && local.busy() < opt.threads) {
      local.give(pending.front());
      pending.pop_front();
    }
    if (remote) {
      for (RemoteWorkers::Event e = remote->poll(); e.kind != RemoteWorkers::Event::none; e = remote->poll()) {
        if (e.kind == RemoteWorkers::Event::free_slot) free_remote.push_back(e.worker);
        else if (e.kind == RemoteWorkers::Event::finished) record(std::move(e.result));
        else if (e.kind == RemoteWorkers::Event::lost && e.lost_index >= 0 && results[e.lost_index].index < 0)
          pending.push_front(e.lost_index);  // re-queued first: it was handed out earliest
      }
      while (!pending.empty() && !free_remote.empty()) {
        remote->assign(free_remote.front(), pending.front());
        free_remote.pop_front();
        pending.pop_front();
      }
    }
    SweepResult r;
    bool any = false;
    while (local.take(&r)) {
      record(std::move(r));
      any = true;
    }
    if (opt.threads == 0 && remote && !remote->any_alive())
      throw std::runtime_error("every sweep worker was lost; rerun with --resume");
    if (!any && done < n) local.wait(remote ? 0.002 : 0.05);
  }
  if (remote) remote->finish();
  return results;
}

}  // namespace seahop

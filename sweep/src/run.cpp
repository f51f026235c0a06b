// Running a sweep: the journal (one fsynced JSON line per finished design), the worker threads, and the
// coordinator that hands designs out one at a time to whichever worker is free, local or remote.
#include <fcntl.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <csignal>
#include <map>

#include <atomic>
#include <charconv>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <fstream>
#include <mutex>
#include <sstream>
#include <thread>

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

// The workers of one process: threads, or (when a metric calls code that is not thread-safe: Ipopt's
// sequential MUMPS keeps its load-balancing state in globals) child processes, one design at a time each,
// fed by pipes. The children are forked at the first design, so they inherit the spec and the designs.
struct SweepWorkerPool::Impl {
  const SweepSpec& spec;
  const std::vector<SweepDesign>& designs;
  const int workers;
  const bool processes;
  std::function<void(int, int)> on_start;
  // Threads.
  mutable std::mutex mu;
  std::condition_variable work_cv, done_cv;
  std::deque<int> todo;
  std::deque<SweepResult> finished;
  int busy = 0;
  bool stop = false;
  std::vector<std::thread> threads;
  // Processes.
  struct Child {
    pid_t pid = -1;
    int to = -1, from = -1;  // pipe ends: indices to the child, result lines from it
    int index = -1;          // the design it holds, -1 when idle
    std::string buf;
  };
  std::vector<Child> children;
  std::map<int, int> deaths_of;  // design -> workers it killed

  Impl(const SweepSpec& s, const std::vector<SweepDesign>& d, int n)
      : spec(s), designs(d), workers(n), processes(std::any_of(s.metrics.begin(), s.metrics.end(),
                                                               [](const auto& m) { return !m->thread_safe(); })) {}

  void thread_loop() {
    for (;;) {
      int index;
      {
        std::unique_lock<std::mutex> lock(mu);
        work_cv.wait(lock, [&] { return stop || !todo.empty(); });
        if (stop) return;
        index = todo.front();
        todo.pop_front();
      }
      if (on_start) on_start(index, 0);
      SweepResult r = evaluate_design(spec, designs[index]);
      {
        std::lock_guard<std::mutex> lock(mu);
        finished.push_back(std::move(r));
      }
      done_cv.notify_all();
    }
  }

  [[noreturn]] void child_loop(int in, int out) {
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);  // never outlive the coordinator
    for (;;) {
      int index = -1;
      if (::read(in, &index, sizeof index) != static_cast<ssize_t>(sizeof index)) std::_Exit(0);
      if (on_start) on_start(index, deaths_of.count(index) ? deaths_of.at(index) : 0);
      const std::string line = to_json(evaluate_design(spec, designs[index])).dump() + "\n";
      size_t off = 0;
      while (off < line.size()) {
        const ssize_t w = ::write(out, line.data() + off, line.size() - off);
        if (w <= 0) std::_Exit(1);
        off += static_cast<size_t>(w);
      }
    }
  }

  void spawn(Child& c) {
    int to[2], from[2];
    if (::pipe(to) != 0 || ::pipe(from) != 0) throw std::runtime_error("sweep: cannot create worker pipes");
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error("sweep: cannot fork a worker process");
    if (pid == 0) {
      ::close(to[1]);
      ::close(from[0]);
      for (const Child& o : children)
        if (&o != &c && o.pid > 0) ::close(o.to), ::close(o.from);
      child_loop(to[0], from[1]);
    }
    ::close(to[0]);
    ::close(from[1]);
    c.pid = pid;
    c.to = to[1];
    c.from = from[0];
    c.index = -1;
    c.buf.clear();
  }

  // Reads what the children wrote (waiting at most `seconds`); a child that died is replaced and its design
  // handed to the replacement (or, after two deaths, given a status).
  void pump(double seconds) {
    std::vector<pollfd> fds;
    for (const Child& c : children)
      if (c.index >= 0) fds.push_back({c.from, POLLIN, 0});
    if (fds.empty()) {
      if (seconds > 0) std::this_thread::sleep_for(std::chrono::duration<double>(seconds));
      return;
    }
    if (::poll(fds.data(), fds.size(), static_cast<int>(seconds * 1000)) <= 0) return;
    for (Child& c : children) {
      if (c.index < 0) continue;
      const auto it = std::find_if(fds.begin(), fds.end(), [&](const pollfd& f) { return f.fd == c.from; });
      if (it == fds.end() || !(it->revents & (POLLIN | POLLHUP | POLLERR))) continue;
      char chunk[65536];
      const ssize_t n = ::read(c.from, chunk, sizeof chunk);
      if (n > 0) {
        c.buf.append(chunk, static_cast<size_t>(n));
        const size_t nl = c.buf.find('\n');
        if (nl != std::string::npos) {
          finished.push_back(sweep_result_from_json(nlohmann::json::parse(c.buf.substr(0, nl))));
          c.buf.erase(0, nl + 1);
          c.index = -1;
        }
        continue;
      }
      // EOF: the worker died in the middle of a design.
      const int index = c.index;
      ::close(c.to);
      ::close(c.from);
      int status = 0;
      ::waitpid(c.pid, &status, 0);
      std::fprintf(stderr, "seahop sweep: worker process %d died during design %d; %s\n", static_cast<int>(c.pid),
                   index, deaths_of.count(index) ? "giving it up" : "running it again");
      const int deaths = ++deaths_of[index];  // before the fork: the new child sees it (attempt number)
      spawn(c);
      if (deaths >= 2) {
        finished.push_back(died(index));
      } else {
        c.index = index;
        send(c, index);
      }
    }
  }

  SweepResult died(int index) const {
    SweepResult r;
    r.index = index;
    for (const auto& m : spec.metrics) {
      MetricResult x{m->name(), "worker_died", m->columns(), nlohmann::json::array()};
      for (size_t i = 0; i < x.columns.size(); ++i) x.values.push_back(nullptr);
      r.metrics.push_back(std::move(x));
      r.status += (r.status.empty() ? "" : ";") + m->name() + ":worker_died";
    }
    return r;
  }

  void send(Child& c, int index) {
    if (::write(c.to, &index, sizeof index) != static_cast<ssize_t>(sizeof index))
      throw std::runtime_error("sweep: cannot reach a worker process");
  }

  void give_process(int index) {
    if (children.empty()) {
      children.resize(workers);
      for (Child& c : children) spawn(c);
    }
    for (Child& c : children)
      if (c.index < 0) {
        c.index = index;
        send(c, index);
        return;
      }
    throw std::logic_error("sweep: more designs given than workers");
  }
};

SweepWorkerPool::SweepWorkerPool(const SweepSpec& spec, const std::vector<SweepDesign>& designs, int threads)
    : impl_(new Impl(spec, designs, threads)) {
  if (impl_->processes) return;
  Impl* im = impl_.get();  // not `this`: abandoned threads outlive the pool object
  for (int i = 0; i < threads; ++i) impl_->threads.emplace_back([im] { im->thread_loop(); });
}

SweepWorkerPool::~SweepWorkerPool() {
  for (auto& c : impl_->children) {
    ::close(c.to);  // EOF: an idle child exits
    ::close(c.from);
    if (abandon_ || c.index >= 0) ::kill(c.pid, SIGKILL);
    ::waitpid(c.pid, nullptr, 0);
  }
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

bool SweepWorkerPool::uses_processes() const { return impl_->processes; }

void SweepWorkerPool::give(int index) {
  if (impl_->processes) {
    impl_->give_process(index);
    ++impl_->busy;
    return;
  }
  {
    std::lock_guard<std::mutex> lock(impl_->mu);
    impl_->todo.push_back(index);
    ++impl_->busy;
  }
  impl_->work_cv.notify_one();
}

bool SweepWorkerPool::take(SweepResult* r) {
  if (impl_->processes) impl_->pump(0);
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
  if (impl_->processes) {
    if (impl_->finished.empty()) impl_->pump(seconds);
    return;
  }
  std::unique_lock<std::mutex> lock(impl_->mu);
  impl_->done_cv.wait_for(lock, std::chrono::duration<double>(seconds), [&] { return !impl_->finished.empty(); });
}

void SweepWorkerPool::on_start(std::function<void(int, int)> f) { impl_->on_start = std::move(f); }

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
  if (opt.on_start) local.on_start(opt.on_start);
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

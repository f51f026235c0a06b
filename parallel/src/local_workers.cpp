// The local workers of a farm (farm.h): threads, or (when the tasks call code that is not thread-safe:
// Ipopt's sequential MUMPS keeps its load-balancing state in globals) child processes, one task at a time
// each, fed by pipes. The children are forked at the first task, so they inherit everything the tasks read.
#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <csignal>
#include <cstdio>
#include <deque>
#include <map>
#include <mutex>
#include <stdexcept>
#include <thread>
#include <utility>

#include "seahop/parallel/farm.h"

namespace seahop::parallel {

struct LocalWorkers::Impl {
  const FarmTasks& tasks;
  const int workers;
  const int rank;
  // Threads.
  mutable std::mutex mu;
  std::condition_variable work_cv, done_cv;
  std::deque<int> todo;
  std::deque<std::pair<int, std::string>> finished;  // (task, result line)
  int busy = 0;
  bool stop = false;
  std::vector<std::thread> threads;
  // Processes.
  struct Child {
    pid_t pid = -1;
    int to = -1, from = -1;  // pipe ends: indices to the child, result lines from it
    int index = -1;          // the task it holds, -1 when idle
    std::string buf;
  };
  std::vector<Child> children;
  std::map<int, int> deaths_of;  // task -> workers it killed

  Impl(const FarmTasks& t, int n, int r) : tasks(t), workers(n), rank(r) {}

  void started(int index, int attempt) const {
    if (tasks.on_start) tasks.on_start(rank, index, attempt);
  }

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
      started(index, 0);
      std::string line = tasks.run(index);
      {
        std::lock_guard<std::mutex> lock(mu);
        finished.emplace_back(index, std::move(line));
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
      started(index, deaths_of.count(index) ? deaths_of.at(index) : 0);
      const std::string line = tasks.run(index) + "\n";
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
    if (::pipe(to) != 0 || ::pipe(from) != 0) throw std::runtime_error(tasks.name + ": cannot create worker pipes");
    const pid_t pid = ::fork();
    if (pid < 0) throw std::runtime_error(tasks.name + ": cannot fork a worker process");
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

  // Reads what the children wrote (waiting at most `seconds`); a child that died is replaced and its task
  // handed to the replacement (or, after two deaths, given tasks.died).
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
          finished.emplace_back(c.index, c.buf.substr(0, nl));
          c.buf.erase(0, nl + 1);
          c.index = -1;
        }
        continue;
      }
      // EOF: the worker died in the middle of a task.
      const int index = c.index;
      ::close(c.to);
      ::close(c.from);
      int status = 0;
      ::waitpid(c.pid, &status, 0);
      std::fprintf(stderr, "seahop %s: worker process %d died during %s %d; %s\n", tasks.name.c_str(),
                   static_cast<int>(c.pid), tasks.task.c_str(), index,
                   deaths_of.count(index) ? "giving it up" : "running it again");
      const int deaths = ++deaths_of[index];  // before the fork: the new child sees it (attempt number)
      spawn(c);
      if (deaths >= 2) {
        finished.emplace_back(index, tasks.died(index));
      } else {
        c.index = index;
        send(c, index);
      }
    }
  }

  void send(Child& c, int index) {
    if (::write(c.to, &index, sizeof index) != static_cast<ssize_t>(sizeof index))
      throw std::runtime_error(tasks.name + ": cannot reach a worker process");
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
    throw std::logic_error(tasks.name + ": more tasks given than workers");
  }
};

LocalWorkers::LocalWorkers(const FarmTasks& tasks, int workers, int rank) : impl_(new Impl(tasks, workers, rank)) {
  if (!tasks.thread_safe) return;
  Impl* im = impl_.get();  // not `this`: abandoned threads outlive the workers object
  for (int i = 0; i < workers; ++i) impl_->threads.emplace_back([im] { im->thread_loop(); });
}

LocalWorkers::~LocalWorkers() {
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
    // A task in flight when the run is interrupted is abandoned, not waited for (the caller exits).
    if (abandon_) t.detach();
    else t.join();
  }
  if (abandon_) impl_.release();  // the detached threads may still use it until the process exits
}

bool LocalWorkers::uses_processes() const { return !impl_->tasks.thread_safe; }

void LocalWorkers::give(int index) {
  if (uses_processes()) {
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

bool LocalWorkers::take(int* index, std::string* line) {
  if (uses_processes()) impl_->pump(0);
  std::lock_guard<std::mutex> lock(impl_->mu);
  if (impl_->finished.empty()) return false;
  *index = impl_->finished.front().first;
  *line = std::move(impl_->finished.front().second);
  impl_->finished.pop_front();
  --impl_->busy;
  return true;
}

int LocalWorkers::busy() const {
  std::lock_guard<std::mutex> lock(impl_->mu);
  return impl_->busy;
}

void LocalWorkers::wait(double seconds) {
  if (uses_processes()) {
    if (impl_->finished.empty()) impl_->pump(seconds);
    return;
  }
  std::unique_lock<std::mutex> lock(impl_->mu);
  impl_->done_cv.wait_for(lock, std::chrono::duration<double>(seconds), [&] { return !impl_->finished.empty(); });
}

}  // namespace seahop::parallel

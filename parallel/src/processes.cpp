// Batches in forked worker processes (batch.h): results back through pipes, lost tasks rerun in the caller.
//
// Each worker runs on a copy-on-write image of the parent (the problem, the guesses), claims tasks from a
// counter in shared memory and sends each result through its pipe as the bytes the task made.
#include <poll.h>
#include <signal.h>
#include <sys/mman.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <new>

#include "seahop/parallel/batch.h"

namespace seahop::parallel {

namespace {

bool write_all(int fd, const char* p, size_t n) {
  while (n > 0) {
    const ssize_t w = ::write(fd, p, n);
    if (w < 0 && errno == EINTR) continue;
    if (w <= 0) return false;
    p += w;
    n -= static_cast<size_t>(w);
  }
  return true;
}

// Each message on a worker's pipe: [task index][length][bytes].
constexpr size_t kHead = sizeof(int32_t) + sizeof(uint64_t);

// The worker's loop: claim the next task, run it, send it. Never returns (a child must not unwind into the
// parent's code: an exception ends the worker, and the parent runs the task itself).
[[noreturn]] void work(int fd, int n, std::atomic<int>* next, const std::function<std::string(int)>& task) {
  try {
    for (int i = next->fetch_add(1); i < n; i = next->fetch_add(1)) {
      const std::string bytes = task(i);
      const int32_t idx = i;
      const uint64_t len = bytes.size();
      if (!write_all(fd, reinterpret_cast<const char*>(&idx), sizeof idx) ||
          !write_all(fd, reinterpret_cast<const char*>(&len), sizeof len) || !write_all(fd, bytes.data(), len))
        ::_exit(1);
    }
  } catch (...) {
    ::_exit(1);
  }
  ::close(fd);
  ::_exit(0);
}

// The workers of one batch, their pipes (fd -1 once read to its end) and, however the batch is left (an
// exception from on_done too), their reaping: workers still running are killed unless the batch completed.
struct Workers {
  void* shared;  // the claim counter
  std::vector<pid_t> pids;
  std::vector<pollfd> fds;
  bool complete = false;
  ~Workers() {
    for (pollfd& f : fds)
      if (f.fd >= 0) ::close(f.fd);
    for (pid_t pid : pids) {
      if (!complete) ::kill(pid, SIGKILL);
      int st = 0;
      while (::waitpid(pid, &st, 0) < 0 && errno == EINTR) {
      }
    }
    ::munmap(shared, sizeof(std::atomic<int>));
  }
};

// Forks up to W workers over tasks 0..n-1 and hands each delivered result to finish(i, bytes).
void run_in_workers(int n, int W, const std::function<std::string(int)>& task,
                    const std::function<void(int, std::string)>& finish, const std::vector<bool>& have) {
  // The next unclaimed task, shared by the workers (an atomic in anonymous shared memory).
  static_assert(std::atomic<int>::is_always_lock_free, "a lock-free atomic works across processes");
  void* shared = ::mmap(nullptr, sizeof(std::atomic<int>), PROT_READ | PROT_WRITE, MAP_SHARED | MAP_ANONYMOUS, -1, 0);
  if (shared == MAP_FAILED) return;
  Workers ws{shared, {}, {}};
  auto* next = new (shared) std::atomic<int>(0);
  std::fflush(nullptr);  // no buffered output duplicated into the workers
  std::cout.flush();
  std::cerr.flush();
  for (int w = 0; w < W; ++w) {
    int p[2];
    if (::pipe(p) != 0) break;
    const pid_t pid = ::fork();
    if (pid < 0) {
      ::close(p[0]);
      ::close(p[1]);
      break;
    }
    if (pid == 0) {
      ::close(p[0]);
      for (const pollfd& o : ws.fds) ::close(o.fd);
      work(p[1], n, next, task);
    }
    ::close(p[1]);
    ws.pids.push_back(pid);
    ws.fds.push_back({p[0], POLLIN, 0});
  }
  // Read every pipe as data arrives (a full pipe would block its worker).
  std::vector<pollfd>& fds = ws.fds;
  std::vector<std::string> buf(fds.size());
  int open = static_cast<int>(fds.size());
  while (open > 0) {
    if (::poll(fds.data(), fds.size(), -1) < 0) {
      if (errno == EINTR) continue;
      return;  // the workers are killed; their tasks run in the caller
    }
    for (size_t k = 0; k < fds.size(); ++k) {
      if (fds[k].fd < 0 || !(fds[k].revents & (POLLIN | POLLHUP | POLLERR))) continue;
      char chunk[1 << 16];
      const ssize_t r = ::read(fds[k].fd, chunk, sizeof chunk);
      if (r < 0 && errno == EINTR) continue;
      if (r <= 0) {
        ::close(fds[k].fd);
        fds[k].fd = -1;
        --open;
        continue;
      }
      std::string& b = buf[k];
      b.append(chunk, static_cast<size_t>(r));
      size_t at = 0;
      while (b.size() - at >= kHead) {  // complete messages
        int32_t idx;
        uint64_t len;
        std::memcpy(&idx, b.data() + at, sizeof idx);
        std::memcpy(&len, b.data() + at + sizeof idx, sizeof len);
        if (b.size() - at - kHead < len) break;
        if (idx >= 0 && idx < n && !have[idx]) finish(idx, b.substr(at + kHead, len));
        at += kHead + len;
      }
      b.erase(0, at);
    }
  }
  ws.complete = true;
}

}  // namespace

std::vector<std::string> run_in_processes(int n, int workers, const std::function<std::string(int)>& task,
                                          const OnDone& on_done) {
  if (n <= 0) return {};
  std::vector<std::string> out(n);
  std::vector<bool> have(n, false);
  int done = 0;
  auto finish = [&](int i, std::string bytes) {
    out[i] = std::move(bytes);
    have[i] = true;
    ++done;
    if (on_done) on_done(done, n);
  };
  if (std::min(workers, n) > 1) run_in_workers(n, std::min(workers, n), task, finish, have);
  for (int i = 0; i < n; ++i)  // one worker, or a worker that failed to start or died: the tasks not delivered
    if (!have[i]) finish(i, task(i));
  return out;
}

}  // namespace seahop::parallel

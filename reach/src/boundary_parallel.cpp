// Forked workers for batches of boundary solves (boundary_parallel.h).
#include "boundary_parallel.h"

#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <stdexcept>

namespace seahop::boundary_detail {

namespace {

struct Writer {
  std::string out;
  template <class T>
  void raw(const T& v) {
    out.append(reinterpret_cast<const char*>(&v), sizeof v);
  }
  void str(const std::string& s) {
    raw(static_cast<uint64_t>(s.size()));
    out.append(s);
  }
  template <class T>
  void vec(const std::vector<T>& v) {
    raw(static_cast<uint64_t>(v.size()));
    if (!v.empty()) out.append(reinterpret_cast<const char*>(v.data()), sizeof(T) * v.size());
  }
};

struct Reader {
  const std::string& in;
  size_t at = 0;
  template <class T>
  void raw(T& v) {
    if (at + sizeof v > in.size()) throw std::runtime_error("truncated worker result");
    std::memcpy(&v, in.data() + at, sizeof v);
    at += sizeof v;
  }
  void str(std::string& s) {
    uint64_t n;
    raw(n);
    if (at + n > in.size()) throw std::runtime_error("truncated worker result");
    s.assign(in.data() + at, n);
    at += n;
  }
  template <class T>
  void vec(std::vector<T>& v) {
    uint64_t n;
    raw(n);
    if (at + n * sizeof(T) > in.size()) throw std::runtime_error("truncated worker result");
    v.resize(n);
    if (n) std::memcpy(v.data(), in.data() + at, n * sizeof(T));
    at += n * sizeof(T);
  }
};

// One field list for both directions.
template <class IO, class A>
void fields(IO& io, A& a) {
  auto& r = a.record;
  io.str(r.role);
  io.raw(r.index);
  io.raw(r.angle);
  io.raw(r.ok);
  io.str(r.status);
  io.str(r.guess);
  io.raw(r.attempts);
  uint64_t nf = r.failed_attempts.size();
  io.raw(nf);
  r.failed_attempts.resize(nf);
  for (auto& f : r.failed_attempts) io.str(f);
  io.raw(r.iterations);
  io.raw(r.time_s);
  io.raw(r.apex);
  io.raw(r.apex_error);
  io.raw(r.limit_violation);
  io.raw(r.constraint_violation);
  io.raw(r.error_estimate);
  io.raw(r.intervals);
  io.raw(r.refinements);
  io.raw(r.refine_solves);
  io.str(r.accuracy_note);
  auto& s = a.solution;
  io.raw(s.summary.status);
  io.str(s.summary.ipopt_status);
  io.raw(s.summary.iterations);
  io.raw(s.summary.time_s);
  io.raw(s.summary.constraint_violation);
  io.raw(s.summary.objective);
  auto& t = s.trajectory;
  io.raw(t.limits);
  io.raw(t.duration);
  io.vec(t.tau);
  io.vec(t.z);
  io.vec(t.u);
  io.raw(t.takeoff_jump_to);
  io.vec(t.duals.z_lower);
  io.vec(t.duals.z_upper);
  io.vec(t.duals.lambda);
  io.raw(s.apex);
  io.raw(s.takeoff_vy);
  io.raw(s.spring_margin);
  auto& v = s.verification;
  io.raw(v.ran);
  io.raw(v.status);
  io.raw(v.apex);
  io.raw(v.apex_error);
  io.raw(v.min_spring_length);
  io.raw(v.stance_time);
  io.raw(v.violation);
}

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

}  // namespace

std::string serialise(const Results& a) {
  Writer w;
  w.raw(static_cast<uint64_t>(a.size()));
  for (const Attempted& x : a) fields(w, const_cast<Attempted&>(x));  // Writer only reads
  return std::move(w.out);
}

Results deserialise(const std::string& bytes) {
  Reader r{bytes};
  uint64_t n;
  r.raw(n);
  Results a(n);
  for (Attempted& x : a) fields(r, x);
  return a;
}

std::vector<Results> run_batch(int n, int workers, const std::function<Results(int)>& task,
                               const std::function<void(int, int)>& on_done) {
  std::vector<Results> out(n);
  std::vector<bool> have(n, false);
  int done = 0;
  auto finish = [&](int i, Results a) {
    out[i] = std::move(a);
    have[i] = true;
    ++done;
    if (on_done) on_done(done, n);
  };
  const int W = std::min(workers, n);
  if (W <= 1) {
    for (int i = 0; i < n; ++i) finish(i, task(i));
    return out;
  }
  std::fflush(nullptr);  // no buffered output duplicated into the workers
  std::cout.flush();
  std::cerr.flush();
  struct Worker {
    pid_t pid = -1;
    int fd = -1;
    std::string buf;
  };
  std::vector<Worker> ws;
  for (int w = 0; w < W; ++w) {
    int p[2];
    if (::pipe(p) != 0) break;
    const pid_t pid = ::fork();
    if (pid < 0) {
      ::close(p[0]);
      ::close(p[1]);
      break;
    }
    if (pid == 0) {  // worker: its share of the tasks, each as [index][length][bytes]
      ::close(p[0]);
      for (const Worker& o : ws) ::close(o.fd);
      for (int i = w; i < n; i += W) {
        const std::string bytes = serialise(task(i));
        const int32_t idx = i;
        const uint64_t len = bytes.size();
        if (!write_all(p[1], reinterpret_cast<const char*>(&idx), sizeof idx) ||
            !write_all(p[1], reinterpret_cast<const char*>(&len), sizeof len) ||
            !write_all(p[1], bytes.data(), bytes.size()))
          ::_exit(1);
      }
      ::close(p[1]);
      ::_exit(0);
    }
    ::close(p[1]);
    ws.push_back({pid, p[0], {}});
  }
  // Read every pipe as data arrives (a full pipe would block its worker).
  std::vector<pollfd> fds;
  for (const Worker& w : ws) fds.push_back({w.fd, POLLIN, 0});
  int open = static_cast<int>(ws.size());
  while (open > 0) {
    if (::poll(fds.data(), fds.size(), -1) < 0) {
      if (errno == EINTR) continue;
      break;
    }
    for (size_t k = 0; k < ws.size(); ++k) {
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
      std::string& b = ws[k].buf;
      b.append(chunk, static_cast<size_t>(r));
      for (;;) {  // complete messages
        const size_t head = sizeof(int32_t) + sizeof(uint64_t);
        if (b.size() < head) break;
        int32_t idx;
        uint64_t len;
        std::memcpy(&idx, b.data(), sizeof idx);
        std::memcpy(&len, b.data() + sizeof idx, sizeof len);
        if (b.size() < head + len) break;
        Results a = deserialise(b.substr(head, len));
        b.erase(0, head + len);
        if (idx >= 0 && idx < n && !have[idx]) finish(idx, std::move(a));
      }
    }
  }
  for (const Worker& w : ws) {
    int st = 0;
    while (::waitpid(w.pid, &st, 0) < 0 && errno == EINTR) {
    }
  }
  for (int i = 0; i < n; ++i)  // a worker that failed to start or died: its tasks here
    if (!have[i]) finish(i, task(i));
  return out;
}

}  // namespace seahop::boundary_detail

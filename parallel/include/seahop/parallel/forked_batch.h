#pragma once
// A batch of independent OCP solves in forked worker processes, their results back as bytes.
//
// Why processes, not threads: Ipopt 3.11 and Debian's MUMPS are not safe to call from several threads at
// once (MUMPS keeps Fortran state and its sequential MPI stub is global; Ipopt only became thread-safe in
// later versions, and Ipopt 3.14 still serialises MUMPS calls for that reason). Serialising only MUMPS would
// serialise the factorisations, which are most of the time. So a batch is forked: each worker runs on a
// copy-on-write image of the parent (the problem, the guesses), takes the next unclaimed task (a counter in
// shared memory: long tasks do not hold up a static share) and sends each result back through a pipe as the
// bytes the task made (ByteWriter: doubles as raw bytes, bit for bit).
//
// Why the results do not depend on the number of workers: a task depends only on its inputs, which the
// caller fixes before the batch (never on another task of the batch or on completion order), and the results
// come back in task order. One worker runs the tasks in the calling process; the arithmetic is the same, and
// the result goes through the same bytes.
#include <cstdint>
#include <cstring>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace seahop::detail {

// Runs task(0..n-1) on `workers` processes (1: in this process) and returns the bytes of each in task order.
// on_done(done, n) is called in this process, on the calling thread, after each finished task (progress).
// A worker that dies or fails to start: the tasks it did not deliver are run here. The tasks must not print
// or report progress when workers > 1 (they run in the children).
std::vector<std::string> run_forked_batch(int n, int workers, const std::function<std::string(int)>& task,
                                          const std::function<void(int done, int n)>& on_done = {});

// Bit-exact serialisation. One field list serves both directions: `fields(io, x)` with io a ByteWriter
// (reads x; a const object is const_cast for it) or a ByteReader (fills x).
struct ByteWriter {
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

struct ByteReader {
  const std::string& in;
  size_t at = 0;
  template <class T>
  void raw(T& v) {
    need(sizeof v);
    std::memcpy(&v, in.data() + at, sizeof v);
    at += sizeof v;
  }
  void str(std::string& s) {
    uint64_t n;
    raw(n);
    need(n);
    s.assign(in.data() + at, n);
    at += n;
  }
  template <class T>
  void vec(std::vector<T>& v) {
    uint64_t n;
    raw(n);
    need(n * sizeof(T));
    v.resize(n);
    if (n) std::memcpy(v.data(), in.data() + at, n * sizeof(T));
    at += n * sizeof(T);
  }
  void need(uint64_t bytes) const {
    if (bytes > in.size() - at) throw std::runtime_error("truncated worker result");
  }
};

}  // namespace seahop::detail

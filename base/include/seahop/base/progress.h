#pragma once
// Progress of long computations: the library reports through a callback and never prints by itself; the
// command line (cli/progress_line.h) and the Python module supply the sink.
//
//   Progress progress = ...;             // empty: nobody listens
//   report(progress, "rays", done, total);
#include <functional>
#include <string>

namespace seahop {

// done of total work units of the named stage have finished. total is the stage's whole work from its first
// call on (an ETA is drawn from it), or kUnknownTotal where the stage cannot know it (iterations until a
// solver converges, a search outward until it fails): then no total and no ETA are shown. The library calls
// it on the thread that called the library function, never from its worker threads.
using Progress = std::function<void(const std::string& stage, long done, long total)>;
constexpr long kUnknownTotal = -1;

inline void report(const Progress& p, const std::string& stage, long done, long total) {
  if (p) p(stage, done, total);
}

}  // namespace seahop

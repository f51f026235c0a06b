#pragma once
// The command line's progress sink: one line on a terminal stream, rewritten in place ("\r"), with the
// stage, done/total, the elapsed time and an ETA from the stage's rate so far (a stage whose total is
// kUnknownTotal: its count and the elapsed time only); the next stage goes on in the same line. Warnings go through warn(), which clears the line first so that they are not garbled.
#include <chrono>
#include <ostream>
#include <string>

#include "seahop/base/progress.h"

namespace seahop {

class ProgressLine {
 public:
  // enabled false: every call is a no-op (warnings are still printed).
  ProgressLine(std::ostream& os, bool enabled);
  ~ProgressLine();
  void update(const std::string& stage, long done, long total);
  // A message on its own line (the progress line is cleared and redrawn after it).
  void warn(const std::string& message);
  // Ends the current line (a newline if something was drawn).
  void finish();
  Progress sink();  // a callback that updates this line (this object must outlive it)
  bool enabled() const { return enabled_; }

 private:
  void draw();
  std::ostream& os_;
  bool enabled_;
  bool drawn_ = false;
  std::string stage_, line_;
  long done_ = 0, total_ = 0;
  std::chrono::steady_clock::time_point start_, stage_start_, last_draw_;
};

// "on" | "off" | "auto" (auto: on when `is_terminal`); throws InputError naming `option` otherwise.
bool progress_enabled(const std::string& mode, bool is_terminal, const std::string& option = "--progress");

}  // namespace seahop

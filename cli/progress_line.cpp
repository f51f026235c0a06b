// The command line's progress line (progress_line.h).
#include "progress_line.h"

#include <cstdio>

#include "seahop/base/errors.h"

namespace seahop {

namespace {
std::string clock(double s) {
  char buf[32];
  if (s < 60)
    std::snprintf(buf, sizeof buf, "%.1fs", s);
  else
    std::snprintf(buf, sizeof buf, "%dm%02ds", static_cast<int>(s) / 60, static_cast<int>(s) % 60);
  return buf;
}
}  // namespace

ProgressLine::ProgressLine(std::ostream& os, bool enabled) : os_(os), enabled_(enabled) {
  start_ = stage_start_ = last_draw_ = std::chrono::steady_clock::now();
}

ProgressLine::~ProgressLine() { finish(); }

void ProgressLine::update(const std::string& stage, long done, long total) {
  if (!enabled_) return;
  const auto now = std::chrono::steady_clock::now();
  const bool new_stage = stage != stage_;
  if (new_stage) {  // the same line goes on with the next stage (its ETA from its own rate)
    stage_ = stage;
    stage_start_ = now;
  }
  done_ = done;
  total_ = total;
  // At most ten redraws a second, but always a stage's first and last.
  const bool last = total >= 0 && done >= total;
  if (drawn_ && !new_stage && !last && now - last_draw_ < std::chrono::milliseconds(100)) return;
  last_draw_ = now;
  draw();
}

void ProgressLine::draw() {
  const auto now = std::chrono::steady_clock::now();
  const double elapsed = std::chrono::duration<double>(now - start_).count();
  const double in_stage = std::chrono::duration<double>(now - stage_start_).count();
  char buf[160];
  if (total_ < 0) {  // kUnknownTotal: the count so far, and no ETA (there is nothing to draw it from)
    std::snprintf(buf, sizeof buf, "%s %ld  elapsed %s", stage_.c_str(), done_, clock(elapsed).c_str());
  } else {
    std::string eta = "?";
    if (done_ > 0 && total_ >= done_) eta = clock(in_stage / done_ * (total_ - done_));
    std::snprintf(buf, sizeof buf, "%s %ld/%ld  elapsed %s  ETA %s", stage_.c_str(), done_, total_,
                  clock(elapsed).c_str(), eta.c_str());
  }
  std::string line = buf;
  const size_t pad = line_.size() > line.size() ? line_.size() - line.size() : 0;
  os_ << "\r" << line << std::string(pad, ' ') << std::flush;
  line_ = line;
  drawn_ = true;
}

void ProgressLine::warn(const std::string& message) {
  if (drawn_) os_ << "\r" << std::string(line_.size(), ' ') << "\r";
  os_ << message << "\n";
  if (drawn_) draw();
  os_ << std::flush;
}

void ProgressLine::finish() {
  if (drawn_) os_ << "\n" << std::flush;
  drawn_ = false;
  stage_.clear();
  line_.clear();
}

Progress ProgressLine::sink() {
  return [this](const std::string& stage, long done, long total) { update(stage, done, total); };
}

bool progress_enabled(const std::string& mode, bool is_terminal, const std::string& option) {
  if (mode == "on") return true;
  if (mode == "off") return false;
  if (mode == "auto") return is_terminal;
  throw InputError(option + " '" + mode + "': expected on, off or auto");
}

}  // namespace seahop

#include "output_session.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace fs = std::filesystem;

namespace seahop::cli {

namespace {

thread_local OutputSession* g_current = nullptr;

fs::path normalised(const std::string& dir) {
  fs::path p = fs::absolute(dir.empty() ? "." : dir).lexically_normal();
  if (p.filename().empty() && p.has_parent_path() && p != p.root_path()) p = p.parent_path();  // "a/b/" -> "a/b"
  return p;
}

// Creates `dir` and its missing parents; appends the ones it made (outermost first) to *created.
bool make_dirs(const fs::path& dir, std::vector<std::string>* created, std::error_code& ec) {
  std::vector<fs::path> missing;
  for (fs::path p = dir; !p.empty() && !fs::exists(fs::symlink_status(p)); p = p.parent_path()) {
    missing.push_back(p);
    if (p == p.parent_path()) break;
  }
  for (auto it = missing.rbegin(); it != missing.rend(); ++it) {
    if (!fs::create_directory(*it, ec) && ec) return false;
    created->push_back(it->string());
  }
  if (!fs::is_directory(dir)) {
    ec = std::make_error_code(std::errc::not_a_directory);
    return false;
  }
  return true;
}

// Removes the folders (innermost first) that are empty; the others hold something and stay.
void remove_if_empty(const std::vector<std::string>& dirs) {
  for (auto it = dirs.rbegin(); it != dirs.rend(); ++it) {
    std::error_code ec;
    if (fs::is_directory(*it, ec) && fs::is_empty(*it, ec)) fs::remove(*it, ec);
  }
}

std::string display(const std::string& dir, const std::string& name) { return (fs::path(dir) / name).string(); }

}  // namespace

OutputSession::OutputSession(bool write_files) : write_files_(write_files) {}

OutputSession::~OutputSession() {
  try {
    discard();
  } catch (...) {
  }
}

std::string OutputSession::take(std::ostringstream& s) {
  std::string t = s.str();
  s.str("");
  s.clear();
  return t;
}

OutputSession::Folder& OutputSession::folder_for(const std::string& dir) {
  const fs::path key = normalised(dir);
  auto it = folders_.find(key.string());
  if (it != folders_.end()) return it->second;
  static std::atomic<unsigned> counter{0};
  const std::string tag = ".staging-" + std::to_string(::getpid()) + "-" + std::to_string(++counter);
  Folder f;
  std::error_code ec;
  // Next to the output folder (so that the final moves are renames within one file system) ...
  fs::path staging = key.parent_path() / ("." + key.filename().string() + tag);
  bool ok = make_dirs(key.parent_path(), &f.created, ec) && fs::create_directory(staging, ec);
  // ... or, where its parent is not writable, inside the existing output folder.
  if (!ok && fs::is_directory(key)) {
    remove_if_empty(f.created);
    f.created.clear();
    staging = key / ("." + tag.substr(1));
    ec.clear();
    ok = fs::create_directory(staging, ec);
  }
  if (!ok) {
    remove_if_empty(f.created);
    throw OutputError("cannot create output folder " + dir + (ec ? ": " + ec.message() : ""));
  }
  f.staging = staging.string();
  return folders_.emplace(key.string(), f).first->second;
}

void OutputSession::stage(const std::string& dir, const std::string& name, const std::string& content) {
  if (!write_files_) return;
  const std::string shown = display(dir, name);
  const Folder& f = folder_for(dir);
  const fs::path staged = fs::path(f.staging) / name;
  std::error_code ec;
  fs::create_directories(staged.parent_path(), ec);
  {
    std::ofstream out(staged, std::ios::binary | std::ios::trunc);
    out << content;
    out.flush();
    if (!out) throw OutputError("cannot write " + shown + " (staged as " + staged.string() + ")");
  }
  const std::string final_path = (normalised(dir) / name).string();
  for (Staged& s : files_)
    if (s.final_path == final_path) {  // written again: the staged file was replaced
      s.retire = false;
      return;
    }
  files_.push_back({final_path, staged.string()});
}

void OutputSession::retire(const std::string& dir, const std::string& name) {
  if (!write_files_) return;
  const std::string final_path = (normalised(dir) / name).string();
  for (Staged& s : files_)
    if (s.final_path == final_path) {
      s.retire = true;
      return;
    }
  files_.push_back({final_path, (fs::path(folder_for(dir).staging) / name).string(), true});
}

Progress OutputSession::progress(const std::string& mode, const std::string& option) {
  const bool on = progress_enabled(mode, ::isatty(STDERR_FILENO) != 0, option);
  if (mode == "off") return {};
  if (progress_callback_) return progress_callback_;
  if (!on) return {};
  if (!progress_line_) progress_line_ = std::make_unique<ProgressLine>(std::cerr, true);
  return progress_line_->sink();
}

void OutputSession::end_progress() {
  if (progress_line_) progress_line_->finish();
}

void OutputSession::commit() {
  end_progress();
  if (!write_files_ || files_.empty()) {
    discard();
    return;
  }
  struct Moved {
    fs::path final_path, backup;
  };
  std::vector<Moved> moved;
  std::vector<std::string> created;
  std::string failed, reason;
  for (const Staged& s : files_) {
    const fs::path final_path(s.final_path), staged(s.staged_path);
    std::error_code ec;
    if (s.retire && !fs::is_regular_file(fs::symlink_status(final_path, ec))) continue;  // nothing to remove
    if (!make_dirs(final_path.parent_path(), &created, ec)) {
      failed = final_path.parent_path().string();
      reason = ec.message();
      break;
    }
    fs::path backup;
    const auto st = fs::symlink_status(final_path, ec);
    if (fs::is_directory(st)) {
      failed = s.final_path;
      reason = "a folder is in the way";
      break;
    }
    if (fs::exists(st)) {
      backup = staged.parent_path() / (".replaced." + staged.filename().string());
      fs::rename(final_path, backup, ec);
      if (ec) {
        failed = s.final_path;
        reason = ec.message();
        break;
      }
    }
    if (s.retire) {  // the earlier file, if any, now waits as the backup: restored on failure, else dropped
      moved.push_back({final_path, backup});
      continue;
    }
    fs::rename(staged, final_path, ec);
    if (ec) {
      if (!backup.empty()) fs::rename(backup, final_path, ec);
      failed = s.final_path;
      reason = ec.message();
      break;
    }
    moved.push_back({final_path, backup});
  }
  if (failed.empty()) {
    discard();  // the staging folders now hold only the replaced files
    return;
  }
  // Put everything back as it was.
  for (auto it = moved.rbegin(); it != moved.rend(); ++it) {
    std::error_code ec;
    fs::remove(it->final_path, ec);
    if (!it->backup.empty()) fs::rename(it->backup, it->final_path, ec);
  }
  remove_if_empty(created);
  discard();
  throw OutputError("cannot write " + failed + ": " + reason + " (no output of this command was written)");
}

void OutputSession::discard() {
  end_progress();
  for (auto& [key, f] : folders_) {
    std::error_code ec;
    fs::remove_all(f.staging, ec);
    remove_if_empty(f.created);
  }
  folders_.clear();
  files_.clear();
}

OutputSession& output() {
  if (g_current) return *g_current;
  thread_local OutputSession fallback;
  return fallback;
}

ScopedOutputSession::ScopedOutputSession(OutputSession& s) : previous_(g_current) { g_current = &s; }
ScopedOutputSession::~ScopedOutputSession() { g_current = previous_; }

void commit_output_before_exit() {
  output().commit();
  std::cout << output().take_text() << std::flush;
  std::cerr << output().take_note() << std::flush;
}

void check_output_dir(const std::string& dir) {
  if (!output().writes_files()) return;  // nothing will be written there
  const fs::path p = normalised(dir);
  std::error_code ec;
  for (fs::path q = p;; q = q.parent_path()) {
    const auto st = fs::status(q, ec);
    if (fs::exists(st)) {
      if (!fs::is_directory(st))
        throw OutputError(q == p ? "--out " + dir + ": is a file, expected a folder"
                                 : "--out " + dir + ": " + q.string() + " is a file, expected a folder");
      return;
    }
    if (q == q.parent_path()) return;
  }
}

}  // namespace seahop::cli

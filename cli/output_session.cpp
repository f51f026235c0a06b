#include "output_session.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <fstream>
#include <iostream>

#include "folder_swap.h"

namespace fs = std::filesystem;

namespace seahop::cli {

namespace {

thread_local OutputSession* g_current = nullptr;

fs::path normalised(const std::string& dir) {
  fs::path p = fs::absolute(dir.empty() ? "." : dir).lexically_normal();
  if (p.filename().empty() && p.has_parent_path() && p != p.root_path()) p = p.parent_path();  // "a/b/" -> "a/b"
  return p;
}

bool within(const fs::path& inner, const fs::path& outer) {
  auto [o, i] = std::mismatch(outer.begin(), outer.end(), inner.begin(), inner.end());
  return o == outer.end();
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

OutputSession::Folder& OutputSession::folder_for(const std::string& dir, bool in_place_file) {
  const fs::path key = normalised(dir);
  auto it = folders_.find(key.string());
  if (it != folders_.end()) return it->second;
  static std::atomic<unsigned> counter{0};
  const std::string tag = "staging-" + std::to_string(::getpid()) + "-" + std::to_string(++counter);
  Folder f;
  std::error_code ec;
  fs::path target = key;  // a link to a folder: the folder it names is the one replaced
  if (fs::is_symlink(fs::symlink_status(key, ec)) && fs::is_directory(key, ec)) target = fs::canonical(key, ec);
  if (ec) target = key;
  f.target = target.string();
  folder_swap::remove_stale(target);  // what runs killed before the end of their commit left here
  // A folder that others use too (the working directory, /tmp, a mount point, ...) and the folder of a file
  // the user named (in_place_file) are not swapped away: their files are moved in one by one.
  f.in_place = in_place_file || (fs::exists(target, ec) && folder_swap::stays_in_place(target));
  // The new folder is built beside the old one (so that it replaces it by one rename) ...
  fs::path staging = target.parent_path() / folder_swap::staging_name(target.filename().string(), tag);
  ec.clear();
  bool ok = !f.in_place && make_dirs(target.parent_path(), &f.created, ec) && fs::create_directory(staging, ec);
  // ... or, in place or where its parent is not writable, the files wait inside the existing folder and
  // are moved in one by one.
  if (!ok && fs::is_directory(target)) {
    remove_if_empty(f.created);
    f.created.clear();
    f.in_place = true;
    staging = target / folder_swap::staging_name("", tag);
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

void OutputSession::stage_file(const std::string& path, const std::string& content) {
  const fs::path p(path);
  stage(p.has_parent_path() ? p.parent_path().string() : ".", p.filename().string(), content, true);
}

void OutputSession::stage(const std::string& dir, const std::string& name, const std::string& content,
                          bool in_place_file) {
  if (!write_files_) return;
  const std::string shown = display(dir, name);
  const Folder& f = folder_for(dir, in_place_file);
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
  files_.push_back({normalised(dir).string(), name, final_path, staged.string()});
}

void OutputSession::retire(const std::string& dir, const std::string& name) {
  if (!write_files_) return;
  const std::string final_path = (normalised(dir) / name).string();
  for (Staged& s : files_)
    if (s.final_path == final_path) {
      s.retire = true;
      return;
    }
  const std::string staged = (fs::path(folder_for(dir).staging) / name).string();
  files_.push_back({normalised(dir).string(), name, final_path, staged, true});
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

// A folder inside another that is built whole (reach --trajectory DIR/sub --out DIR): its files join the
// outer folder's new copy, so that the one swap of the outer folder carries both.
void OutputSession::merge_nested_folders() {
  for (auto inner = folders_.begin(); inner != folders_.end();) {
    auto outer = std::find_if(folders_.begin(), folders_.end(), [&](const auto& o) {
      return &o != &*inner && !o.second.in_place && within(inner->second.target, o.second.target);
    });
    if (outer == folders_.end()) {
      ++inner;
      continue;
    }
    const fs::path rel = fs::path(inner->second.target).lexically_relative(outer->second.target);
    for (Staged& s : files_) {
      if (s.folder != inner->first) continue;
      const fs::path moved = fs::path(outer->second.staging) / rel / s.name;
      if (!s.retire) {
        fs::create_directories(moved.parent_path());
        fs::rename(s.staged_path, moved);
      }
      s.folder = outer->first;
      s.name = (rel / s.name).string();
      s.staged_path = moved.string();
    }
    std::error_code ec;
    fs::remove_all(inner->second.staging, ec);
    remove_if_empty(inner->second.created);
    inner = folders_.erase(inner);
  }
}

// The files of the in-place folders, one rename each, the replaced ones kept aside in the staging folder
// until the commit stands (*moved: what undo_in_place() puts back).
void OutputSession::move_in_place(std::vector<Moved>* moved, std::vector<std::string>* created) {
  for (const Staged& s : files_) {
    if (!folders_.at(s.folder).in_place) continue;
    const fs::path final_path(s.final_path), staged(s.staged_path);
    std::error_code ec;
    if (s.retire && !fs::is_regular_file(fs::symlink_status(final_path, ec))) continue;  // nothing to remove
    if (!make_dirs(final_path.parent_path(), created, ec))
      throw folder_swap::Failure{final_path.parent_path().string(), ec.message()};
    fs::path backup;
    const auto st = fs::symlink_status(final_path, ec);
    if (fs::is_directory(st)) throw folder_swap::Failure{s.final_path, "a folder is in the way"};
    if (fs::exists(st)) {
      backup = staged.parent_path() / (".replaced." + staged.filename().string());
      fs::rename(final_path, backup, ec);
      if (ec) throw folder_swap::Failure{s.final_path, ec.message()};
    }
    if (!s.retire) {  // a retired file, if any, now waits as the backup: restored on failure, else dropped
      fs::rename(staged, final_path, ec);
      if (ec) {
        if (!backup.empty()) fs::rename(backup, final_path, ec);
        throw folder_swap::Failure{s.final_path, ec.message()};
      }
    }
    moved->push_back({final_path, backup});
  }
}

void OutputSession::commit() {
  end_progress();
  if (!write_files_ || files_.empty()) {
    discard();
    return;
  }
  folder_swap::abort_point("before_fill");
  struct Swap {
    const Folder* folder;
    std::unique_ptr<folder_swap::Lock> lock;
    std::set<std::string> retired;  // old files left out of the new folder (relative paths)
    fs::path old;                   // where the old folder went (empty: there was none)
    bool done = false;
  };
  std::vector<Swap> swaps;
  std::vector<Moved> moved;
  std::vector<std::string> created;
  try {
    merge_nested_folders();
    // 1. Each new folder built whole beside the old one (its files and the old ones it keeps); nothing that
    //    a reader sees has changed yet.
    for (auto& [key, f] : folders_) {
      if (f.in_place) continue;
      std::set<std::string> retired;
      for (const Staged& s : files_)
        if (s.folder == key && s.retire) retired.insert(fs::path(s.name).lexically_normal().generic_string());
      swaps.push_back({&f, std::make_unique<folder_swap::Lock>(f.target), std::move(retired), {}, false});
      if (swaps.back().lock->held()) folder_swap::fill_from(f.target, f.staging, swaps.back().retired);
    }
    folder_swap::abort_point("before_swap");
    // 2. In-place folders (the working directory), file by file.
    move_in_place(&moved, &created);
    // 3. One rename per folder: wholly old before it, wholly new after it.
    for (Swap& s : swaps) {
      for (int attempt = 0;; ++attempt) {
        std::error_code ec;
        if (folder_swap::swap_in(s.folder->staging, s.folder->target, s.lock->held(), &s.old, ec)) break;
        if (ec != std::errc::file_exists || s.lock->held() || attempt == 2)
          throw folder_swap::Failure{s.folder->target, ec.message()};
        // Made by another run meanwhile: build on what it wrote.
        s.lock = std::make_unique<folder_swap::Lock>(s.folder->target);
        if (s.lock->held()) folder_swap::fill_from(s.folder->target, s.folder->staging, s.retired);
      }
      s.done = true;
    }
  } catch (const folder_swap::Failure& e) {
    for (auto it = swaps.rbegin(); it != swaps.rend(); ++it)
      if (it->done) folder_swap::swap_back(it->folder->staging, it->folder->target, it->old);
    undo_in_place(moved);
    remove_if_empty(created);
    swaps.clear();
    discard();
    throw OutputError("cannot write " + e.path + ": " + e.reason + " (no output of this command was written)");
  } catch (const fs::filesystem_error& e) {  // in merging nested folders: nothing is in place yet
    swaps.clear();
    discard();
    throw OutputError("cannot write " + e.path1().string() + ": " + e.code().message() +
                      " (no output of this command was written)");
  }
  folder_swap::abort_point("before_cleanup");
  for (const Swap& s : swaps) {  // the old folders (at the staging paths after an exchange: discard())
    std::error_code ec;
    if (!s.old.empty() && s.old != s.folder->staging) fs::remove_all(s.old, ec);
  }
  swaps.clear();  // the locks, before the folders they name go
  discard();      // the staging folders now hold only the replaced files, or the old folders
}

void OutputSession::undo_in_place(const std::vector<Moved>& moved) {
  for (auto it = moved.rbegin(); it != moved.rend(); ++it) {
    std::error_code ec;
    fs::remove(it->final_path, ec);
    if (!it->backup.empty()) fs::rename(it->backup, it->final_path, ec);
  }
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

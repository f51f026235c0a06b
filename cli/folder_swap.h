#pragma once
// The file-system steps of an output commit (output_session.h): a new output folder is built whole beside
// the old one and put in its place by one rename, so that a reader, or a run killed at any point, sees the
// old folder or the new one and never a mix. Linux: renameat2(RENAME_EXCHANGE) swaps the two folders in
// one step; where the file system cannot exchange, the old folder is renamed away first (for a moment
// there is no folder, but never a mixed one).
#include <filesystem>
#include <set>
#include <string>

namespace seahop::cli::folder_swap {

// Why a commit step failed: the path and what was wrong with it (for the OutputError that names both).
struct Failure {
  std::string path, reason;
};

// Whether `folder` must not be swapped away but written into file by file: the file-system root, a mount
// point (it cannot be renamed), a folder shared with others (the sticky bit, as /tmp), or one that holds the
// working directory or the home directory (the process, the shell and others are in it).
bool stays_in_place(const std::filesystem::path& folder);

// `.NAME.staging-PID-N` (beside the folder NAME) or `.staging-PID-N` (inside it): a commit's work folder.
std::string staging_name(const std::string& folder_name, const std::string& tag);
// The PID in a staging folder's name, or 0 when the name is not one.
long staging_pid(const std::string& name);
// Removes the staging folders beside `folder` and inside it whose process is gone: what a run killed before
// it finished its commit left behind (its new files not yet in place, or the old folder not yet removed).
void remove_stale(const std::filesystem::path& folder);

// An exclusive lock on an existing folder (flock on the folder itself, so that two runs writing into the
// same folder take turns: each new folder is built from the current one). Holds none when the folder does
// not exist; re-locks when the folder was swapped while it waited.
class Lock {
 public:
  explicit Lock(const std::filesystem::path& folder);
  ~Lock();
  Lock(const Lock&) = delete;
  Lock& operator=(const Lock&) = delete;
  bool held() const { return fd_ >= 0; }

 private:
  int fd_ = -1;
};

// Adds to `staging` (which holds the new files) every entry of `folder` that the new files do not
// replace: files as hard links (copies where the file system has none), links as links, sub-folders
// entry by entry. `retired` (paths relative to the folder) are left out, and so are staging folders.
// The folder's permissions go to `staging` too. Throws Failure naming the path it could not carry over; an
// old folder where a new file goes (or an old file where a new folder goes) is one: "a folder is in the way".
void fill_from(const std::filesystem::path& folder, const std::filesystem::path& staging,
               const std::set<std::string>& retired);

// Puts `staging` in place of `folder`. `existed`: the folder was there when `staging` was filled from it;
// they are exchanged, and *old is where the old folder now is (`staging`, or beside it where the file system
// cannot exchange), for the caller to remove. Otherwise `staging` is renamed to `folder` and *old is empty;
// a folder made meanwhile is not replaced (false, ec = file_exists: fill again from it). Returns false with
// `ec` set when nothing changed.
bool swap_in(const std::filesystem::path& staging, const std::filesystem::path& folder, bool existed,
             std::filesystem::path* old, std::error_code& ec);
// Undoes swap_in (a later folder of the same commit failed): the old folder back at `folder`, the new one
// at `staging` again.
void swap_back(const std::filesystem::path& staging, const std::filesystem::path& folder,
               const std::filesystem::path& old);

// Test hook: with SEAHOP_TEST_COMMIT_ABORT_AT=STEP in the environment, the process ends at once
// (_exit(kAbortExitCode), like a kill) when the commit reaches STEP. Steps: before_fill, before_swap,
// before_cleanup (see OutputSession::commit).
constexpr int kAbortExitCode = 86;
void abort_point(const char* step);

}  // namespace seahop::cli::folder_swap

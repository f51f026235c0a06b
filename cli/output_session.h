#pragma once
// The output session of one command run: everything a command writes (files, its JSON result, its text
// on stdout and stderr) goes through the session of the thread that runs it, so that
//  - a command's files appear all together or not at all: the new output folder is built whole beside the
//    old one (the new files, and hard links to the old files it keeps) and, once the command returned, put
//    in its place by one rename (folder_swap.h). A reader, or a run killed at any moment, sees the old
//    folder or the new one, never a mix; a failed run leaves the earlier outputs whole and creates no
//    folder; the next run removes what a killed one left beside the folder. The working directory (or a
//    folder holding it, or one whose parent cannot be written) is not swapped away under the process: its
//    files are moved in one by one, each by one rename;
//  - the Python module can run the very same command in-process and get the result as a dict, with files
//    written only when the caller asked for them.
#include <filesystem>
#include <map>
#include <set>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "seahop/base/errors.h"
#include "progress_line.h"

namespace seahop::cli {

// An output that cannot be written (a folder in the way, a path below a file, a full disk). It is the
// user's to fix, so the CLI treats it as bad input (exit code 2); the message names the path.
struct OutputError : InputError {
  explicit OutputError(const std::string& what) : InputError(what) {}
};

class OutputSession {
 public:
  // write_files false: staged files are dropped (the Python module without out=).
  explicit OutputSession(bool write_files = true);
  ~OutputSession();  // discards whatever was not committed
  OutputSession(const OutputSession&) = delete;
  OutputSession& operator=(const OutputSession&) = delete;

  // Stages DIR/NAME. The content goes to disk at once (into the staging folder), so memory stays small.
  void stage(const std::string& dir, const std::string& name, const std::string& content) {
    stage(dir, name, content, false);
  }
  // Stages a file the user named by its path (apex --trajectory FILE): its folder is not an output folder
  // of its own, so the file is moved in by one rename and the folder is not swapped.
  void stage_file(const std::string& path, const std::string& content);
  // DIR/NAME, an earlier output that this run's outputs would contradict, is removed by commit() with the
  // rest (all or nothing: a failed commit puts it back). Staging the same name later writes it instead.
  void retire(const std::string& dir, const std::string& name);
  // Puts every staged file into place, creating the output folders: one swap per folder (a folder inside
  // another goes with the outer one's swap), file by file in place. All or nothing: if any step fails,
  // the swapped folders are swapped back, the moved files put back, the replaced ones restored and the
  // created folders removed, then it throws OutputError naming the path.
  void commit();
  // Removes the staging folders (and any folder created for them).
  void discard();

  // The command's result, the dict it writes as JSON (the last one set).
  void set_result(const nlohmann::json& j) { result_ = j; has_result_ = true; }
  bool has_result() const { return has_result_; }
  const nlohmann::json& result() const { return result_; }

  // The command's text for stdout and stderr, held until commit (the CLI prints it then; nothing is said
  // about files that were never written).
  std::ostream& text() { return text_; }
  std::ostream& note() { return note_; }
  // A line for stderr, once per run however often it is asked for (a result written and also printed).
  void note_once(const std::string& line) {
    if (noted_.insert(line).second) note_ << line << "\n";
  }
  std::string take_text() { return take(text_); }
  std::string take_note() { return take(note_); }

  bool writes_files() const { return write_files_; }

  // The progress sink of this command run, for a `--progress on|off|auto` option. With a callback installed
  // (the Python module's progress=f) that callback, unless the mode is off; otherwise one updating line on
  // the process's stderr when the mode enables it (auto: stderr is a terminal), ended before the command's
  // own messages are printed. Throws InputError naming `option` for another mode. The library calls the
  // sink on the command's own thread only.
  Progress progress(const std::string& mode, const std::string& option = "--progress");
  void set_progress_callback(Progress callback) { progress_callback_ = std::move(callback); }
  // Ends the progress line, if one was drawn (commit and discard do it too).
  void end_progress();

 private:
  struct Staged {
    std::string folder;  // key of its output folder in folders_
    std::string name;    // its path below that folder
    std::string final_path, staged_path;
    bool retire = false;  // remove final_path instead of writing it
  };
  struct Folder {
    std::string target;                 // the folder replaced (a link to a folder: the folder it names)
    std::string staging;                // the new folder being built, or (in place) where its files wait
    bool in_place = false;              // files moved in one by one instead of one swap
    std::vector<std::string> created;   // folders made for the staging folder, outermost first
  };
  struct Moved {
    std::filesystem::path final_path, backup;  // backup: the replaced file (empty: none)
  };
  static std::string take(std::ostringstream& s);
  Folder& folder_for(const std::string& dir, bool in_place_file = false);
  void stage(const std::string& dir, const std::string& name, const std::string& content, bool in_place_file);
  void merge_nested_folders();
  void move_in_place(std::vector<Moved>* moved, std::vector<std::string>* created);
  static void undo_in_place(const std::vector<Moved>& moved);

  bool write_files_;
  std::map<std::string, Folder> folders_;  // by normalised output folder
  std::vector<Staged> files_;
  nlohmann::json result_;
  bool has_result_ = false;
  std::ostringstream text_, note_;
  std::set<std::string> noted_;
  Progress progress_callback_;
  std::unique_ptr<ProgressLine> progress_line_;
};

// The session of the calling thread. main() and the Python module install one per command run; without
// one, a default session that writes files is used (and must be committed by whoever ran the command).
OutputSession& output();

// Installs `s` as the calling thread's session for the scope.
class ScopedOutputSession {
 public:
  explicit ScopedOutputSession(OutputSession& s);
  ~ScopedOutputSession();

 private:
  OutputSession* previous_;
};

// For a command that must end the process itself (std::_Exit) after its work: commits the calling thread's
// session and prints its held text, as main() would have. Throws OutputError like commit().
void commit_output_before_exit();

// Throws OutputError (before any computation) if DIR cannot become an output folder: it is a file, or it
// lies below a file. Creates nothing. A session that writes no files accepts any DIR.
void check_output_dir(const std::string& dir);

}  // namespace seahop::cli

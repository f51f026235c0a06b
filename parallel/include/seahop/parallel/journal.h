#pragma once
// A journal: the record of a farm's finished tasks (farm.h) in one file of JSON lines, so that a run that is
// killed loses only the tasks in flight and a rerun with resume computes only the rest.
//
// Line 1 is a header naming the run (its identity: a run of other tasks must not resume from it), then one
// line per finished task, in the order they finished. Each line is written whole and fsynced at once, so a
// kill leaves whole lines and at most one torn last line; reading skips the torn line (its task runs again)
// and cuts it off before anything is appended. A task journaled twice (a late duplicate) counts once.
//
// Generic over a codec for the task results (Journal<Codec>), with
//   using Result = ...;
//   static nlohmann::json to_json(const Result&);        // one journal line
//   static Result from_json(const nlohmann::json&);      // throws on a line that is not a result
//   static int index(const Result&);                     // the task it belongs to
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace seahop::parallel {

// How the messages name things (a sweep: "design", "a different spec or seahop build ...").
// A run's identity for its journal header: 16 hex digits of the FNV-1a hash of `text` (what defines the run's
// tasks, e.g. its spec as JSON), so that a journal of another run is told apart and never resumed.
std::string journal_identity(const std::string& text);

struct JournalWords {
  std::string task = "task";  // "design index out of range", "not a design result"
  std::string earlier_run = "a journal of an earlier run is here: pass resume to continue it";
  std::string other_run = "written for a different run";
};

// The untyped journal: lines as JSON, the index of a line through index_of.
class JournalFile {
 public:
  // Opens (creates) `path` for `tasks` tasks. The header is `header` with identity_key: identity. With
  // resume an existing journal must carry the same identity; without resume an existing journal is an
  // InputError (nothing is overwritten). A path that is not a regular file is an InputError naming it.
  JournalFile(const std::string& path, const nlohmann::json& header, const std::string& identity_key,
              const std::string& identity, int tasks, bool resume,
              const std::function<int(const nlohmann::json&)>& index_of, const JournalWords& words = {});
  ~JournalFile();
  JournalFile(const JournalFile&) = delete;
  JournalFile& operator=(const JournalFile&) = delete;
  // The result lines read back on resume, the first of each task, in journal order.
  const std::vector<nlohmann::json>& done() const { return done_; }
  const std::vector<int>& done_indices() const { return done_index_; }  // the task of each
  // Appends one line (no newline in it), written whole and fsynced.
  void append(const std::string& line);
  const std::string& path() const { return path_; }

 private:
  std::string path_;
  int fd_ = -1;
  std::vector<nlohmann::json> done_;
  std::vector<int> done_index_;
};

template <class Codec>
class Journal {
 public:
  using Result = typename Codec::Result;
  Journal(const std::string& path, const nlohmann::json& header, const std::string& identity_key,
          const std::string& identity, int tasks, bool resume, const JournalWords& words = {})
      : file_(path, header, identity_key, identity, tasks, resume,
              [](const nlohmann::json& j) { return Codec::index(Codec::from_json(j)); }, words) {
    for (const nlohmann::json& j : file_.done()) done_.push_back(Codec::from_json(j));
  }
  const std::vector<Result>& done() const { return done_; }
  void append(const Result& r) { file_.append(Codec::to_json(r).dump()); }
  JournalFile& file() { return file_; }
  const std::string& path() const { return file_.path(); }

 private:
  JournalFile file_;
  std::vector<Result> done_;
};

}  // namespace seahop::parallel

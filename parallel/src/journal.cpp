// The journal of a farm (journal.h): read back on resume, appended one fsynced line at a time.
#include "seahop/parallel/journal.h"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <stdexcept>

#include "seahop/base/errors.h"

namespace seahop::parallel {

std::string journal_identity(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a, 64 bits
  for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}


JournalFile::JournalFile(const std::string& path, const nlohmann::json& header, const std::string& identity_key,
                         const std::string& identity, int tasks, bool resume,
                         const std::function<int(const nlohmann::json&)>& index_of, const JournalWords& words)
    : path_(path) {
  struct stat st {};
  const bool exists = ::stat(path_.c_str(), &st) == 0;
  // A folder (or a device) where the journal should be would fail deep in the reading: say what it is.
  if (exists && !S_ISREG(st.st_mode))
    throw InputError(path_ + ": expected the journal file here, found " +
                     (S_ISDIR(st.st_mode) ? "a directory" : "something that is not a regular file"));
  if (exists && !resume) throw InputError(path_ + ": " + words.earlier_run);
  off_t good_end = 0;
  if (exists) {
    std::ifstream in(path_, std::ios::binary);
    if (!in) throw InputError(path_ + ": cannot read the journal");
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    size_t pos = 0;
    int line = 0;
    std::vector<bool> seen(tasks, false);
    while (pos < text.size()) {
      const size_t nl = text.find('\n', pos);
      if (nl == std::string::npos) break;  // a torn last line: the task was in flight, it runs again
      ++line;
      const std::string at = path_ + ":" + std::to_string(line) + ": ";
      nlohmann::json j;
      try {
        j = nlohmann::json::parse(text.substr(pos, nl - pos));
      } catch (const std::exception&) {
        throw InputError(at + "not a journal line (the journal is damaged)");
      }
      if (line == 1) {
        if (!j.contains(identity_key) || j[identity_key] != identity) throw InputError(path_ + ": " + words.other_run);
      } else {
        int index = -1;
        try {
          index = index_of(j);
        } catch (const std::exception&) {
          throw InputError(at + "not a " + words.task + " result (the journal is damaged)");
        }
        if (index < 0 || index >= tasks) throw InputError(at + words.task + " index out of range");
        if (!seen[index]) {
          done_.push_back(std::move(j));
          done_index_.push_back(index);
        }
        seen[index] = true;
      }
      pos = nl + 1;
      good_end = static_cast<off_t>(pos);
    }
  }
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  if (fd_ < 0) throw InputError(path_ + ": cannot open the journal for writing");
  if (exists && ::ftruncate(fd_, good_end) != 0) throw std::runtime_error(path_ + ": cannot drop the torn last line");
  if (good_end == 0) {
    nlohmann::json h = header;
    h[identity_key] = identity;
    append(h.dump());
  }
}

JournalFile::~JournalFile() {
  if (fd_ >= 0) ::close(fd_);
}

void JournalFile::append(const std::string& line) {
  const std::string text = line + "\n";
  // One write of the whole line, then fsync: a crash leaves whole lines and at most one torn last line.
  if (::write(fd_, text.data(), text.size()) != static_cast<ssize_t>(text.size()) || ::fsync(fd_) != 0)
    throw std::runtime_error(path_ + ": cannot append to the journal");
}

}  // namespace seahop::parallel

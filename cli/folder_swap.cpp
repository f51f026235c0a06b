#include "folder_swap.h"

#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <cstring>

namespace fs = std::filesystem;

namespace seahop::cli::folder_swap {
namespace {

constexpr const char* kMark = ".staging-";

bool process_alive(long pid) { return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM; }

void fill(const fs::path& from, const fs::path& to, const fs::path& rel, const std::set<std::string>& retired) {
  for (const auto& e : fs::directory_iterator(from)) {
    const std::string name = e.path().filename().string();
    if (staging_pid(name) > 0) continue;  // another run's work folder, not an output
    const fs::path dst = to / name;
    const std::string r = (rel / name).generic_string();
    const fs::file_status st = e.symlink_status(), new_st = fs::symlink_status(dst);
    if (fs::exists(new_st)) {  // the new outputs have this path
      const bool old_dir = fs::is_directory(st), new_dir = fs::is_directory(new_st);
      if (old_dir && new_dir) fill(e.path(), dst, rel / name, retired);
      else if (old_dir != new_dir) throw Failure{e.path().string(), old_dir ? "a folder is in the way" : "a file is in the way"};
      continue;  // replaced by the new file
    }
    if (fs::is_regular_file(st) && retired.count(r)) continue;
    if (fs::is_directory(st)) {
      fs::create_directory(dst);
      fs::permissions(dst, st.permissions());
      fill(e.path(), dst, rel / name, retired);
    } else if (fs::is_symlink(st)) {
      fs::copy_symlink(e.path(), dst);
    } else if (fs::is_regular_file(st)) {
      std::error_code ec;
      fs::create_hard_link(e.path(), dst, ec);  // no copy of the data: the old file itself
      if (ec) fs::copy_file(e.path(), dst);     // a file system without hard links (or not ours to link)
    } else {
      throw Failure{e.path().string(), "not a file, folder or link: it cannot be carried into the new folder"};
    }
  }
}

bool within(const fs::path& inner, const fs::path& outer) {
  auto [o, i] = std::mismatch(outer.begin(), outer.end(), inner.begin(), inner.end());
  return o == outer.end();
}

}  // namespace

bool stays_in_place(const fs::path& folder) {
  std::error_code ec;
  const fs::path real = fs::weakly_canonical(folder, ec);
  if (ec || real == real.root_path()) return true;
  struct stat st {}, up {};
  if (::stat(real.c_str(), &st) == 0) {
    if (st.st_mode & S_ISVTX) return true;
    if (::stat(real.parent_path().c_str(), &up) == 0 && up.st_dev != st.st_dev) return true;
  }
  const fs::path cwd = fs::current_path(ec);
  if (ec || within(cwd, real)) return true;
  const char* home = std::getenv("HOME");
  if (home && *home && within(fs::weakly_canonical(home, ec), real)) return true;
  return false;
}

std::string staging_name(const std::string& folder_name, const std::string& tag) {
  return folder_name.empty() ? "." + tag : "." + folder_name + "." + tag;
}

long staging_pid(const std::string& name) {
  if (name.empty() || name[0] != '.') return 0;
  const std::size_t at = name.rfind(kMark);
  if (at == std::string::npos) return 0;
  const char* digits = name.c_str() + at + std::strlen(kMark);
  char* end = nullptr;
  const long pid = std::strtol(digits, &end, 10);
  return end != digits && *end == '-' && pid > 0 ? pid : 0;
}

void remove_stale(const fs::path& folder) {
  auto sweep = [](const fs::path& dir, const std::string& prefix) {
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string name = it->path().filename().string();
      if (name.rfind(prefix, 0) != 0) continue;
      const long pid = staging_pid(name);
      std::error_code rec;
      if (pid > 0 && !process_alive(pid)) fs::remove_all(it->path(), rec);
    }
  };
  sweep(folder.parent_path(), "." + folder.filename().string() + kMark);
  sweep(folder, kMark);
}

Lock::Lock(const fs::path& folder) {
  for (;;) {
    const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return;  // no folder yet: nothing to build on
    struct stat locked {}, now {};
    if (::flock(fd, LOCK_EX) == 0 && ::fstat(fd, &locked) == 0 && ::stat(folder.c_str(), &now) == 0 &&
        locked.st_ino == now.st_ino && locked.st_dev == now.st_dev) {
      fd_ = fd;
      return;
    }
    ::close(fd);  // swapped by another run while this one waited: lock the folder that is there now
    if (::stat(folder.c_str(), &now) != 0) return;
  }
}

Lock::~Lock() {
  if (fd_ >= 0) ::close(fd_);  // releases the lock
}

void fill_from(const fs::path& folder, const fs::path& staging, const std::set<std::string>& retired) {
  try {
    fs::permissions(staging, fs::status(folder).permissions());
    fill(folder, staging, {}, retired);
  } catch (const fs::filesystem_error& e) {
    throw Failure{e.path1().string(), e.code().message()};
  }
}

bool swap_in(const fs::path& staging, const fs::path& folder, bool existed, fs::path* old, std::error_code& ec) {
  old->clear();
  ec.clear();
  if (!existed) {  // nothing to exchange with: the new folder must not replace one made meanwhile
    if (::renameat2(AT_FDCWD, staging.c_str(), AT_FDCWD, folder.c_str(), RENAME_NOREPLACE) == 0) return true;
    if (errno == EINVAL || errno == ENOSYS) {  // no RENAME_NOREPLACE here
      if (fs::exists(fs::symlink_status(folder))) errno = EEXIST;
      else if (::rename(staging.c_str(), folder.c_str()) == 0) return true;
    }
    ec.assign(errno == ENOTEMPTY ? EEXIST : errno, std::generic_category());
    return false;
  }
  if (::renameat2(AT_FDCWD, staging.c_str(), AT_FDCWD, folder.c_str(), RENAME_EXCHANGE) == 0) {
    *old = staging;
    return true;
  }
  if (errno != EINVAL && errno != ENOSYS) {
    ec.assign(errno, std::generic_category());
    return false;
  }
  // The file system cannot exchange: the old folder goes aside first, then the new one moves in.
  const fs::path aside = staging.string() + "-old";
  if (::rename(folder.c_str(), aside.c_str()) != 0) {
    ec.assign(errno, std::generic_category());
    return false;
  }
  if (::rename(staging.c_str(), folder.c_str()) != 0) {
    ec.assign(errno, std::generic_category());
    ::rename(aside.c_str(), folder.c_str());
    return false;
  }
  *old = aside;
  return true;
}

void swap_back(const fs::path& staging, const fs::path& folder, const fs::path& old) {
  if (old.empty()) {
    ::rename(folder.c_str(), staging.c_str());
  } else if (old == staging) {
    ::renameat2(AT_FDCWD, staging.c_str(), AT_FDCWD, folder.c_str(), RENAME_EXCHANGE);
  } else {
    ::rename(folder.c_str(), staging.c_str());
    ::rename(old.c_str(), folder.c_str());
  }
}

void abort_point(const char* step) {
  const char* at = std::getenv("SEAHOP_TEST_COMMIT_ABORT_AT");
  if (at && std::strcmp(at, step) == 0) ::_exit(kAbortExitCode);
}

}  // namespace seahop::cli::folder_swap

// Reading input files: one reader for every file, strict YAML mappings with line numbers (input_file.h).
#include "seahop/base/input_file.h"

#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <cstring>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <yaml-cpp/yaml.h>

#include "seahop/base/errors.h"
#include "seahop/base/validate.h"
#include "seahop/base/yaml_strict.h"

namespace seahop {

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string::npos) return "";
  const auto b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

bool read_number(const std::string& text, double* v, std::string* why) {
  const char* begin = text.c_str();
  char* end = nullptr;
  errno = 0;
  *v = std::strtod(begin, &end);
  why->clear();
  if (end == begin || end != begin + text.size()) return false;  // trailing garbage ("1.0x") is no number
  if (errno == ERANGE && std::fabs(*v) > 1) {
    *why = " (beyond the largest double, about 1.8e+308)";
    return false;
  }
  // strtod reports a subnormal result as a range error too; either way it is not a value anyone measured.
  if (errno == ERANGE || (*v != 0 && std::fabs(*v) < DBL_MIN)) {
    *why = " (a subnormal number: nonzero, but below 2.2e-308, the smallest normal double; write 0 for zero)";
    return false;
  }
  return std::isfinite(*v);  // "nan" and "inf" read, but are no finite numbers
}

double parse_number(const std::string& text, const std::string& what) {
  double v = 0;
  std::string why;
  if (!read_number(text, &v, &why))
    throw InputError(what + ": expected a finite number, got '" + printable(text) + "'" + why);
  return v;
}

namespace {

// The kind of a file that is not a regular file, for "is a FIFO (expected a regular file)".
const char* kind_of(mode_t mode) {
  if (S_ISDIR(mode)) return "a directory";
  if (S_ISFIFO(mode)) return "a FIFO";
  if (S_ISSOCK(mode)) return "a socket";
  if (S_ISCHR(mode)) return "a character device";
  if (S_ISBLK(mode)) return "a block device";
  return "not a regular file";
}

std::string not_regular(mode_t mode) {
  // Only regular files are read: a FIFO or a terminal would block the command until someone writes to it,
  // and a device such as /dev/zero never ends.
  return std::string("is ") + kind_of(mode) + " (expected a regular file)";
}

std::string size_text(std::size_t bytes) {
  return bytes % (1u << 20) == 0 ? std::to_string(bytes >> 20) + " MiB" : std::to_string(bytes) + " bytes";
}

// Closes the descriptor on every way out of read_input_file.
struct Fd {
  int fd;
  ~Fd() {
    if (fd >= 0) ::close(fd);
  }
};

}  // namespace

std::string input_file_problem(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return errno == ENOENT ? "no such file" : std::strerror(errno);
  return S_ISREG(st.st_mode) ? "" : not_regular(st.st_mode);
}

std::string read_input_file(const std::string& path, const std::string& what, std::size_t max_bytes) {
  const std::string name = printable(path, 200);
  auto fail = [&](const std::string& why) -> void { throw InputError(name + ": cannot open " + what + ": " + why); };
  // The type first, without opening (opening a device can have effects of its own; a symlink loop is ELOOP).
  const std::string problem = input_file_problem(path);
  if (!problem.empty()) fail(problem);
  // O_NONBLOCK: should the path have become a FIFO since, open() returns at once and fstat() rejects it.
  const Fd in{::open(path.c_str(), O_RDONLY | O_NONBLOCK | O_CLOEXEC | O_NOCTTY)};
  if (in.fd < 0) fail(errno == ENOENT ? "no such file" : std::strerror(errno));
  struct stat st {};
  if (::fstat(in.fd, &st) != 0) fail(std::strerror(errno));
  if (!S_ISREG(st.st_mode)) fail(not_regular(st.st_mode));
  const std::string too_big = "larger than " + size_text(max_bytes);
  if (std::uint64_t(st.st_size) > max_bytes) fail(too_big);  // before reading a byte
  // Read to the end (files under /proc say size 0), stopping as soon as more than max_bytes have come: a file
  // that grows while it is read is refused as well. A failing read (EIO from /proc/self/mem) is an error,
  // not an empty file.
  std::string text;
  text.reserve(std::size_t(st.st_size));
  char buf[1 << 16];
  for (;;) {
    const ssize_t n = ::read(in.fd, buf, sizeof buf);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) fail(std::string("read error: ") + std::strerror(errno));
    if (n == 0) break;
    text.append(buf, std::size_t(n));
    if (text.size() > max_bytes) fail(too_big);
  }
  return strip_utf8_bom(text);
}

std::string strip_utf8_bom(const std::string& text) {
  return text.rfind("\xEF\xBB\xBF", 0) == 0 ? text.substr(3) : text;
}

void reject_json_result(const std::string& path, const std::string& what) {
  if (path.size() >= 5 && path.compare(path.size() - 5, 5, ".json") == 0)
    throw InputError(printable(path, 200) + ": a JSON result is not a parameter file: --config expects YAML of " +
                     what + " (after `seahop sysid fit`, pass DIR/fitted.yaml, written next to fit.json)");
}

std::vector<YamlEntry> read_yaml_mapping(const std::string& path, const std::string& what) {
  reject_json_result(path, what);
  return parse_yaml_mapping(read_input_file(path, "YAML file", limits::kMaxYamlBytes), path, what);
}

std::vector<YamlEntry> parse_yaml_mapping(const std::string& text, const std::string& source, const std::string& what) {
  const std::string name = printable(source, 200);
  const YAML::Node root = load_yaml_strict(text, name);
  std::vector<YamlEntry> entries;
  if (root.IsNull()) return entries;
  if (!root.IsMap()) throw InputError(name + ": expected a mapping of " + what);
  for (const auto& kv : root) {
    const std::string key = kv.first.Scalar();  // load_yaml_strict: every key is a plain scalar
    const std::string where = name + ":" + yaml_line(kv.first) + ": key '" + printable(key) + "'";
    if (!kv.second.IsScalar()) throw InputError(where + ": expected a number");
    entries.push_back({key, kv.second.Scalar(), where});
  }
  return entries;
}

void apply_key_value_overrides(const std::vector<std::string>& overrides,
                               const std::function<void(const std::string& key, double value)>& set) {
  for (const auto& o : overrides) {
    const auto eq = o.find('=');
    if (eq == std::string::npos || eq == 0) throw InputError("--set '" + printable(o) + "': expected KEY=VALUE");
    try {
      set(o.substr(0, eq), parse_number(o.substr(eq + 1), "value"));
    } catch (const InputError& e) {
      throw InputError("--set " + printable(o) + ": " + e.what());
    }
  }
}

void apply_yaml_entry(const YamlEntry& e, const std::function<void()>& apply) {
  try {
    apply();
  } catch (const InputError& err) {
    const std::string msg = err.what();
    throw InputError(msg.rfind(e.where, 0) == 0 ? msg : e.where + ": " + msg);
  }
}

}  // namespace seahop

#pragma once
// Runs the seahop binary and captures stdout, stderr and the exit code.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

struct CliResult {
  int code;
  std::string out, err;
};

inline std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

#ifdef SEAHOP_TEST_DATA
const std::string kData = SEAHOP_TEST_DATA;  // tests/data
#endif

// A fresh output folder name for one test, unique per test process.
inline std::string out_dir(const std::string& name) {
  return ::testing::TempDir() + name + "_" + std::to_string(::getpid());
}

// An empty folder for one test (removed first if an earlier run left it), unique per test process.
inline std::string fresh_dir(const std::string& name) {
  const std::string d = ::testing::TempDir() + "seahop_" + name + "_" + std::to_string(::getpid());
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d);
  return d;
}

// Writes `text` to `path` and returns the path.
inline std::string write_file(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

// Runs "PREFIX seahop ARGS" through the shell (a prefix such as "timeout 60 ").
inline CliResult run_seahop_with_prefix(const std::string& prefix, const std::string& args) {
  static int n = 0;
  const std::string base = ::testing::TempDir() + "seahop_cli_" + std::to_string(::getpid()) + "_" + std::to_string(++n);
  const std::string cmd = prefix + std::string(SEAHOP_BIN) + " " + args + " >" + base + ".out 2>" + base + ".err";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(base + ".out"), slurp(base + ".err")};
}

// Open MPI refuses to start as root without these; the tests may run as root in containers. A test file that
// starts mpirun holds one: `const AllowMpiAsRoot g_env;`.
struct AllowMpiAsRoot {
  AllowMpiAsRoot() {
    setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
    setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
  }
};

// Runs a shell command line; its stdout and stderr together into *out when given. The exit code.
inline int sh(const std::string& cmd, std::string* out = nullptr) {
  static int n = 0;
  const std::string log = ::testing::TempDir() + "seahop_sh_" + std::to_string(::getpid()) + "_" + std::to_string(++n);
  const int st = std::system(("(" + cmd + ") >" + log + " 2>&1").c_str());
  if (out) *out = slurp(log);
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

inline bool have_mpirun() { return sh("command -v mpirun") == 0; }

inline CliResult run_seahop(const std::string& args) { return run_seahop_with_prefix("", args); }
// `prefix` goes before the command line (e.g. "cd DIR && " or "NAME=VALUE ").
inline CliResult run_seahop(const std::string& args, const std::string& prefix) { return run_seahop_with_prefix(prefix, args); }

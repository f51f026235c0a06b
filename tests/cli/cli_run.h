#pragma once
// Runs the seahop binary and captures stdout, stderr and the exit code.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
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

inline CliResult run_seahop(const std::string& args) {
  static int n = 0;
  const std::string base = ::testing::TempDir() + "seahop_cli_" + std::to_string(::getpid()) + "_" + std::to_string(++n);
  const std::string cmd = std::string(SEAHOP_BIN) + " " + args + " >" + base + ".out 2>" + base + ".err";
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(base + ".out"), slurp(base + ".err")};
}

#pragma once
// Runs the real balancelab binary (path from CMake) and captures stdout, stderr and the exit
// code: the CLI is tested as a user meets it.

#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "tests/temp_files.h"

namespace balance::testing {

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// A shell command line (for setpriv, ulimit, timeout), stdout captured and stderr through a
// file (a pipe for both could block on a full stderr).
inline CommandResult runShell(const std::string& cmd) {
  static int counter = 0;
  const std::string err_path = ::testing::TempDir() + "balancelab_stderr_" +
                               std::to_string(::getpid()) + "_" + std::to_string(counter++);
  CommandResult r;
  FILE* p = ::popen((cmd + " 2>" + err_path).c_str(), "r");
  if (p == nullptr) return r;
  std::array<char, 4096> buf{};
  std::size_t n = 0;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.out.append(buf.data(), n);
  const int status = ::pclose(p);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = readFile(err_path);
  std::remove(err_path.c_str());
  return r;
}

// `args` is appended to the binary's path as shell words (quote as needed).
inline CommandResult runBalancelab(const std::string& args) {
  return runShell(std::string(BALANCELAB_BIN) + " " + args);
}

// The command failed as every command fails on bad input: exit code `code` and one line on
// stderr that contains `fragment`.
inline void expectOneErrorLine(const CommandResult& r, int code, const std::string& fragment) {
  EXPECT_EQ(r.exit_code, code) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(fragment), std::string::npos) << r.err;
}

}  // namespace balance::testing

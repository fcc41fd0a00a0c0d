#pragma once
// Temporary files of a test program, shared by every folder's tests: a fresh path per program
// and name (with what a previous run left there removed), a file written or read in one call.

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace balance::testing {

// TempDir()/PREFIX_STEM_PID.EXT for name "STEM.EXT" (or PREFIX_NAME_PID), with whatever a
// previous run left there removed: the file or folder, and a database's -wal, -shm and
// .lock companions.
inline std::string tempPath(const std::string& prefix, const std::string& name) {
  namespace fs = std::filesystem;
  const fs::path n(name);
  const std::string p = ::testing::TempDir() + prefix + "_" + n.stem().string() + "_" +
                        std::to_string(::getpid()) + n.extension().string();
  std::error_code ec;
  fs::remove_all(p, ec);
  for (const char* s : {"-wal", "-shm", ".lock"}) fs::remove(p + s, ec);
  return p;
}

// tempPath with the program's prefix given once: `const TempFiles temp{"plot"};` then
// temp("lab.db").
struct TempFiles {
  std::string prefix;
  std::string operator()(const std::string& name) const { return tempPath(prefix, name); }
};

// The bytes of the file at `path` ("" when it cannot be read).
inline std::string readFile(const std::string& path) {
  std::ifstream f(path, std::ios::binary);
  std::ostringstream s;
  s << f.rdbuf();
  return s.str();
}

// Writes `text` to `path` (replacing it) and returns the path.
inline std::string writeFile(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

}  // namespace balance::testing

#pragma once
// Fixture helpers shared by the window and command-line tests of ui/ and lab/: a temporary
// path per test program (its database's companions removed), a file written in one call,
// the frames of a frames folder.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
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

// Writes `text` to `path` (replacing it) and returns the path.
inline std::string writeFile(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
  return path;
}

// Frame i of a frames folder (`render --out DIR`, `run --frames DIR`): DIR/frame_NNNNNN.png.
inline std::string framePng(const std::string& dir, int i) {
  char name[32];
  std::snprintf(name, sizeof name, "/frame_%06d.png", i);
  return dir + name;
}

}  // namespace balance::testing

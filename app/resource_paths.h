#pragma once
// Where balancelab finds the files it ships with: the bundled protocols and the example input
// scripts (issue 16). The same rule serves the build tree and an installed (or relocated) copy,
// looked at in this order:
//
//  1. $BALANCELAB_DATA_DIR, a folder laid out like PREFIX/share/balancelab (protocols/,
//     scripts/). When it is set it is the only place looked at: a wrong value is reported
//     (origin says what is missing), never papered over by another folder.
//  2. Beside the executable: BIN/../share/balancelab/..., BIN the folder of the running
//     program's real path (/proc/self/exe). PREFIX/bin/balancelab finds PREFIX/share/balancelab
//     wherever PREFIX is, so a copy moved to another prefix still works.
//  3. The source tree (protocols/library, data/scripts), only when the running program lies
//     inside the build tree it was compiled in: the developer's build/... binaries and tests.
//     An installed binary is not inside its build tree, so it never reads a build-machine path.

#include <filesystem>
#include <string>

namespace balance::app {

enum class Resource {
  Protocols,  // the bundled protocol files (*.toml): share/balancelab/protocols
  Scripts,    // example input scripts (CSV t,u): share/balancelab/scripts
};

// The environment variable of rule 1.
inline constexpr const char* kDataDirVariable = "BALANCELAB_DATA_DIR";

struct ResourceDir {
  std::filesystem::path path;  // the folder; empty when not found
  std::string origin;  // how it was found, or (not found) where it was looked for and the fix
  bool found() const { return !path.empty(); }
};

// What the rule looks at, apart from the files themselves (tests give their own).
struct ResourceSearch {
  std::string data_dir_variable;     // the value of $BALANCELAB_DATA_DIR ("" when unset)
  std::filesystem::path exe;         // the running program's real path
  std::filesystem::path build_tree;  // the build tree it was compiled in ("" when unknown)
  std::filesystem::path source_tree;
};

// This process: its environment, /proc/self/exe, and the trees it was built from.
ResourceSearch thisProcessSearch();

ResourceDir findResourceDir(Resource r, const ResourceSearch& s);
inline ResourceDir findResourceDir(Resource r) {
  return findResourceDir(r, thisProcessSearch());
}

}  // namespace balance::app
